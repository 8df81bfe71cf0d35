/* Wheel-rail contact element of one wheelset: table-driven contact geometry, Hertz normal force
 * (or Zhai's simplified constant), creepages from the wheelset and rail velocities, Kalker / Shen-
 * Hedrick-Elkins / FASTSIM creep forces (Wang et al. §2.2; docs/contact.md). evaluate() allocates
 * nothing. */
#include <math.h>
#include <string.h>
#include "core/internal.h"
#include "contact/contact_internal.h"

/* per-node, per-slot table quantities */
enum { T_ACTIVE, T_GAP, T_ANGLE, T_RADIUS, T_WS, T_RS, T_Y, T_Z, T_TANW, T_A, T_B, T_KH, T_MX, T_NY, T_N };

struct vtg_wheel_rail {
  vtg_context *ctx;
  /* geometry copied from the contact geometry (per side: 0 left, 1 right in mirrored coordinates) */
  double half_taping, z_nominal, incl, torsion_depth;
  double rail_ty[2], rail_tz[2], rail_top_v[2];
  /* tables over (lateral Y of the wheelset centre, relative roll), per side; tab[1] == tab[0] when the
   * two sides are mirror images */
  size_t ny, nphi;
  double ymin, dy, phimin, dphi;
  double *tab[2]; /* [(iy * nphi + ip) * 2 + slot] * T_N */
  /* physics */
  int normal_model, creep_model, nx_fs, ny_fs;
  double zhai_a, zhai_b; /* G = zhai_a R^zhai_b */
  double damping, young, poisson, shear, ksum, mu, vmin;
  int evaluated;
  double out[2][2][VTG_CO_N];
  int implicit;                /* contact.creep.implicit: keep lin for vtg__wheel_rail_implicit */
  double implicit_target;      /* contact.creep.implicit_target */
  vtg__creep_lin lin[2][2];    /* [side][point] of the last evaluate (creep_implicit.c) */
};

void vtg_wheel_rail_destroy(vtg_wheel_rail *e)
{
  if (!e) return;
  if (e->tab[1] != e->tab[0]) vtg__free(e->tab[1]);
  vtg__free(e->tab[0]);
  vtg__free(e);
}

/* true when the right side is the mirror image of the left (same profiles and radius) */
static int sides_equal(const vtg_contact_geometry *g)
{
  if (g->r0_s[0] != g->r0_s[1]) return 0;
  const vtg_profile *a[2] = {g->wheel_s[0], g->rail_s[0]}, *b[2] = {g->wheel_s[1], g->rail_s[1]};
  for (int k = 0; k < 2; ++k) {
    if (a[k]->n != b[k]->n || a[k]->y0 != b[k]->y0 || a[k]->dy != b[k]->dy) return 0;
    if (memcmp(a[k]->z, b[k]->z, a[k]->n * sizeof(double)) || memcmp(a[k]->dz, b[k]->dz, a[k]->n * sizeof(double)))
      return 0;
  }
  return g->rail_ty_s[0] == g->rail_ty_s[1] && g->rail_tz_s[0] == g->rail_tz_s[1];
}

int vtg_wheel_rail_create(vtg_context *ctx, const vtg_params *params, const vtg_contact_geometry *geom,
                          vtg_wheel_rail **out)
{
  const char *fn = "vtg_wheel_rail_create";
  VTG__REQUIRE_CTX(ctx);
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  if (!geom) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL geometry", fn);
  vtg_wheel_rail *e = vtg__calloc(ctx, 1, sizeof *e);
  if (!e) return VTG_E_NOMEM;
  e->ctx = ctx;
  e->half_taping = geom->half_taping;
  e->z_nominal = geom->z_nominal;
  e->incl = geom->incl;
  e->torsion_depth = geom->torsion_depth;
  for (int k = 0; k < 2; ++k) {
    e->rail_ty[k] = geom->rail_ty_s[k];
    e->rail_tz[k] = geom->rail_tz_s[k];
    e->rail_top_v[k] = geom->rail_top_v_s[k];
  }
  double ymax, ystep, phimax, nphi, nm, tread, cm, nx, nyf, mincurv, impl;
  int rc = vtg__contact_param(ctx, params, "contact.table.y_max", &ymax);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.table.y_step", &ystep);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.table.roll_max", &phimax);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.table.roll_points", &nphi);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.normal.model", &nm);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.normal.zhai_tread", &tread);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.normal.damping", &e->damping);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.normal.min_curvature", &mincurv);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.material.young", &e->young);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.material.poisson", &e->poisson);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.model", &cm);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.friction", &e->mu);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.min_speed", &e->vmin);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.fastsim_nx", &nx);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.fastsim_ny", &nyf);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.implicit", &impl);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.creep.implicit_target", &e->implicit_target);
  if (rc) {
    vtg_wheel_rail_destroy(e);
    return rc;
  }
  if (e->poisson >= 0.5) {
    double pv = e->poisson;
    vtg_wheel_rail_destroy(e);
    return vtg__fail(ctx, VTG_E_RANGE, "%s: contact.material.poisson must be < 0.5 for Hertz (got %g)", fn, pv);
  }
  e->normal_model = (int)nm; /* 0 hertz, 1 zhai */
  e->zhai_a = tread == 0 ? VTG__ZHAI_CONICAL_A : VTG__ZHAI_WORN_A;
  e->zhai_b = tread == 0 ? VTG__ZHAI_CONICAL_B : VTG__ZHAI_WORN_B;
  /* choice order "she|fastsim|linear" -> model constants */
  e->creep_model = cm == 0 ? VTG_CREEP_SHE : cm == 1 ? VTG_CREEP_FASTSIM : VTG_CREEP_LINEAR;
  e->implicit = impl == 1.0; /* choice "off|on" */
  e->nx_fs = (int)nx;
  e->ny_fs = (int)nyf;
  e->shear = e->young / (2.0 * (1.0 + e->poisson));
  e->ksum = 2.0 * (1.0 - e->poisson * e->poisson) / (M_PI * e->young);
  e->ny = (size_t)floor(2.0 * ymax / ystep + 0.5) + 1;
  e->nphi = (size_t)nphi;
  e->ymin = -ymax;
  e->dy = 2.0 * ymax / (double)(e->ny - 1);
  e->phimin = -phimax;
  e->dphi = 2.0 * phimax / (double)(e->nphi - 1);
  int nsides = sides_equal(geom) ? 1 : 2;
  for (int side = 0; side < nsides; ++side) {
    e->tab[side] = vtg__calloc(ctx, e->ny * e->nphi * 2 * T_N, sizeof(double));
    if (!e->tab[side]) {
      vtg_wheel_rail_destroy(e);
      return VTG_E_NOMEM;
    }
  }
  if (nsides == 1) e->tab[1] = e->tab[0];
  /* the geometry's work arrays are reused (the geometry itself is not changed otherwise) */
  vtg_contact_geometry *g = (vtg_contact_geometry *)geom;
  vtg__gsl_quiet();
  double o[2 * VTG_CPG_N];
  for (int side = 0; side < nsides; ++side)
  for (size_t iy = 0; iy < e->ny; ++iy) {
    for (size_t ip = 0; ip < e->nphi; ++ip) {
      double sp[VTG__SP_N] = {e->ymin + (double)iy * e->dy, 0.0, e->phimin + (double)ip * e->dphi, 0, 0, 0, 0};
      double *t = e->tab[side] + (iy * e->nphi + ip) * 2 * T_N;
      rc = vtg__geom_side(g, side, sp, o);
      if (rc) {
        /* wheel beyond the rail: leave the node inactive */
        vtg_context_clear_error(ctx);
        for (int k = 0; k < 2; ++k) t[k * T_N + T_GAP] = 1.0;
        continue;
      }
      for (int k = 0; k < 2; ++k) {
        const double *c = o + k * VTG_CPG_N;
        double *q = t + k * T_N;
        q[T_ACTIVE] = c[VTG_CPG_ACTIVE];
        q[T_GAP] = isfinite(c[VTG_CPG_GAP]) ? c[VTG_CPG_GAP] : 1.0;
        if (!(c[VTG_CPG_ACTIVE] > 0.0)) continue;
        q[T_ANGLE] = c[VTG_CPG_ANGLE];
        q[T_RADIUS] = c[VTG_CPG_RADIUS];
        q[T_WS] = c[VTG_CPG_WHEEL_S];
        q[T_RS] = c[VTG_CPG_RAIL_S];
        q[T_Y] = c[VTG_CPG_Y];
        q[T_Z] = c[VTG_CPG_Z] + q[T_GAP]; /* the wheel's point (moves with the wheelset) */
        double hp;
        vtg__profile_at(g->wheel_s[side], c[VTG_CPG_WHEEL_S], NULL, &hp, NULL);
        q[T_TANW] = hp;
        double A = c[VTG_CPG_A], B = c[VTG_CPG_B] > mincurv ? c[VTG_CPG_B] : mincurv;
        double mx, nyy, r;
        if (vtg__hertz_coeffs(A, B, &mx, &nyy, &r)) {
          vtg_wheel_rail_destroy(e);
          return vtg__fail(ctx, VTG_E_NUMERIC, "%s: Hertz solve failed at A = %g, B = %g 1/m", fn, A, B);
        }
        q[T_A] = A;
        q[T_B] = B;
        q[T_KH] = 1.0 / (pow(r, 1.5) * (3.0 * M_PI * e->ksum / 4.0) * sqrt(A + B));
        q[T_MX] = mx;
        q[T_NY] = nyy;
      }
    }
  }
  *out = e;
  return VTG_OK;
}

int vtg_wheel_rail_copy(const vtg_wheel_rail *src, vtg_wheel_rail **out)
{
  const char *fn = "vtg_wheel_rail_copy";
  if (!src) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: NULL source", fn);
  if (!out) return vtg__fail(src->ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  vtg_wheel_rail *e = vtg__calloc(src->ctx, 1, sizeof *e);
  if (!e) return VTG_E_NOMEM;
  *e = *src;
  size_t n = src->ny * src->nphi * 2 * T_N;
  int nsides = src->tab[1] == src->tab[0] ? 1 : 2;
  e->tab[0] = e->tab[1] = NULL;
  for (int k = 0; k < nsides; ++k) {
    e->tab[k] = vtg__calloc(src->ctx, n, sizeof(double));
    if (!e->tab[k]) {
      vtg_wheel_rail_destroy(e);
      return VTG_E_NOMEM;
    }
    memcpy(e->tab[k], src->tab[k], n * sizeof(double));
  }
  if (nsides == 1) e->tab[1] = e->tab[0];
  e->evaluated = 0;
  memset(e->out, 0, sizeof e->out);
  *out = e;
  return VTG_OK;
}

/* Table lookup of one slot at (Y, phi) (bilinear when the four nodes are active, else nearest). */
static void lookup(const vtg_wheel_rail *e, const double *tab, double Y, double phi, int slot, double q[T_N])
{
  double ty = (Y - e->ymin) / e->dy, tp = (phi - e->phimin) / e->dphi;
  size_t iy = (size_t)ty, ip = (size_t)tp;
  if (iy >= e->ny - 1) iy = e->ny - 2;
  if (ip >= e->nphi - 1) ip = e->nphi - 2;
  double fy = ty - (double)iy, fp = tp - (double)ip;
  const double *n00 = tab + ((iy * e->nphi + ip) * 2 + slot) * T_N;
  const double *n01 = tab + ((iy * e->nphi + ip + 1) * 2 + slot) * T_N;
  const double *n10 = tab + (((iy + 1) * e->nphi + ip) * 2 + slot) * T_N;
  const double *n11 = tab + (((iy + 1) * e->nphi + ip + 1) * 2 + slot) * T_N;
  if (n00[T_ACTIVE] > 0 && n01[T_ACTIVE] > 0 && n10[T_ACTIVE] > 0 && n11[T_ACTIVE] > 0) {
    double w00 = (1 - fy) * (1 - fp), w01 = (1 - fy) * fp, w10 = fy * (1 - fp), w11 = fy * fp;
    for (int k = 0; k < T_N; ++k) q[k] = w00 * n00[k] + w01 * n01[k] + w10 * n10[k] + w11 * n11[k];
    q[T_ACTIVE] = 1.0;
  } else {
    const double *nn = fy < 0.5 ? (fp < 0.5 ? n00 : n01) : (fp < 0.5 ? n10 : n11);
    memcpy(q, nn, T_N * sizeof(double));
  }
}

/* One side in the left-side frame. ws, rs already mirrored for the right side. Writes co[2][VTG_CO_N]
 * and adds the load on the wheelset to F[3], M[3]. */
static int side(vtg_wheel_rail *e, int sd, const double *ws, const double *rs, const double *ex,
                double co[2][VTG_CO_N], double F[3], double M[3])
{
  const double rail_ty = e->rail_ty[sd], rail_tz = e->rail_tz[sd], rail_top_v = e->rail_top_v[sd];
  /* actual rail transform P = R(th) q + t, torsion centre C */
  double phr = rs[VTG_RS_ROLL], th = e->incl + phr;
  double ci = cos(e->incl), si = sin(e->incl), lv = rail_top_v - e->torsion_depth;
  double Cy = -si * lv + rail_ty, Cz = ci * lv + rail_tz;
  double cr = cos(phr), sr = sin(phr);
  double ty = Cy + cr * (rail_ty - Cy) - sr * (rail_tz - Cz) + rs[VTG_RS_Y];
  double tz = Cz + sr * (rail_ty - Cy) + cr * (rail_tz - Cz) + rs[VTG_RS_Z];
  double Cay = Cy + rs[VTG_RS_Y], Caz = Cz + rs[VTG_RS_Z]; /* actual torsion centre */
  (void)th;
  /* wheelset centre, then its pose in the nominal rail frame */
  double psi = ws[VTG_WS_YAW];
  double cwy = ws[VTG_WS_Y] - e->half_taping * (1.0 - cos(psi)); /* yaw shortens the lateral lever */
  double cwz = e->z_nominal + ws[VTG_WS_Z];
  double dy0 = cwy - ty, dz0 = cwz - tz;
  double Yp = cr * dy0 + sr * dz0 + rail_ty;
  double Zp = -sr * dy0 + cr * dz0 + rail_tz - e->z_nominal;
  double Phi = ws[VTG_WS_ROLL] - phr;
  if (!(Yp >= e->ymin && Yp <= -e->ymin && Phi >= e->phimin && Phi <= -e->phimin))
    return vtg__fail(e->ctx, VTG_E_RANGE,
                     "vtg_wheel_rail_evaluate: wheel offset %g m / relative roll %g rad outside the contact table "
                     "(contact.table.y_max, contact.table.roll_max): derailment or table too small",
                     Yp, Phi);
  double V = ws[VTG_WS_SPEED], Vref = V > e->vmin ? V : e->vmin;
  double cf = cos(ws[VTG_WS_ROLL]), sf = sin(ws[VTG_WS_ROLL]), cp = cos(psi), spp = sin(psi);
  double ax = -spp * cf, ay = cp * cf, az = sf; /* axle direction */
  double Om = ws[VTG_WS_SPIN];
  double wx = ws[VTG_WS_ROLL_RATE] + Om * ax, wy = Om * ay, wz = ws[VTG_WS_YAW_RATE] + Om * az;
  for (int k = 0; k < 2; ++k) {
    double q[T_N], *o = co[k];
    for (int j = 0; j < VTG_CO_N; ++j) o[j] = 0.0;
    e->lin[sd][k].active = 0;
    lookup(e, e->tab[sd], Yp, Phi, k, q);
    if (!(q[T_ACTIVE] > 0.0)) continue;
    o[VTG_CO_ACTIVE] = 1.0;
    double gap = q[T_GAP] + Zp;
    double dlt = q[T_ANGLE] + phr; /* actual contact angle */
    double cdl = cos(q[T_ANGLE]);
    double pen = -gap * cdl; /* normal approach */
    /* contact point: nominal-frame point (Y, Z + Zp) mapped to the actual rail */
    double Py0 = q[T_Y] - rail_ty, Pz0 = q[T_Z] + Zp - rail_tz;
    double Py = cr * Py0 - sr * Pz0 + ty, Pz = sr * Py0 + cr * Pz0 + tz;
    double yb = e->half_taping + q[T_WS];
    double Px = psi * (q[T_RADIUS] * q[T_TANW] - yb);
    /* frame: n into the wheel, e1 along x, e2 lateral (+y side) */
    double snd = sin(dlt), cnd = cos(dlt);
    double n[3] = {0.0, -snd, cnd}, e2[3] = {0.0, cnd, snd};
    /* velocities at the contact point */
    double rx = Px, ry = Py - ws[VTG_WS_Y], rz = Pz - cwz; /* lever from the true wheelset centre */
    double vw[3] = {V + wy * rz - wz * ry, ws[VTG_WS_VY] + wz * rx - wx * rz, ws[VTG_WS_VZ] + wx * ry - wy * rx};
    if (ex) {
      vw[0] += ex[0];
      vw[1] += ex[1];
      vw[2] += ex[2];
    }
    double wr = rs[VTG_RS_ROLL_RATE];
    double vr[3] = {0.0, rs[VTG_RS_VY] - wr * (Pz - Caz), rs[VTG_RS_VZ] + wr * (Py - Cay)};
    double dv[3] = {vw[0] - vr[0], vw[1] - vr[1], vw[2] - vr[2]};
    double dw[3] = {wx - wr, wy, wz};
    double xi = dv[0] / Vref;
    double eta = (dv[1] * e2[1] + dv[2] * e2[2]) / Vref;
    double spin = (dw[1] * n[1] + dw[2] * n[2]) / Vref;
    double pen_rate = -(dv[1] * n[1] + dv[2] * n[2]);
    /* normal force */
    double N = 0.0, a = 0.0, b = 0.0;
    if (pen > 0.0) {
      if (e->normal_model == 0) {
        N = q[T_KH] * pen * sqrt(pen);
      } else {
        double G = e->zhai_a * pow(q[T_RADIUS], e->zhai_b);
        double t = pen / G;
        N = t * sqrt(t);
      }
      N += e->damping * pen_rate;
      if (N < 0.0) N = 0.0;
      if (N > 0.0) {
        double c = cbrt(3.0 * M_PI * N * e->ksum / (4.0 * (q[T_A] + q[T_B])));
        a = q[T_MX] * c;
        b = q[T_NY] * c;
      }
    }
    double cf3[3] = {0.0, 0.0, 0.0};
    if (N > 0.0) {
      double C[4];
      vtg__kalker(a / b, e->poisson, C);
      vtg__creep(e->creep_model, a, b, N, e->mu, e->shear, C, xi, eta, spin, e->nx_fs, e->ny_fs, cf3);
      if (e->implicit) {
        vtg__creep_lin *l = &e->lin[sd][k];
        *l = (vtg__creep_lin){1, {rx, ry, rz}, {ax, ay, az}, Py - Cay, Pz - Caz, {e2[0], e2[1], e2[2]}, {0, 0, 0, 0}};
        vtg__creep_lin_jacobian(l, e->creep_model, a, b, N, e->mu, e->shear, C, xi, eta, spin, e->nx_fs, e->ny_fs, Vref);
      }
    }
    double f[3] = {cf3[0], cf3[1] * e2[1] + N * n[1], cf3[1] * e2[2] + N * n[2]};
    double m[3] = {ry * f[2] - rz * f[1] + cf3[2] * n[0], rz * f[0] - rx * f[2] + cf3[2] * n[1],
                   rx * f[1] - ry * f[0] + cf3[2] * n[2]};
    for (int j = 0; j < 3; ++j) {
      F[j] += f[j];
      M[j] += m[j];
    }
    o[VTG_CO_NORMAL] = N;
    o[VTG_CO_PENETRATION] = pen;
    o[VTG_CO_XI] = xi;
    o[VTG_CO_ETA] = eta;
    o[VTG_CO_SPIN] = spin;
    o[VTG_CO_FX] = cf3[0];
    o[VTG_CO_FY] = cf3[1];
    o[VTG_CO_MZ] = cf3[2];
    o[VTG_CO_A] = a;
    o[VTG_CO_B] = b;
    o[VTG_CO_ANGLE] = dlt;
    o[VTG_CO_RADIUS] = q[T_RADIUS];
    o[VTG_CO_X] = Px;
    o[VTG_CO_Y] = Py;
    o[VTG_CO_Z] = Pz;
    o[VTG_CO_RAIL_FX] = -f[0];
    o[VTG_CO_RAIL_FY] = -f[1];
    o[VTG_CO_RAIL_FZ] = -f[2];
    o[VTG_CO_RAIL_MX] = (Py - Cay) * (-f[2]) - (Pz - Caz) * (-f[1]);
    o[VTG_CO_WHEEL_S] = q[T_WS];
    o[VTG_CO_RAIL_S] = q[T_RS];
    o[VTG_CO_CURV_A] = q[T_A];
    o[VTG_CO_CURV_B] = q[T_B];
  }
  return VTG_OK;
}

/* The right side's inputs mirrored into the left-side frame: y -> -y (vectors: y flips; pseudovectors: x and z
 * flip). extra / exm may be NULL. */
static void mirror_inputs(const double *ws, const double *rr, const double *extra, double wsm[VTG_WS_N],
                          double rsm[VTG_RS_N], double exm[3])
{
  memcpy(wsm, ws, VTG_WS_N * sizeof *wsm);
  wsm[VTG_WS_Y] = -ws[VTG_WS_Y];
  wsm[VTG_WS_ROLL] = -ws[VTG_WS_ROLL];
  wsm[VTG_WS_YAW] = -ws[VTG_WS_YAW];
  wsm[VTG_WS_VY] = -ws[VTG_WS_VY];
  wsm[VTG_WS_ROLL_RATE] = -ws[VTG_WS_ROLL_RATE];
  wsm[VTG_WS_YAW_RATE] = -ws[VTG_WS_YAW_RATE];
  memcpy(rsm, rr, VTG_RS_N * sizeof *rsm);
  rsm[VTG_RS_Y] = -rr[VTG_RS_Y];
  rsm[VTG_RS_ROLL] = -rr[VTG_RS_ROLL];
  rsm[VTG_RS_VY] = -rr[VTG_RS_VY];
  rsm[VTG_RS_ROLL_RATE] = -rr[VTG_RS_ROLL_RATE];
  if (extra) {
    exm[0] = extra[3];
    exm[1] = -extra[4];
    exm[2] = extra[5];
  }
}

/* The right side's load (force Fr, moment Mr in the mirrored frame) into load[0..5] of the true frame. */
static void unmirror_load(const double Fr[3], const double Mr[3], double load[6])
{
  load[0] = Fr[0];
  load[1] = -Fr[1];
  load[2] = Fr[2];
  load[3] = -Mr[0];
  load[4] = Mr[1];
  load[5] = -Mr[2];
}

int vtg_wheel_rail_evaluate(vtg_wheel_rail *e, const double ws[VTG_WS_N], const double rail[2 * VTG_RS_N],
                            const double *extra, double load[12])
{
  const char *fn = "vtg_wheel_rail_evaluate";
  if (!e) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: NULL element", fn);
  if (!ws || !rail || !load) return vtg__fail(e->ctx, VTG_E_INVALID_ARG, "%s: NULL array", fn);
  int rc = vtg__check_finite_array(e->ctx, ws, VTG_WS_N, fn, "ws");
  if (!rc) rc = vtg__check_finite_array(e->ctx, rail, 2 * VTG_RS_N, fn, "rail");
  if (!rc && extra) rc = vtg__check_finite_array(e->ctx, extra, 2 * VTG_EXTRA_N, fn, "extra");
  if (rc) return rc;
  if (ws[VTG_WS_SPEED] < 0.0)
    return vtg__fail(e->ctx, VTG_E_RANGE, "%s: ws[VTG_WS_SPEED] must be >= 0 (got %g m/s)", fn, ws[VTG_WS_SPEED]);
  e->evaluated = 0;
  /* left side as is */
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
  rc = side(e, 0, ws, rail, extra, e->out[0], F, M);
  if (rc) return rc;
  for (int j = 0; j < 3; ++j) {
    load[j] = F[j];
    load[3 + j] = M[j];
  }
  /* right side: mirrored */
  double wsm[VTG_WS_N], rsm[VTG_RS_N], exm[3];
  mirror_inputs(ws, rail + VTG_RS_N, extra, wsm, rsm, exm);
  double Fr[3] = {0, 0, 0}, Mr[3] = {0, 0, 0};
  rc = side(e, 1, wsm, rsm, extra ? exm : NULL, e->out[1], Fr, Mr);
  if (rc) return rc;
  unmirror_load(Fr, Mr, load + 6);
  for (int k = 0; k < 2; ++k) {
    double *o = e->out[1][k];
    o[VTG_CO_ETA] = -o[VTG_CO_ETA];
    o[VTG_CO_SPIN] = -o[VTG_CO_SPIN];
    o[VTG_CO_FY] = -o[VTG_CO_FY];
    o[VTG_CO_MZ] = -o[VTG_CO_MZ];
    o[VTG_CO_Y] = -o[VTG_CO_Y];
    o[VTG_CO_RAIL_FY] = -o[VTG_CO_RAIL_FY];
    o[VTG_CO_RAIL_MX] = -o[VTG_CO_RAIL_MX];
  }
  e->evaluated = 1;
  return VTG_OK;
}

int vtg_wheel_rail_contact(const vtg_wheel_rail *e, int wheel, int point, double out[VTG_CO_N])
{
  const char *fn = "vtg_wheel_rail_contact";
  if (!e) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: NULL element", fn);
  if (!out) return vtg__fail(e->ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  if (wheel < 0 || wheel > 1 || point < 0 || point > 1)
    return vtg__fail(e->ctx, VTG_E_RANGE, "%s: wheel (0 left, 1 right) and point (0 tread, 1 flange) indices, got %d, %d",
                     fn, wheel, point);
  if (!e->evaluated) return vtg__fail(e->ctx, VTG_E_STATE, "%s: no successful vtg_wheel_rail_evaluate yet", fn);
  memcpy(out, e->out[wheel][point], VTG_CO_N * sizeof(double));
  return VTG_OK;
}

int vtg__wheel_rail_implicit_on(const vtg_wheel_rail *e) { return e && e->implicit; }

int vtg__wheel_rail_implicit(vtg_wheel_rail *e, double dt, const double ws_rate[VTG_WS_N],
                             const double rail_rate[2 * VTG_RS_N], const double *extra_rate, const double R[6],
                             double load[12], double rail_load[6])
{
  for (int k = 0; k < 12; ++k) load[k] = 0.0;
  for (int k = 0; k < 6; ++k) rail_load[k] = 0.0;
  if (!e->implicit || !e->evaluated) return VTG_E_STATE;
  double wsm[VTG_WS_N], rsm[VTG_RS_N], exm[3];
  mirror_inputs(ws_rate, rail_rate + VTG_RS_N, extra_rate, wsm, rsm, exm);
  for (int sd = 0; sd < 2; ++sd) {
    const double *w = sd ? wsm : ws_rate, *r = sd ? rsm : rail_rate, *x = extra_rate ? (sd ? exm : extra_rate) : NULL;
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, L[3] = {0, 0, 0};
    for (int k = 0; k < 2; ++k) {
      const vtg__creep_lin *l = &e->lin[sd][k];
      if (!l->active) continue;
      double a_s[2], f[3], m[3], rl[3];
      vtg__creep_lin_slip(l, w, r, x, a_s);
      vtg__creep_lin_correct(l, dt, e->implicit_target, a_s, R + 3 * sd, f, m, rl);
      for (int c = 0; c < 3; ++c) {
        F[c] += f[c];
        M[c] += m[c];
        L[c] += rl[c];
      }
      e->out[sd][k][VTG_CO_FX] += f[0];
      e->out[sd][k][VTG_CO_FY] += (sd ? -1.0 : 1.0) * (f[1] * l->e2[1] + f[2] * l->e2[2]);
    }
    if (sd) {
      unmirror_load(F, M, load + 6);
      L[0] = -L[0]; /* fy and mx flip back */
      L[2] = -L[2];
    } else {
      for (int c = 0; c < 3; ++c) {
        load[c] = F[c];
        load[3 + c] = M[c];
      }
    }
    for (int c = 0; c < 3; ++c) rail_load[3 * sd + c] = L[c];
  }
  return VTG_OK;
}
