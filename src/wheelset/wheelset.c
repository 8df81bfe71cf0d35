/* The wheelset: built-in FE model of a motor wheelset from its geometry, its modal reduction, the Eulerian
 * rotating formulation (Wang et al. sec. 2.3, eqs. 9-16, after Baeza et al. VSD 46 (2008) 647 and Fayos et al.
 * JSV 306 (2007) 618), the rigid option, or a modal file (modes_io.c); the queries and runtime forces. The object
 * itself (allocation, copy, release) is wheelset_object.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "core/internal.h"
#include "params/param_def.h"
#include "wheelset/fe.h"
#include "wheelset/modes_io.h"
#include "wheelset/wheelset_impl.h"
#include "vtgear/gear.h"

static int check_n(const vtg_wheelset *ws, const char *fn, size_t n);

/* ---------------------------------------------------------------------------------------------- */
/* built-in model from the parameters                                                              */

typedef struct {
  double E, nu, rho, h;
  double r0, hub_y, hub_w, hub_r, web_t, rim_ri, rim_w, bd_m, bd_r1, bd_r2, bd_off;
  double add_m, add_ip, ab_m, ab_ip, hub_gm, hub_gip; /* lumped parts (docs/wheelset.md sec. 2) */
  double contact_b, bearing_b;
  double L, bore, d_body, d_seat, l_seat, d_collar, d_journal, l_journal;
  double gear_y, d_gear, l_gear, gear_m, gear_ip, gear_id, gear_b;
  int web_flexible;
} ws_geom;

static int get(const vtg_params *p, const char *key, double *v)
{
  return vtg__param_get(p, key, v);
}

static int read_geom(vtg_context *ctx, const vtg_params *p, ws_geom *g)
{
  double web = 0;
  struct {
    const char *key;
    double *dst;
  } items[] = {
      {"wheelset.steel.youngs_modulus", &g->E}, {"wheelset.steel.poisson_ratio", &g->nu},
      {"wheelset.steel.density", &g->rho}, {"wheelset.fe.max_element_length", &g->h},
      {"wheelset.wheel.radius", &g->r0}, {"wheelset.wheel.hub_position", &g->hub_y},
      {"wheelset.wheel.hub_width", &g->hub_w}, {"wheelset.wheel.hub_outer_radius", &g->hub_r},
      {"wheelset.wheel.web_thickness", &g->web_t}, {"wheelset.wheel.rim_inner_radius", &g->rim_ri},
      {"wheelset.wheel.rim_width", &g->rim_w}, {"wheelset.wheel.brake_disc_mass", &g->bd_m},
      {"wheelset.wheel.brake_disc_inner_radius", &g->bd_r1}, {"wheelset.wheel.brake_disc_outer_radius", &g->bd_r2},
      {"wheelset.wheel.brake_disc_offset", &g->bd_off}, {"wheelset.contact.semi_span", &g->contact_b},
      {"wheelset.bearing.semi_span", &g->bearing_b}, {"wheelset.axle.length", &g->L},
      {"wheelset.axle.bore_diameter", &g->bore}, {"wheelset.axle.body_diameter", &g->d_body},
      {"wheelset.axle.wheel_seat_diameter", &g->d_seat}, {"wheelset.axle.wheel_seat_length", &g->l_seat},
      {"wheelset.axle.collar_diameter", &g->d_collar}, {"wheelset.axle.journal_diameter", &g->d_journal},
      {"wheelset.axle.journal_length", &g->l_journal}, {"wheelset.gear.position", &g->gear_y},
      {"wheelset.gear.seat_diameter", &g->d_gear}, {"wheelset.gear.seat_length", &g->l_gear},
      {"wheelset.wheel.web", &web}, {"gear.face_width", &g->gear_b},
      {"wheelset.wheel.added_mass", &g->add_m}, {"wheelset.wheel.added_polar_inertia", &g->add_ip},
      {"wheelset.axle_box.mass", &g->ab_m}, {"wheelset.axle_box.polar_inertia", &g->ab_ip},
      {"wheelset.gear.hub_mass", &g->hub_gm}, {"wheelset.gear.hub_polar_inertia", &g->hub_gip},
  };
  for (size_t i = 0; i < sizeof items / sizeof items[0]; ++i) {
    int rc = get(p, items[i].key, items[i].dst);
    if (rc) return rc;
  }
  g->web_flexible = web == 0; /* choice index: flexible|rigid */
  /* The gear wheel belongs to the wheelset; its mass and polar inertia are those of the gear subsystem
   * (gear.wheel.mass / gear.wheel.inertia, or its solid disc of reference diameter and face width), so
   * that both use one value. Diametral inertia: the same disc, Ip/2 + m b^2/12. */
  vtg_gear_pair *gp = NULL;
  int rc = vtg_gear_pair_create(ctx, p, &gp);
  if (!rc) rc = vtg_gear_pair_get(gp, "mass_wheel", &g->gear_m);
  if (!rc) rc = vtg_gear_pair_get(gp, "inertia_wheel", &g->gear_ip);
  vtg_gear_pair_destroy(gp);
  if (rc) {
    char why[VTG_MESSAGE_MAX];
    snprintf(why, sizeof why, "%s", vtg_context_last_message(ctx));
    return vtg__fail(ctx, rc, "vtg_wheelset_create: gear wheel mass and inertia from the gear.* keys: %.400s", why);
  }
  g->gear_id = 0.5 * g->gear_ip + g->gear_m * g->gear_b * g->gear_b / 12.0;
  return VTG_OK;
}

static int check_geom(vtg_context *ctx, const ws_geom *g)
{
  static const char *fn = "vtg_wheelset_create";
  double half = 0.5 * g->L, j_in = half - g->l_journal, seat_out = g->hub_y + 0.5 * g->l_seat,
         seat_in = g->hub_y - 0.5 * g->l_seat;
  double gy = fabs(g->gear_y);
  if (seat_out > j_in + 1e-12)
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: wheel seat (wheelset.wheel.hub_position %g + wheel_seat_length/2 %g) runs into the journal "
                     "(wheelset.axle.length/2 - journal_length = %g)", fn, g->hub_y, 0.5 * g->l_seat, j_in);
  if (gy + 0.5 * g->l_gear > seat_in - 1e-12)
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: gear seat (wheelset.gear.position %g, seat_length %g) overlaps the wheel seat starting at %g",
                     fn, g->gear_y, g->l_gear, seat_in);
  if (g->bearing_b < j_in || g->bearing_b > half)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: wheelset.bearing.semi_span %g lies outside the journal (%g..%g)", fn,
                     g->bearing_b, j_in, half);
  if (fabs(g->contact_b - g->hub_y) > 0.5 * g->rim_w)
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: wheelset.contact.semi_span %g is not on the rim (hub_position %g +- rim_width/2 %g)", fn,
                     g->contact_b, g->hub_y, 0.5 * g->rim_w);
  if (!(g->hub_r > 0.5 * g->d_seat && g->rim_ri > g->hub_r && g->r0 > g->rim_ri))
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: wheel radii must grow: wheel_seat_diameter/2 %g < hub_outer_radius %g < rim_inner_radius %g "
                     "< wheelset.wheel.radius %g", fn, 0.5 * g->d_seat, g->hub_r, g->rim_ri, g->r0);
  double dmin = fmin(fmin(g->d_body, g->d_seat), fmin(fmin(g->d_collar, g->d_journal), g->d_gear));
  if (!(g->bore < dmin))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: wheelset.axle.bore_diameter %g must be below every axle diameter (min %g)",
                     fn, g->bore, dmin);
  if (g->bd_m > 0 && !(g->bd_r1 < g->bd_r2 && g->bd_r1 >= g->hub_r && g->bd_r2 <= g->rim_ri))
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: brake disc radii (wheelset.wheel.brake_disc_inner_radius %g, outer %g) must lie on the web "
                     "(%g..%g), inner < outer", fn, g->bd_r1, g->bd_r2, g->hub_r, g->rim_ri);
  return VTG_OK;
}

/* thick ring (annulus ri..ro, width w) of density rho: mass, polar and diametral inertia */
static void ring(double rho, double ri, double ro, double w, double *m, double *ip, double *id)
{
  *m = rho * M_PI * (ro * ro - ri * ri) * w;
  *ip = 0.5 * *m * (ro * ro + ri * ri);
  *id = 0.25 * *m * (ro * ro + ri * ri) + *m * w * w / 12.0;
}

typedef struct {
  vtg__ws_segment seg[9];
  size_t nseg;
  vtg__ws_disc disc[5];
  size_t ndisc;
  vtg__ws_rim rim[2];
  size_t nrim;
  double extra[8];
} ws_layout;

static void add_seg(ws_layout *l, double y0, double y1, double d, double bore)
{
  if (y1 - y0 < 1e-9) return;
  l->seg[l->nseg].y0 = y0;
  l->seg[l->nseg].y1 = y1;
  l->seg[l->nseg].d_out = d;
  l->seg[l->nseg].d_in = bore;
  ++l->nseg;
}

static int layout(vtg_context *ctx, const ws_geom *g, ws_layout *l)
{
  memset(l, 0, sizeof *l);
  double h = 0.5 * g->L, ji = h - g->l_journal, so = g->hub_y + 0.5 * g->l_seat, si = g->hub_y - 0.5 * g->l_seat;
  double g0 = g->gear_y - 0.5 * g->l_gear, g1 = g->gear_y + 0.5 * g->l_gear;
  add_seg(l, -h, -ji, g->d_journal, g->bore);
  add_seg(l, -ji, -so, g->d_collar, g->bore);
  add_seg(l, -so, -si, g->d_seat, g->bore);
  add_seg(l, -si, g0, g->d_body, g->bore);
  add_seg(l, g0, g1, g->d_gear, g->bore);
  add_seg(l, g1, si, g->d_body, g->bore);
  add_seg(l, si, so, g->d_seat, g->bore);
  add_seg(l, so, ji, g->d_collar, g->bore);
  add_seg(l, ji, h, g->d_journal, g->bore);

  double mr, ipr, idr, mw, ipw, idw, mh, iph, idh;
  ring(g->rho, g->rim_ri, g->r0, g->rim_w, &mr, &ipr, &idr);
  ring(g->rho, g->hub_r, g->rim_ri, g->web_t, &mw, &ipw, &idw);
  ring(g->rho, 0.5 * g->d_seat, g->hub_r, g->hub_w, &mh, &iph, &idh);
  double ipb = 0.5 * g->bd_m * (g->bd_r1 * g->bd_r1 + g->bd_r2 * g->bd_r2);
  double idb = 0.5 * ipb + g->bd_m * g->bd_off * g->bd_off;
  for (int side = 0; side < 2; ++side) {
    double y = side == 0 ? g->hub_y : -g->hub_y;
    if (!g->web_flexible) {
      vtg__ws_disc *d = &l->disc[l->ndisc++];
      d->y = y;
      d->m = mr + mw + mh + g->bd_m;
      d->ip = ipr + ipw + iph + ipb;
      d->id = idr + idw + idh + idb;
    } else {
      vtg__ws_web web;
      int rc = vtg__ws_web_compute(ctx, g->hub_r, g->rim_ri, g->web_t, g->E, g->nu, g->rho,
                                   0.5 * (g->bd_r1 + g->bd_r2), &web);
      if (rc) return rc;
      vtg__ws_rim *r = &l->rim[l->nrim++];
      double me = fmin(web.m_eff, mw), ie = fmin(web.ip_eff, ipw), de = fmin(web.id_eff, idw);
      double fa2 = web.fa * web.fa, ft2 = web.ft * web.ft, fr2 = web.fr * web.fr;
      r->y = y;
      r->m = mr + me + g->bd_m * fa2;
      r->ip = ipr + ie + ipb * ft2;
      r->id = idr + de + idb * fr2;
      r->k[0] = r->k[2] = web.k_radial;
      r->k[1] = web.k_axial;
      r->k[3] = r->k[5] = web.k_rock;
      r->k[4] = web.k_torsion;
      vtg__ws_disc *d = &l->disc[l->ndisc++];
      d->y = y;
      d->m = mh + (mw - me) + g->bd_m * (1 - fa2);
      d->ip = iph + (ipw - ie) + ipb * (1 - ft2);
      d->id = idh + (idw - de) + idb * (1 - fr2);
    }
  }
  /* the wheel's added mass rides on the hub node (disc 0 and 1 are the left and right hubs or wheels) */
  for (int side = 0; side < 2; ++side) {
    l->disc[side].m += g->add_m;
    l->disc[side].ip += g->add_ip;
    l->disc[side].id += 0.5 * g->add_ip;
  }
  vtg__ws_disc *gd = &l->disc[l->ndisc++];
  gd->y = g->gear_y;
  gd->m = g->gear_m + g->hub_gm;
  gd->ip = g->gear_ip + g->hub_gip;
  gd->id = g->gear_id + 0.5 * g->hub_gip;
  /* axle boxes on the journals: mass moves with the journal; only the turning parts add spin inertia */
  for (int side = 0; side < 2 && g->ab_m > 0; ++side) {
    vtg__ws_disc *d = &l->disc[l->ndisc++];
    d->y = side == 0 ? g->bearing_b : -g->bearing_b;
    d->m = g->ab_m;
    d->ip = g->ab_ip;
    d->id = 0.5 * g->ab_ip;
  }
  l->extra[0] = g->bearing_b;
  l->extra[1] = -g->bearing_b;
  l->extra[2] = g->gear_y;
  l->extra[3] = g->hub_y;
  l->extra[4] = -g->hub_y;
  return VTG_OK;
}

/* type and description of each FE mode from its block and energy shares */
static void classify(const vtg__ws_fe *fe, const ws_geom *g, vtg_wheelset *ws)
{
  size_t n = fe->ndof;
  int count[8] = {0};
  size_t hubL = vtg__ws_fe_node(fe, g->hub_y), hubR = vtg__ws_fe_node(fe, -g->hub_y),
         gearn = vtg__ws_fe_node(fe, g->gear_y);
  for (size_t k = 0; k < fe->nmode; ++k) {
    const double *v = fe->phi + k * n;
    double w2 = fe->omega[k] * fe->omega[k];
    /* strain energy in the web springs, split into rocking and radial DOFs */
    double uweb = 0, urock = 0, urad = 0;
    for (size_t r = 0; r < fe->nrim; ++r) {
      size_t hb = 6 * fe->rim_hub[r], rb = 6 * (fe->nnode + r);
      for (int d = 0; d < 6; ++d) {
        double du = v[rb + (size_t)d] - v[hb + (size_t)d];
        double e = -fe->Kweb[(hb + (size_t)d) * n + rb + (size_t)d] * du * du;
        uweb += e;
        if (d == 3 || d == 5) urock += e;
        if (d == 0 || d == 2) urad += e;
      }
    }
    double share = w2 > 0 ? uweb / w2 : 0;
    const char *type;
    int ti;
    switch (fe->block[k]) {
    case VTG__WS_AXIAL: ti = share > 0.5 ? 1 : 0; type = ti ? "umbrella" : "axial"; break;
    case VTG__WS_TORSION: ti = share > 0.5 ? 3 : 2; type = ti == 3 ? "web-torsion" : "torsion"; break;
    default:
      if (share > 0.5) {
        ti = urock >= urad ? 5 : 6;
        type = ti == 5 ? "rocking" : "web-radial";
      } else {
        ti = 4;
        type = "bending";
      }
      break;
    }
    /* ordinal counts pairs once */
    int ord;
    if (fe->block[k] == VTG__WS_BENDX) ord = count[ti];
    else ord = ++count[ti];
    if (ord == 0) ord = 1;
    /* kinetic energy shares: phi_i (M phi)_i grouped by part */
    double ke[4] = {0}; /* axle, left wheel, right wheel, gear */
    for (size_t i = 0; i < n; ++i) {
      double mv = 0;
      for (size_t j = 0; j < n; ++j) mv += fe->M[i * n + j] * v[j];
      double e = v[i] * mv;
      size_t node = i / 6;
      int part = 0;
      if (node >= fe->nnode) part = fe->y[fe->rim_hub[node - fe->nnode]] > 0 ? 1 : 2;
      else if (node == hubL) part = 1;
      else if (node == hubR) part = 2;
      else if (node == gearn) part = 3;
      ke[part] += e;
    }
    static const char *parts[4] = {"axle", "left wheel", "right wheel", "gear wheel"};
    int best = 0;
    for (int p = 1; p < 4; ++p)
      if (ke[p] > ke[best]) best = p;
    static const char *plane[4] = {"axial (y)", "about the axle (y)", "vertical plane (z)", "longitudinal plane (x)"};
    const char *suffix = ord == 1 ? "st" : ord == 2 ? "nd" : ord == 3 ? "rd" : "th";
    snprintf(ws->type[k], sizeof ws->type[k], "%s", type);
    snprintf(ws->desc[k], sizeof ws->desc[k], "%d%s %s, %s; most kinetic energy in the %s (%.0f%%)", ord, suffix, type,
             plane[fe->block[k]], parts[best], 100.0 * ke[best]);
  }
}

static int build_builtin(vtg_context *ctx, const vtg_params *params, int rigid, size_t nwant, vtg_wheelset **out)
{
  ws_geom g;
  ws_layout l;
  int rc = read_geom(ctx, params, &g);
  if (rc) return rc;
  if ((rc = check_geom(ctx, &g))) return rc;
  if ((rc = layout(ctx, &g, &l))) return rc;
  vtg__ws_fe_input in;
  memset(&in, 0, sizeof in);
  in.E = g.E;
  in.nu = g.nu;
  in.rho = g.rho;
  in.h_max = g.h;
  in.shear = 1;
  in.rotary = 1;
  in.nseg = l.nseg;
  in.seg = l.seg;
  in.ndisc = l.ndisc;
  in.disc = l.disc;
  in.nrim = l.nrim;
  in.rim = l.rim;
  in.nextra = 5;
  in.extra = l.extra;
  vtg__ws_fe *fe = NULL;
  if ((rc = vtg__ws_fe_build(ctx, &in, &fe))) return rc;
  if (!rigid && nwant > 0 && (rc = vtg__ws_fe_modes(ctx, fe, nwant))) {
    vtg__ws_fe_free(fe);
    return rc;
  }
  size_t nm = rigid ? 0 : fe->nmode, nd = fe->ndof;
  vtg_wheelset *ws = NULL;
  double *Psi = NULL, *T = NULL;
  if ((rc = vtg__ws_alloc(ctx, nm, 0, 0, &ws))) goto done;
  ws->rigid = rigid;
  double mass, yc, I[3];
  if ((rc = vtg__ws_fe_mass_properties(ctx, fe, &mass, &yc, I))) goto done;
  ws->mass_model[0] = mass;
  ws->mass_model[1] = I[0];
  ws->mass_model[2] = I[1];
  ws->mass_model[3] = I[2];
  ws->mass_model[4] = yc;
  size_t n = ws->n;
  Psi = vtg__calloc(ctx, n * nd, sizeof(double)); /* Psi[j][i]: coordinate j, FE dof i */
  T = vtg__calloc(ctx, n * nd, sizeof(double));
  if (!Psi || !T) {
    rc = VTG_E_NOMEM;
    goto done;
  }
  vtg__ws_fe_rigid_modes(fe, yc, Psi);
  for (size_t k = 0; k < nm; ++k) {
    memcpy(Psi + (6 + k) * nd, fe->phi + k * nd, nd * sizeof(double));
    ws->freq[k] = fe->omega[k] / (2 * M_PI);
  }
  /* G_gen = Psi^T G Psi */
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < nd; ++i) {
      double s = 0;
      const double *row = fe->G + i * nd, *pj = Psi + j * nd;
      for (size_t c = 0; c < nd; ++c) s += row[c] * pj[c];
      T[j * nd + i] = s;
    }
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) {
      double s = 0;
      for (size_t i = 0; i < nd; ++i) s += Psi[a * nd + i] * T[b * nd + i];
      ws->G[a * n + b] = s;
    }
  /* rigid translations and the spin carry no rotation field: their gyroscopic rows and columns are zero
   * in theory (the beam's rotation interpolation cancels for equal end deflections); remove round-off */
  for (size_t a = 0; a < n; ++a) {
    static const int zero_rows[4] = {VTG_WHEELSET_X, VTG_WHEELSET_Y, VTG_WHEELSET_Z, VTG_WHEELSET_BETA};
    for (int z = 0; z < 4; ++z) {
      ws->G[(size_t)zero_rows[z] * n + a] = 0.0;
      ws->G[a * n + (size_t)zero_rows[z]] = 0.0;
    }
  }
  /* interface points: node and offset from the node on the axis */
  double pts[VTG_WHEELSET_NPOINTS][3] = {{0, g.contact_b, -g.r0}, {0, -g.contact_b, -g.r0}, {0, g.gear_y, 0},
                                         {0, g.bearing_b, 0}, {0, -g.bearing_b, 0}};
  double nodey[VTG_WHEELSET_NPOINTS] = {g.hub_y, -g.hub_y, g.gear_y, g.bearing_b, -g.bearing_b};
  for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p) {
    size_t node = vtg__ws_fe_node(fe, nodey[p]);
    if (p < 2 && fe->nrim == 2) node = fe->nnode + (size_t)p; /* rims were added left, right */
    double o[3] = {pts[p][0], pts[p][1] - nodey[p], pts[p][2]};
    ws->pos[p][0] = pts[p][0];
    ws->pos[p][1] = pts[p][1] - yc;
    ws->pos[p][2] = pts[p][2];
    for (size_t j = 0; j < n; ++j) {
      const double *v = Psi + j * nd + 6 * node;
      double ux = v[0] + v[4] * o[2] - v[5] * o[1];
      double uy = v[1] + v[5] * o[0] - v[3] * o[2];
      double uz = v[2] + v[3] * o[1] - v[4] * o[0];
      VTG__WS_P(ws, p, 0, j) = ux;
      VTG__WS_P(ws, p, 1, j) = uy;
      VTG__WS_P(ws, p, 2, j) = uz;
      VTG__WS_P(ws, p, 3, j) = v[3];
      VTG__WS_P(ws, p, 4, j) = v[4];
      VTG__WS_P(ws, p, 5, j) = v[5];
    }
  }
  if (!rigid) classify(fe, &g, ws);
done:
  vtg__free(Psi);
  vtg__free(T);
  vtg__ws_fe_free(fe);
  if (rc) {
    vtg_wheelset_destroy(ws);
    return rc;
  }
  *out = ws;
  return VTG_OK;
}

static int apply_common(vtg_context *ctx, const vtg_params *params, vtg_wheelset *ws)
{
  double mp = 0, zeta = 0;
  int rc = get(params, "wheelset.mass_properties", &mp);
  if (!rc) rc = get(params, "wheelset.damping_ratio", &zeta);
  if (rc) return rc;
  if (mp == 1) {
    static const char *keys[4] = {"wheelset.mass", "wheelset.inertia_xx", "wheelset.inertia_yy", "wheelset.inertia_zz"};
    for (int i = 0; i < 4; ++i)
      if ((rc = get(params, keys[i], &ws->mass_used[i]))) return rc;
  } else {
    for (int i = 0; i < 4; ++i) ws->mass_used[i] = ws->mass_model[i];
  }
  vtg__ws_finish(ws, zeta);
  (void)ctx;
  return VTG_OK;
}

static int create_common(vtg_context *ctx, const vtg_params *params, const char *path, vtg_wheelset **out)
{
  static const char *fn = "vtg_wheelset_create";
  if (!ctx) return VTG_E_INVALID_ARG;
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: argument 'out' is NULL", fn);
  *out = NULL;
  if (!params) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: argument 'params' is NULL", fn);
  vtg__gsl_quiet();
  double model = 0, nmodes = 0;
  int rc = get(params, "wheelset.model", &model);
  if (!rc) rc = get(params, "wheelset.n_modes", &nmodes);
  if (rc) return vtg__fail(ctx, rc, "%s: cannot read wheelset.model / wheelset.n_modes", fn);
  int rigid = model == 1;
  if (!path) {
    const char *file = vtg__param_text(params, "wheelset.modes_file");
    if (file && file[0]) path = file;
  }
  vtg_wheelset *ws = NULL;
  if (path) rc = vtg__ws_read_file(ctx, path, (size_t)nmodes, rigid, &ws);
  else rc = build_builtin(ctx, params, rigid, (size_t)nmodes, &ws);
  if (rc) return rc;
  if ((rc = apply_common(ctx, params, ws))) {
    vtg_wheelset_destroy(ws);
    return rc;
  }
  *out = ws;
  return VTG_OK;
}

int vtg_wheelset_create(vtg_context *ctx, const vtg_params *params, vtg_wheelset **out)
{
  return create_common(ctx, params, NULL, out);
}

int vtg_wheelset_create_from_file(vtg_context *ctx, const vtg_params *params, const char *path, vtg_wheelset **out)
{
  if (ctx && !path) {
    if (out) *out = NULL;
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "vtg_wheelset_create_from_file: argument 'path' is NULL");
  }
  return create_common(ctx, params, path, out);
}

int vtg_wheelset_point_row(const vtg_wheelset *ws, int point, int component, double *row, size_t n)
{
  static const char *fn = "vtg_wheelset_point_row";
  if (!ws || !row) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  if (point < 0 || point >= VTG_WHEELSET_NPOINTS || component < 0 || component > 5)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "%s: point %d (0..4) or component %d (0..5) out of range", fn, point, component);
  int rc = check_n(ws, fn, n);
  if (rc) return rc;
  memcpy(row, &VTG__WS_P(ws, point, component, 0), n * sizeof(double));
  return VTG_OK;
}

/* ---------------------------------------------------------------------------------------------- */
/* queries                                                                                         */

int vtg_wheelset_is_rigid(const vtg_wheelset *ws)
{
  return ws ? ws->rigid : -1;
}

size_t vtg_wheelset_mode_count(const vtg_wheelset *ws)
{
  return ws ? ws->nm : 0;
}

size_t vtg_wheelset_dof_count(const vtg_wheelset *ws)
{
  return ws ? ws->n : 0;
}

const char *vtg_wheelset_dof_name(const vtg_wheelset *ws, size_t i)
{
  return ws && i < ws->n ? ws->dofname[i] : NULL;
}

int vtg_wheelset_mode_frequency(const vtg_wheelset *ws, size_t k, double *f_Hz)
{
  if (!ws || !f_Hz) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "vtg_wheelset_mode_frequency: NULL argument");
  if (k >= ws->nm)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "vtg_wheelset_mode_frequency: mode %zu out of range (N = %zu)", k, ws->nm);
  *f_Hz = ws->freq[k];
  return VTG_OK;
}

const char *vtg_wheelset_mode_type(const vtg_wheelset *ws, size_t k)
{
  return ws && k < ws->nm ? ws->type[k] : NULL;
}

const char *vtg_wheelset_mode_description(const vtg_wheelset *ws, size_t k)
{
  return ws && k < ws->nm ? ws->desc[k] : NULL;
}

int vtg_wheelset_mass_properties(const vtg_wheelset *ws, double out[4])
{
  if (!ws || !out) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "vtg_wheelset_mass_properties: NULL argument");
  memcpy(out, ws->mass_used, 4 * sizeof(double));
  return VTG_OK;
}

int vtg_wheelset_model_mass_properties(const vtg_wheelset *ws, double out[5])
{
  if (!ws || !out)
    return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "vtg_wheelset_model_mass_properties: NULL argument");
  memcpy(out, ws->mass_model, 5 * sizeof(double));
  return VTG_OK;
}

int vtg_wheelset_point_position(const vtg_wheelset *ws, int point, double pos[3])
{
  if (!ws || !pos) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "vtg_wheelset_point_position: NULL argument");
  if (point < 0 || point >= VTG_WHEELSET_NPOINTS)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "vtg_wheelset_point_position: point %d out of range (0..4)", point);
  memcpy(pos, ws->pos[point], 3 * sizeof(double));
  return VTG_OK;
}

int vtg_wheelset_mode_shape(const vtg_wheelset *ws, size_t k, int point, double shape[6])
{
  if (!ws || !shape) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "vtg_wheelset_mode_shape: NULL argument");
  if (k >= ws->nm) return vtg__fail(ws->ctx, VTG_E_RANGE, "vtg_wheelset_mode_shape: mode %zu out of range (N = %zu)", k, ws->nm);
  if (point < 0 || point >= VTG_WHEELSET_NPOINTS)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "vtg_wheelset_mode_shape: point %d out of range (0..4)", point);
  for (int r = 0; r < 6; ++r) shape[r] = VTG__WS_P(ws, point, r, 6 + k);
  return VTG_OK;
}

static int check_n(const vtg_wheelset *ws, const char *fn, size_t n)
{
  if (n != ws->n)
    return vtg__fail(ws->ctx, VTG_E_DIM, "%s: n = %zu but the wheelset has %zu coordinates", fn, n, ws->n);
  return VTG_OK;
}

int vtg_wheelset_generalized_mass(const vtg_wheelset *ws, double *m, size_t n)
{
  static const char *fn = "vtg_wheelset_generalized_mass";
  if (!ws || !m) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  int rc = check_n(ws, fn, n);
  if (rc) return rc;
  memcpy(m, ws->mdiag, n * sizeof(double));
  return VTG_OK;
}

int vtg_wheelset_matrices(const vtg_wheelset *ws, double *K, double *D, double *G, double *Kc, size_t n)
{
  static const char *fn = "vtg_wheelset_matrices";
  if (!ws) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: 'ws' is NULL", fn);
  int rc = check_n(ws, fn, n);
  if (rc) return rc;
  if (K) memset(K, 0, n * n * sizeof(double));
  if (D) memset(D, 0, n * n * sizeof(double));
  if (Kc) memset(Kc, 0, n * n * sizeof(double));
  for (size_t i = 0; i < n; ++i) {
    if (K) K[i * n + i] = ws->kdiag[i];
    if (D) D[i * n + i] = ws->ddiag[i];
  }
  if (G) memcpy(G, ws->G, n * n * sizeof(double));
  if (Kc && ws->Kc)
    for (size_t a = 0; a < ws->nm; ++a)
      for (size_t b = 0; b < ws->nm; ++b) Kc[(6 + a) * n + 6 + b] = ws->Kc[a * ws->nm + b];
  return VTG_OK;
}

static int check_state(const vtg_wheelset *ws, const char *fn, const double *q, const double *qd, size_t n)
{
  if (!q || !qd) return vtg__fail(ws->ctx, VTG_E_INVALID_ARG, "%s: state array is NULL", fn);
  int rc = check_n(ws, fn, n);
  if (rc) return rc;
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i]))
      return vtg__fail(ws->ctx, VTG_E_NONFINITE, "%s: coordinate '%s' is not finite (q %g, qd %g)", fn, ws->dofname[i],
                       q[i], qd[i]);
  return VTG_OK;
}

/* f += -Omega G qd - Omega^2 Kc q + Omega^2 c: the spin terms of eq. 16 */
void vtg__ws_add_spin_forces(const vtg_wheelset *ws, const double *q, const double *qd, double *f)
{
  size_t n = ws->n, nm = ws->nm;
  double Om = qd[VTG_WHEELSET_BETA];
  for (size_t i = 0; i < n; ++i) {
    const double *gi = ws->G + i * n;
    double s = 0;
    for (size_t j = 0; j < n; ++j) s += gi[j] * qd[j];
    f[i] -= Om * s;
  }
  if (ws->Kc)
    for (size_t a = 0; a < nm; ++a) {
      const double *ka = ws->Kc + a * nm;
      double s = 0;
      for (size_t b = 0; b < nm; ++b) s += ka[b] * q[6 + b];
      f[6 + a] -= Om * Om * s;
    }
  if (ws->cf)
    for (size_t a = 0; a < nm; ++a) f[6 + a] += Om * Om * ws->cf[a];
}

/* f = -K q - D qd - Omega G qd - Omega^2 Kc q + Omega^2 c   (eq. 16 with the rigid coordinates) */
static void internal(const vtg_wheelset *ws, const double *q, const double *qd, double *f)
{
  for (size_t i = 0; i < ws->n; ++i) f[i] = -ws->kdiag[i] * q[i] - ws->ddiag[i] * qd[i];
  vtg__ws_add_spin_forces(ws, q, qd, f);
}

int vtg_wheelset_internal_forces(const vtg_wheelset *ws, const double *q, const double *qd, size_t n, double *f)
{
  static const char *fn = "vtg_wheelset_internal_forces";
  if (!ws || !f) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  int rc = check_state(ws, fn, q, qd, n);
  if (rc) return rc;
  internal(ws, q, qd, f);
  return VTG_OK;
}

int vtg_wheelset_accelerations(const vtg_wheelset *ws, const double *q, const double *qd, const double *Q, size_t n,
                               double *qdd)
{
  static const char *fn = "vtg_wheelset_accelerations";
  if (!ws || !qdd) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  int rc = check_state(ws, fn, q, qd, n);
  if (rc) return rc;
  internal(ws, q, qd, qdd);
  for (size_t i = 0; i < n; ++i) qdd[i] = (qdd[i] + (Q ? Q[i] : 0.0)) / ws->mdiag[i];
  return VTG_OK;
}

int vtg_wheelset_point_kinematics(const vtg_wheelset *ws, int point, const double *q, const double *qd, size_t n,
                                  double disp[6], double vel[6])
{
  static const char *fn = "vtg_wheelset_point_kinematics";
  if (!ws) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: 'ws' is NULL", fn);
  if (point < 0 || point >= VTG_WHEELSET_NPOINTS)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "%s: point %d out of range (0..4)", fn, point);
  int rc = check_state(ws, fn, q, qd, n);
  if (rc) return rc;
  double Om = qd[VTG_WHEELSET_BETA];
  for (int r = 0; r < 6; ++r) {
    const double *pr = &VTG__WS_P(ws, point, r, 0), *cr = &VTG__WS_C(ws, point, r, 0);
    double d = 0, v = 0;
    for (size_t j = 0; j < n; ++j) {
      if (j != VTG_WHEELSET_BETA) d += pr[j] * q[j];
      v += pr[j] * qd[j] + Om * cr[j] * q[j];
    }
    if (disp) disp[r] = d;
    if (vel) vel[r] = v;
  }
  if (disp) disp[4] += q[VTG_WHEELSET_BETA];
  return VTG_OK;
}

int vtg_wheelset_add_point_load(const vtg_wheelset *ws, int point, const double load[6], double *Q, size_t n)
{
  static const char *fn = "vtg_wheelset_add_point_load";
  if (!ws || !load || !Q) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  if (point < 0 || point >= VTG_WHEELSET_NPOINTS)
    return vtg__fail(ws->ctx, VTG_E_RANGE, "%s: point %d out of range (0..4)", fn, point);
  int rc = check_n(ws, fn, n);
  if (rc) return rc;
  if ((rc = vtg__check_finite_array(ws->ctx, load, 6, fn, "load"))) return rc;
  for (int r = 0; r < 6; ++r) {
    if (load[r] == 0.0) continue;
    const double *pr = &VTG__WS_P(ws, point, r, 0);
    for (size_t j = 0; j < n; ++j) Q[j] += pr[j] * load[r];
  }
  return VTG_OK;
}
