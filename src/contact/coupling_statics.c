/* Static equilibrium of the wheel-rail interface (include/vtgear/coupling.h): the contact approach of a wheelset
 * under its static load on undeflected rails (bisection on the element's vertical force), and the static start
 * of a coupled system: the slab track deflected under the static wheel loads (vtg_track_static_solve), every
 * body lowered onto the deflected rails (docs/vehicle.md §6, "Static start"). */
#include <math.h>
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "vtgear/track.h"

int vtg_wheel_rail_coupling_contact_approach(vtg_wheel_rail_coupling *c, size_t wheelset, double load, double *z)
{
  static const char *func = "vtg_wheel_rail_coupling_contact_approach";
  if (!c) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(c->ctx, z, func, "z");
  if (!rc) rc = vtg__check_finite(c->ctx, load, func, "load");
  if (rc) return rc;
  if (wheelset >= c->nws)
    return vtg__fail(c->ctx, VTG_E_RANGE, "%s: wheelset %zu of %zu", func, wheelset, c->nws);
  /* a rigid wheelset of the same element and CG offset: the elastic modes carry no static load here */
  vtg__coupling_ws w = c->ws[wheelset];
  w.absolute_spin = 0; /* rolling freely */
  double lo = -2e-3, hi = 2e-4, q[6] = {0}, qd[6] = {0}, f[6];
  for (int it = 0; it < 80; ++it) {
    double ws[VTG_WS_N], rail[2 * VTG_RS_N] = {0}, ld[12];
    q[2] = 0.5 * (lo + hi);
    vtg__coupling_ws_input(c, &w, q, qd, ws);
    if ((rc = vtg_wheel_rail_evaluate(w.e, ws, rail, NULL, ld))) return rc;
    memset(f, 0, sizeof f);
    vtg__coupling_ws_add_forces(&w, ld, f);
    if (f[2] > load) lo = q[2];
    else hi = q[2];
  }
  *z = 0.5 * (lo + hi);
  return VTG_OK;
}

/* the slab track deflected under the static wheel loads; the mean rail deflection under the wheels in *z_rail */
static int slab_static(vtg_wheel_rail_coupling *c, double *q, size_t n, double *z_rail)
{
  vtg_context *ctx = c->ctx;
  const size_t nt = c->rail.n, first = c->rail.first, nl = 2 * c->nws;
  if (first + nt > n)
    return vtg__fail(ctx, VTG_E_DIM, "vtg_wheel_rail_coupling_static_start: %zu DOFs, track needs %zu", n, first + nt);
  int rails[2 * VTG__COUPLING_MAX_WS];
  double x[2 * VTG__COUPLING_MAX_WS], fz[2 * VTG__COUPLING_MAX_WS];
  for (size_t j = 0; j < c->nws; ++j)
    for (int s = 0; s < 2; ++s) {
      rails[2 * j + s] = s;
      x[2 * j + s] = c->ws[j].x0;
      fz[2 * j + s] = -c->ws[j].load[s];
    }
  int rc = vtg_track_static_solve(c->track, nl, rails, x, NULL, fz, NULL, q + first, nt);
  if (rc) return rc;
  double zsum = 0.0, ev[VTG_TRACK_EVAL_COUNT];
  for (size_t j = 0; j < c->nws; ++j)
    for (int s = 0; s < 2; ++s) {
      /* only the deflection is read: the displacements stand in for the (unused) velocities */
      if ((rc = vtg_track_rail_eval(c->track, q + first, q + first, nt, s, c->ws[j].x0, ev))) return rc;
      zsum += ev[VTG_TRACK_EVAL_Z];
    }
  *z_rail = zsum / (double)nl;
  return VTG_OK;
}

int vtg_wheel_rail_coupling_static_start(vtg_wheel_rail_coupling *c, vtg_system *sys, double *q, size_t n, double *dz)
{
  static const char *func = "vtg_wheel_rail_coupling_static_start";
  if (!c) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(c->ctx, sys, func, "sys");
  if (!rc) rc = vtg__check_ptr(c->ctx, q, func, "q");
  if (rc) return rc;
  if (c->rail_kind == VTG__RAIL_NONE || c->nws == 0)
    return vtg__fail(c->ctx, VTG_E_STATE, "%s: no wheelset or no track", func);
  if (n != vtg_system_dof_count(sys))
    return vtg__fail(c->ctx, VTG_E_DIM, "%s: %zu values for %zu DOFs", func, n, vtg_system_dof_count(sys));
  double z_rail = 0.0, z_contact = 0.0;
  if (c->rail_kind == VTG__RAIL_SLAB) {
    if (!c->track) return vtg__fail(c->ctx, VTG_E_STATE, "%s: not bound to a system", func);
    if ((rc = slab_static(c, q, n, &z_rail))) return rc;
  }
  if ((rc = vtg_wheel_rail_coupling_contact_approach(c, 0, c->ws[0].load[0] + c->ws[0].load[1], &z_contact))) return rc;
  const double d = z_contact + z_rail;
  const size_t r0 = c->rail.first, r1 = c->rail.first + c->rail.n;
  for (size_t i = 0; i < n; ++i) {
    if (i >= r0 && i < r1) continue;
    const char *name = vtg_system_dof_name(sys, i);
    const size_t len = strlen(name);
    if (len > 2 && strcmp(name + len - 2, ".z") == 0) q[i] = d;
  }
  if (dz) *dz = d;
  return VTG_OK;
}

/* Lateral positions (m, from the wheelset CG) of the two static contact points of wheelset j, rolling freely at
 * its contact approach on undeflected rails. */
static int contact_arms(vtg_wheel_rail_coupling *c, size_t j, double arm[2])
{
  vtg__coupling_ws w = c->ws[j];
  w.absolute_spin = 0;
  double z = 0.0, q[6] = {0}, qd[6] = {0}, ws[VTG_WS_N], rail[2 * VTG_RS_N] = {0}, ld[12];
  int rc = vtg_wheel_rail_coupling_contact_approach(c, j, w.load[0] + w.load[1], &z);
  q[2] = z;
  vtg__coupling_ws_input(c, &w, q, qd, ws);
  if (!rc) rc = vtg_wheel_rail_evaluate(w.e, ws, rail, NULL, ld);
  for (int s = 0; !rc && s < 2; ++s) {
    double o[VTG_CO_N], nsum = 0.0, ysum = 0.0;
    for (int k = 0; k < 2; ++k)
      if (vtg_wheel_rail_contact(w.e, s, k, o) == VTG_OK && o[VTG_CO_NORMAL] > 0.0) {
        nsum += o[VTG_CO_NORMAL];
        ysum += o[VTG_CO_NORMAL] * o[VTG_CO_Y];
      }
    if (!(nsum > 0.0)) return vtg__fail(c->ctx, VTG_E_RANGE, "wheelset %zu: no static contact on the %s", j + 1,
                                        s ? "right" : "left");
    arm[s] = ysum / nsum - w.cgy; /* the geometric centre on the track centre line, the CG at +cgy */
  }
  return rc;
}

int vtg_wheel_rail_coupling_static_loads(vtg_wheel_rail_coupling *c, vtg_system *sys, const double *q, size_t n,
                                         double *loads)
{
  static const char *func = "vtg_wheel_rail_coupling_static_loads";
  if (!c) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(c->ctx, sys, func, "sys");
  if (!rc) rc = vtg__check_ptr(c->ctx, q, func, "q");
  if (rc) return rc;
  if (c->rail_kind == VTG__RAIL_NONE) return vtg__fail(c->ctx, VTG_E_STATE, "%s: no track", func);
  if (n != vtg_system_dof_count(sys))
    return vtg__fail(c->ctx, VTG_E_DIM, "%s: %zu values for %zu DOFs", func, n, vtg_system_dof_count(sys));
  double arm[VTG__COUPLING_MAX_WS][2];
  for (size_t j = 0; j < c->nws; ++j)
    if ((rc = contact_arms(c, j, arm[j]))) return rc;
  double *buf = vtg__calloc(c->ctx, 4 * n, sizeof *buf), t0 = 0.0;
  if (!buf) return VTG_E_NOMEM;
  double *q0 = buf, *qd0 = buf + n, *ql = buf + 2 * n, *qdd = buf + 3 * n;
  rc = vtg_system_get_state(sys, &t0, q0, qd0);
  const size_t r0 = c->rail.first, r1 = c->rail.first + c->rail.n;
  for (size_t i = 0; i < n; ++i) { /* every body 10 mm up: the suspension keeps its deflections, no wheel touches */
    const char *name = vtg_system_dof_name(sys, i);
    const size_t len = strlen(name);
    ql[i] = q[i] + ((i < r0 || i >= r1) && len > 2 && strcmp(name + len - 2, ".z") == 0 ? 0.01 : 0.0);
  }
  if (!rc) rc = vtg_system_set_state(sys, t0, ql, NULL);
  if (!rc) rc = vtg_system_evaluate(sys, qdd);
  for (size_t j = 0; !rc && j < c->nws; ++j) {
    vtg__coupling_ws *w = &c->ws[j];
    /* what the wheels must carry: N_l + N_r = -F_z, y_l N_l + y_r N_r = -M_x (moments about the CG) */
    const double fz = vtg_system_dof_mass(sys, w->first + 2) * qdd[w->first + 2];
    const double mx = vtg_system_dof_mass(sys, w->first + 3) * qdd[w->first + 3];
    const double yl = arm[j][0], yr = arm[j][1];
    const double nl = (-mx + yr * fz) / (yl - yr), nr = -fz - nl;
    if (!(nl > 0.0 && nr > 0.0)) {
      rc = vtg__fail(c->ctx, VTG_E_RANGE, "%s: wheelset %zu ('%s') would lift a wheel under gravity (left %g N, "
                     "right %g N)", func, j + 1, w->name, nl, nr);
      break;
    }
    w->load[0] = nl;
    w->load[1] = nr;
    if (loads) {
      loads[2 * j] = nl;
      loads[2 * j + 1] = nr;
    }
  }
  const int rc2 = vtg_system_set_state(sys, t0, q0, qd0);
  vtg__free(buf);
  return rc ? rc : rc2;
}
