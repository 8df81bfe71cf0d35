/* The step limit that the damping of the wheel-rail creep forces sets on the slab track (docs/timestep.md), for
 * the wheel-rail coupling (include/vtgear/coupling.h): vtg_wheel_rail_coupling_creep_rate and _creep_check.
 *
 * The creep forces are viscous in the slip velocity (Kalker's linear theory behind Wang et al. eq. 11:
 * F_y = -f22 eta, eta = (v_wheel - v_rail) / V), so each contact is a damper of about f22 / V = 1e5 N s/m at
 * 300 km/h between the wheel and the rail head. On the rail side it acts on the rail's modal mass at the
 * contact point (unit modal mass: 1 / m_eff = sum_k phi_k(x)^2 over the rail modes of eqs. 5-7), which is
 * small because the window keeps every rail mode below track.rail.cutoff_Hz: about 10 kg laterally and,
 * through the head height, about 1.8 kg from the ~1400 torsion modes. Together with the pad dampers of the
 * fasteners nearby this makes an overdamped fast mode of rate lambda = 8e4..1.1e5 1/s at 300 km/h (the rate
 * peaks when a wheel stands over a fastener): of no physical interest, but Zhai's explicit velocity update
 * (Zhai 1996, IJNME 39, eq. 2) is stable on a real rate -lambda only for lambda dt < 2 / (1 + 2 phi)
 * (docs/solver.md). Beyond that the mode grows step by step (period 2 steps) until the creep force saturates
 * at mu N: a bounded oscillation of +-15-20 kN in the lateral wheel-rail force that the run does not report
 * and that changes the lateral response (docs/timestep.md). The integrator's stable-step check sees neither
 * this damping (it checks stiffness and internal states only) nor the contact at all (the slab track's
 * callback declares no hints over the 8000+ track modes), hence this check.
 *
 * The rate is measured on the built system, so every damper counts (creep, pads, suspension): the dominant
 * eigenvalue of d qdd / d qd (power iteration on central differences of vtg_system_evaluate at the static
 * start: free rolling, so the creep coefficients are the linear, unsaturated ones) at npos wheel positions
 * over one fastener bay, on the design geometry (the irregularity is switched off for the probe). Each position
 * moves the time (every wheel runs on by the same distance) and lowers every wheelset by the change of the rail
 * deflection under it, so the static wheel loads stay. Dynamic loads change the rate (f22 grows with the load),
 * so runs on an irregular track keep a margin below the limit (docs/timestep.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "params/param_def.h"
#include "vtgear/system.h"
#include "vtgear/track.h"

enum { NPOS = 12, ITERS = 150 };

/* Dominant eigenvalue magnitude of d qdd / d qd at the system's state (t, q, qd0); w: 2 n work values, v on
 * entry the start vector, on exit the dominant direction. Returns the Rayleigh quotient's sign in *decays. */
static int velocity_rate(vtg_system *sys, double t, const double *q, const double *qd0, double *v, double *w,
                         double *rate, int *decays)
{
  const size_t n = vtg_system_dof_count(sys);
  double *ap = w, *am = w + n;
  int rc = VTG_OK;
  *rate = 0.0;
  *decays = 1;
  for (int it = 0; it < ITERS && !rc; ++it) {
    double nv = 0.0;
    for (size_t i = 0; i < n; ++i) nv += v[i] * v[i];
    nv = sqrt(nv);
    if (!(nv > 0.0)) break;
    const double eps = 1e-5; /* m/s over the whole vector: creepages of 1e-7, the linear range */
    for (size_t i = 0; i < n; ++i) {
      v[i] *= eps / nv;
      ap[i] = qd0[i] + v[i];
      am[i] = qd0[i] - v[i];
    }
    if ((rc = vtg_system_set_state(sys, t, q, ap)) || (rc = vtg_system_evaluate(sys, ap))) break;
    if ((rc = vtg_system_set_state(sys, t, q, am)) || (rc = vtg_system_evaluate(sys, am))) break;
    double nw = 0.0, dot = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double jv = 0.5 * (ap[i] - am[i]);
      dot += jv * v[i];
      nw += jv * jv;
      v[i] = jv;
    }
    *rate = sqrt(nw) / eps;
    *decays = dot <= 0.0;
  }
  return rc;
}

/* q with every wheelset lowered by the change of the rail deflection under it from x to x + dx */
static int shift_wheels(const vtg_wheel_rail_coupling *c, const double *q0, const double *qd0, double t0, double dx,
                        double *q, size_t n)
{
  memcpy(q, q0, n * sizeof *q);
  for (size_t j = 0; j < c->nws; ++j) {
    const size_t wz = c->ws[j].first + 2;
    const double x = c->ws[j].x0 + c->speed * t0 + q0[c->ws[j].first];
    double dz = 0.0;
    for (int s = 0; s < 2; ++s)
      for (int e = 0; e < 2; ++e) {
        double ev[VTG_TRACK_EVAL_COUNT];
        int rc = vtg_track_rail_eval(c->track, q0 + c->rail.first, qd0 + c->rail.first, c->rail.n, s,
                                     x + (e ? dx : 0.0), ev);
        if (rc) return rc;
        dz += (e ? 0.5 : -0.5) * ev[VTG_TRACK_EVAL_Z];
      }
    q[wz] += dz;
  }
  return VTG_OK;
}

int vtg_wheel_rail_coupling_creep_rate(vtg_wheel_rail_coupling *c, vtg_system *sys, const vtg_params *p, double rate[],
                                       size_t npos)
{
  static const char *func = "vtg_wheel_rail_coupling_creep_rate";
  vtg_context *ctx = sys ? vtg_system_context(sys) : NULL;
  if (!c || !sys || !p || !rate || npos == 0) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL argument", func);
  if (c->rail_kind != VTG__RAIL_SLAB || !c->track)
    return vtg__fail(ctx, VTG_E_STATE, "%s: the wheelsets are not on a slab track bound to a system", func);
  double bay = 0.0;
  int rc = vtg__param_get(p, "track.fastener.spacing", &bay);
  if (rc) return vtg__fail(ctx, rc, "%s: cannot read track.fastener.spacing", func);
  const size_t n = vtg_system_dof_count(sys);
  double *buf = vtg__calloc(ctx, 6 * n, sizeof *buf);
  if (!buf) return VTG_E_NOMEM;
  double *q0 = buf, *qd0 = buf + n, *q = buf + 2 * n, *v = buf + 3 * n, *w = buf + 4 * n, t0 = 0.0;
  rc = vtg_system_get_state(sys, &t0, q0, qd0);
  struct vtg_irregularity *irr = c->irr;
  c->irr = NULL; /* on the design geometry: the static start does not include the irregularity either */
  for (size_t i = 0; i < n; ++i) v[i] = 1.0 + 0.5 * sin(1.7 * (double)i); /* any start with all DOFs in it */
  for (size_t k = 0; k < npos && !rc; ++k) {
    const double dx = bay * (double)k / (double)npos;
    int decays = 1;
    if ((rc = shift_wheels(c, q0, qd0, t0, dx, q, n))) break;
    if ((rc = velocity_rate(sys, t0 + dx / c->speed, q, qd0, v, w, &rate[k], &decays))) break;
    if (!decays) rate[k] = 0.0; /* a growing direction is not a damping rate (none seen) */
  }
  c->irr = irr;
  int rc2 = vtg_system_set_state(sys, t0, q0, qd0);
  vtg__free(buf);
  return rc ? rc : rc2;
}

int vtg_wheel_rail_coupling_creep_check(vtg_wheel_rail_coupling *c, vtg_system *sys, const vtg_params *p,
                                        const vtg_creep_step_policy *policy, double *dt_use)
{
  static const char *func = "vtg_wheel_rail_coupling_creep_check";
  vtg_context *ctx = sys ? vtg_system_context(sys) : NULL;
  if (!c || !sys || !p) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL argument", func);
  double integ = 0, check = 0, phi = 0, dt = 0, impl = 0, rate[NPOS];
  int rc = vtg__param_get(p, "solver.integrator", &integ);
  if (!rc) rc = vtg__param_get(p, "solver.stability_check", &check);
  if (!rc) rc = vtg__param_get(p, "solver.zhai_phi", &phi);
  if (!rc) rc = vtg__param_get(p, "solver.dt", &dt);
  if (!rc) rc = vtg__param_get(p, "contact.creep.implicit", &impl);
  if (rc) return vtg__fail(ctx, rc, "%s: cannot read the solver keys of the creep step check", func);
  if (!dt_use) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL step output", func);
  *dt_use = dt;
  const int adapt = policy && policy->adapt;
  const double margin = adapt ? policy->margin : 1.0, srate = adapt ? policy->sample_rate : 0.0;
  if (adapt && !(margin > 0.0 && margin <= 1.0 && srate > 0.0 && isfinite(srate)))
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: policy margin %g (0..1] and sample rate %g Hz (> 0)", func, margin,
                     srate);
  if (c->rail_kind != VTG__RAIL_SLAB) return VTG_OK;
  if (integ != 0.0 || (check == 2.0 && !adapt)) return VTG_OK; /* choice 0 = zhai; stability_check 2 = off */
  if (impl == 1.0) {
    /* contact.creep.implicit = on: the implicit update bounds the creep damping's share of the rate by
     * contact.creep.implicit_target / dt (docs/timestep.md §8), so no probe; the step stays solver.dt */
    vtg__log(ctx, VTG_LOG_INFO, "%s: contact.creep.implicit = on: no creep-damping step limit probe, dt = %.4g s",
             func, dt);
    return VTG_OK;
  }
  if ((rc = vtg_wheel_rail_coupling_creep_rate(c, sys, p, rate, NPOS))) return rc;
  double lmin = INFINITY, lmax = 0.0;
  for (int k = 0; k < NPOS; ++k) {
    lmin = fmin(lmin, rate[k]);
    lmax = fmax(lmax, rate[k]);
  }
  /* The peak over the bay decides: the observed onsets at 200, 300 and 400 km/h lie within 3 % of
   * lim / lmax, while the bay average of the growth would allow 10-15 % more (docs/timestep.md). */
  const double lim = 2.0 / (1.0 + 2.0 * phi);
  if (adapt && lmax * dt > margin * lim) {
    /* policy adapt (the runs' vehicle.run.dt_policy = creep_limit): margin x the limit, rounded down to a whole
     * number of steps per sample so that a recorder keeps the sample rate exactly (decimation = 1 / (rate dt)) */
    const double steps = ceil(1.0 / (srate * margin * lim / lmax));
    vtg__log(ctx, VTG_LOG_INFO,
             "%s: step policy creep_limit: dt %.4g s -> %.4g s (%.3g x the creep-damping limit %.4g s, "
             "%.0f steps per sample)", func, dt, 1.0 / (srate * steps), margin, lim / lmax, steps);
    dt = 1.0 / (srate * steps);
    *dt_use = dt;
  }
  if (check == 2.0) return VTG_OK;
  char msg[640];
  snprintf(msg, sizeof msg,
           "%s: solver.dt = %.4g s against the creep damping of the wheels on the slab track's rail modes: fast "
           "rate %.4g..%.4g 1/s over a fastener bay at %.4g m/s, rate*dt up to %.3g (Zhai's limit %.3g for "
           "phi = %g: dt <= %.4g s)",
           func, dt, lmin, lmax, c->speed, lmax * dt, lim, phi, lim / lmax);
  if (lmax * dt <= lim) {
    vtg__log(ctx, VTG_LOG_INFO, "%s", msg);
    return VTG_OK;
  }
  char full[900];
  snprintf(full, sizeof full, "%s: the run would settle into a step-by-step oscillation of the creep forces "
                              "bounded by friction (docs/timestep.md); use a smaller solver.dt or "
                              "vehicle.run.dt_policy = creep_limit", msg);
  if (check == 0.0) return vtg__fail(ctx, VTG_E_UNSTABLE, "%s", full);
  vtg__log(ctx, VTG_LOG_WARNING, "%s", full);
  return VTG_OK;
}
