/* Gear mesh force element: dynamic transmission error, backlash, eccentricity, damping
 * (Wang et al., eqs. 1-3, written in the frames of docs/conventions.md; see docs/gear.md). */
#include <math.h>
#include <string.h>
#include "core/internal.h"
#include "params/param_def.h"
#include "gear/gear_internal.h"

struct vtg_gear_mesh {
  vtg_context *ctx;
  vtg_gear_pair *pair;
  double s;   /* +1 pinion ahead of the wheel, -1 behind */
  double h;   /* +1 right-hand pinion, -1 left */
  double lp;  /* housing CG to pinion centre, m */
  double ep, php, eg, phg, ste_a, ste_ph;
  int contact;
  size_t separations, back_contacts;
};

static const char *const qname[VTG_GEAR_NQ] = {"pinion_y", "pinion_z", "pinion_rot", "wheel_y",
                                               "wheel_z", "wheel_rot", "housing_z", "housing_pitch"};

int vtg_gear_mesh_create(vtg_context *ctx, const vtg_params *params, vtg_gear_mesh **out)
{
  const char *fn = "vtg_gear_mesh_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc;
  if ((rc = vtg__check_ptr(ctx, out, fn, "out")) || (rc = vtg__check_ptr(ctx, params, fn, "params"))) return rc;
  vtg_gear_mesh *m = vtg__calloc(ctx, 1, sizeof *m);
  if (!m) return VTG_E_NOMEM;
  m->ctx = ctx;
  rc = vtg__gear_pair_make(ctx, params, &m->pair);
  if (rc) {
    vtg__free(m);
    return rc;
  }
  double pos, hand;
  const char *keys[] = {"gear.pinion_position", "gear.hand", "gear.housing.pinion_offset", "gear.pinion.eccentricity",
                        "gear.pinion.eccentricity_phase", "gear.wheel.eccentricity", "gear.wheel.eccentricity_phase",
                        "gear.ste_amplitude", "gear.ste_phase"};
  double *dst[] = {&pos, &hand, &m->lp, &m->ep, &m->php, &m->eg, &m->phg, &m->ste_a, &m->ste_ph};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i)
    if ((rc = vtg__param_get(params, keys[i], dst[i]))) {
      vtg__fail(ctx, rc, "%s: cannot read '%s'", fn, keys[i]);
      vtg_gear_mesh_destroy(m);
      return rc;
    }
  m->s = (int)pos == 0 ? 1.0 : -1.0;
  m->h = (int)hand == 0 ? 1.0 : -1.0;
  m->contact = 1;
  *out = m;
  return VTG_OK;
}

void vtg_gear_mesh_destroy(vtg_gear_mesh *m)
{
  if (!m) return;
  vtg_gear_pair_destroy(m->pair);
  vtg__free(m);
}

const vtg_gear_pair *vtg_gear_mesh_pair(const vtg_gear_mesh *m) { return m ? m->pair : NULL; }

static int check_state(const vtg_gear_mesh *m, const double q[], const double qd[], const char *fn)
{
  if (!m) return VTG_E_INVALID_ARG;
  if (!q || !qd) return vtg__fail(m->ctx, VTG_E_INVALID_ARG, "%s: q or qdot is NULL", fn);
  for (int i = 0; i < VTG_GEAR_NQ; ++i) {
    if (!isfinite(q[i])) return vtg__fail(m->ctx, VTG_E_NONFINITE, "%s: q[%d] (%s) is not finite", fn, i, qname[i]);
    if (!isfinite(qd[i])) return vtg__fail(m->ctx, VTG_E_NONFINITE, "%s: qdot[%d] (%s) is not finite", fn, i, qname[i]);
  }
  return VTG_OK;
}

/* The force law; no checks (the rig calls it in its time loop). */
int vtg__gear_mesh_force(const vtg_gear_mesh *m, const double q[], const double qd[], double gf[], double out[])
{
  const vtg_gear_pair *p = m->pair;
  const double s = m->s, tb = tan(p->beta_b) * m->h;
  const double rb1 = p->g[0].rb, rb2 = p->g[1].rb;
  const double z1 = p->g[0].z;
  double thp = q[VTG_GEAR_Q_PINION_ROT], thg = q[VTG_GEAR_Q_WHEEL_ROT];
  double cp = cos(thp + m->php), sp = sin(thp + m->php);
  double cg = cos(thg + m->phg), sg = sin(thg + m->phg);
  double cste = cos(z1 * thp + m->ste_ph), sste = sin(z1 * thp + m->ste_ph);
  /* pinion centre in the track frame: relative coordinates plus housing motion (eq. 2: Z_p + Z_gh) */
  double zp = q[VTG_GEAR_Q_PINION_Z] + q[VTG_GEAR_Q_HOUSING_Z] - s * m->lp * q[VTG_GEAR_Q_HOUSING_PITCH];
  double zpd = qd[VTG_GEAR_Q_PINION_Z] + qd[VTG_GEAR_Q_HOUSING_Z] - s * m->lp * qd[VTG_GEAR_Q_HOUSING_PITCH];
  /* gradient of the transmission error with respect to q */
  double g[VTG_GEAR_NQ];
  g[VTG_GEAR_Q_PINION_Y] = tb;
  g[VTG_GEAR_Q_WHEEL_Y] = -tb;
  g[VTG_GEAR_Q_PINION_Z] = -s;
  g[VTG_GEAR_Q_HOUSING_Z] = -s;
  g[VTG_GEAR_Q_HOUSING_PITCH] = m->lp;
  g[VTG_GEAR_Q_WHEEL_Z] = s;
  g[VTG_GEAR_Q_PINION_ROT] = rb1 - s * m->ep * cp - m->ste_a * z1 * cste;
  g[VTG_GEAR_Q_WHEEL_ROT] = -rb2 + s * m->eg * cg;
  double dte = rb1 * thp - rb2 * thg - s * (zp + m->ep * sp - q[VTG_GEAR_Q_WHEEL_Z] - m->eg * sg) +
               tb * (q[VTG_GEAR_Q_PINION_Y] - q[VTG_GEAR_Q_WHEEL_Y]) - m->ste_a * sste;
  double rate = rb1 * qd[VTG_GEAR_Q_PINION_ROT] - rb2 * qd[VTG_GEAR_Q_WHEEL_ROT] -
                s * (zpd + m->ep * cp * qd[VTG_GEAR_Q_PINION_ROT] - qd[VTG_GEAR_Q_WHEEL_Z] - m->eg * cg * qd[VTG_GEAR_Q_WHEEL_ROT]) +
                tb * (qd[VTG_GEAR_Q_PINION_Y] - qd[VTG_GEAR_Q_WHEEL_Y]) - m->ste_a * z1 * cste * qd[VTG_GEAR_Q_PINION_ROT];
  double k = vtg__gear_k_at(p, thp);
  double F = 0.0;
  int contact = 0;
  /* dead zone [-backlash, 0]: drive flanks for dte > 0, back flanks below -backlash;
   * damping only in contact, and a flank never pulls */
  if (dte > 0.0) {
    F = k * dte + p->c_mesh * rate;
    if (F < 0.0) F = 0.0;
    contact = 1;
  } else if (dte < -p->backlash) {
    F = k * (dte + p->backlash) + p->c_mesh * rate;
    if (F > 0.0) F = 0.0;
    contact = -1;
  }
  if (gf)
    for (int i = 0; i < VTG_GEAR_NQ; ++i) gf[i] = -F * g[i];
  if (out) {
    out[VTG_GEAR_OUT_DMF] = F;
    out[VTG_GEAR_OUT_DTE] = dte;
    out[VTG_GEAR_OUT_STIFFNESS] = k;
    out[VTG_GEAR_OUT_CONTACT] = contact;
    out[VTG_GEAR_OUT_AXIAL] = -F * tb;
    out[VTG_GEAR_OUT_DTE_RATE] = rate;
  }
  return contact;
}

int vtg_gear_mesh_evaluate(const vtg_gear_mesh *m, const double q[], const double qd[], double gf[], double out[])
{
  int rc = check_state(m, q, qd, "vtg_gear_mesh_evaluate");
  if (rc) return rc;
  vtg__gear_mesh_force(m, q, qd, gf, out);
  return VTG_OK;
}

void vtg__gear_mesh_record(vtg_gear_mesh *m, int contact)
{
  if (m->contact != 0 && contact == 0) ++m->separations;
  if (contact == -1 && m->contact != -1) ++m->back_contacts;
  m->contact = contact;
}

int vtg_gear_mesh_accept(vtg_gear_mesh *m, const double q[], const double qd[])
{
  int rc = check_state(m, q, qd, "vtg_gear_mesh_accept");
  if (rc) return rc;
  vtg__gear_mesh_record(m, vtg__gear_mesh_force(m, q, qd, NULL, NULL));
  return VTG_OK;
}

int vtg_gear_mesh_counters(const vtg_gear_mesh *m, size_t *sep, size_t *back)
{
  if (!m) return VTG_E_INVALID_ARG;
  if (sep) *sep = m->separations;
  if (back) *back = m->back_contacts;
  return VTG_OK;
}

int vtg_gear_mesh_reset(vtg_gear_mesh *m)
{
  if (!m) return VTG_E_INVALID_ARG;
  m->separations = m->back_contacts = 0;
  m->contact = 1;
  return VTG_OK;
}

/* Eq. 3 of Wang et al., from z_c = e sin(theta + phi): W = -m d2(z_c)/dt2 = m e (w^2 sin - a cos). */
int vtg_gear_mesh_eccentric_inertia(const vtg_gear_mesh *m, double thp, double wp, double ap, double thg, double wg,
                                    double ag, double w[2])
{
  if (!m) return VTG_E_INVALID_ARG;
  if (!w) return vtg__fail(m->ctx, VTG_E_INVALID_ARG, "vtg_gear_mesh_eccentric_inertia: w is NULL");
  const double v[6] = {thp, wp, ap, thg, wg, ag};
  for (int i = 0; i < 6; ++i)
    if (!isfinite(v[i])) return vtg__fail(m->ctx, VTG_E_NONFINITE, "vtg_gear_mesh_eccentric_inertia: argument %d is not finite", i + 1);
  const vtg_gear_pair *p = m->pair;
  w[0] = p->g[0].mass * m->ep * (wp * wp * sin(thp + m->php) - ap * cos(thp + m->php));
  w[1] = p->g[1].mass * m->eg * (wg * wg * sin(thg + m->phg) - ag * cos(thg + m->phg));
  return VTG_OK;
}

/* For the rig (sign conventions). */
double vtg__gear_mesh_s(const vtg_gear_mesh *m) { return m->s; }
double vtg__gear_mesh_h(const vtg_gear_mesh *m) { return m->h; }
double vtg__gear_mesh_lp(const vtg_gear_mesh *m) { return m->lp; }
