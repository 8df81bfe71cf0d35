/* The wheel-rail coupling's linearly-implicit creep update on the slab track (docs/timestep.md §8; the coupling of
 * include/vtgear/coupling.h, src/contact/coupling_eval.c): after each evaluation of the
 * system, Zhai's method calls this hook (src/solver/component.h, ops->implicit). For every wheelset it gives the
 * wheel-rail element (src/contact/creep_implicit.c) the slip accelerations' inputs, i.e. the accelerations of the
 * wheelset's velocity slots and of the rails under it, and the rails' point mobility there; the element returns the
 * correction of the creep forces, which goes into the accelerations of the wheelset and of the rail modes:
 * qdd += M^-1 B^T dF. Outputs (wheel_rail<j>.<side>.fx, fy, fz) get the correction too, so they report the force
 * that acts. */
#include <math.h>
#include <string.h>

#include "contact/contact_internal.h"
#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "solver/component.h"
#include "track/track_rails.h"
#include "vtgear/track.h"

/* Rails' mobility is refreshed after the wheel has run on by this much (its modal sum varies over the window,
 * slowly: the kept modes' sin^2 sum) */
static const double MOB_DX = 0.005; /* m */

/* The diagonal point mobility (Y, Z, roll) of both rails at x: unit loads through M^-1, in one pass per direction
 * (bit-identical to loading unit forces, scaling by M^-1 and summing the rates) */
static int rail_mobility(vtg_wheel_rail_coupling *st, const double *im, double x, double R[6])
{
  return vtg__track_rails_mobility(st->track, im, st->rail.n, x, R);
}

/* The slip-relevant rates of wheelset j (its velocity slots VTG_WS_* from the accelerations a) and of the rails
 * under it (VTG_RS_* rate slots) */
static int rates(vtg_wheel_rail_coupling *st, size_t j, const double *q, const double *a, double x,
                 double ws[VTG_WS_N], double rail[2 * VTG_RS_N], double extra[6], int *flex)
{
  const double *wa = a + st->ws[j].first, c = st->ws[j].cgy;
  memset(ws, 0, VTG_WS_N * sizeof *ws);
  ws[VTG_WS_VY] = wa[1];
  ws[VTG_WS_VZ] = wa[2] - c * wa[3];
  ws[VTG_WS_ROLL_RATE] = wa[3];
  ws[VTG_WS_YAW_RATE] = wa[5];
  ws[VTG_WS_SPEED] = wa[0] + c * wa[5];
  ws[VTG_WS_SPIN] = wa[4];
  int rc;
  *flex = st->ws[j].flex.ws != NULL;
  if (*flex) {
    /* the elastic velocity at the contacts is linear in the velocities at fixed q: its Jacobian times a */
    if ((rc = vtg__flex_contact_rate(&st->ws[j].flex, q + st->ws[j].first, wa, extra))) return rc;
  }
  double ev[6];
  if ((rc = vtg__track_rails_rate(st->track, a + st->rail.first, st->rail.n, x, ev))) return rc;
  memset(rail, 0, 2 * VTG_RS_N * sizeof *rail);
  for (int s = 0; s < 2; ++s) {
    rail[s * VTG_RS_N + VTG_RS_VY] = ev[3 * s];
    rail[s * VTG_RS_N + VTG_RS_VZ] = ev[3 * s + 1];
    rail[s * VTG_RS_N + VTG_RS_ROLL_RATE] = ev[3 * s + 2];
  }
  return VTG_OK;
}

int vtg__coupling_slab_implicit(void *self, vtg_context *ctx, const vtg_component_eval *ev, const double *inv_mass,
                                double dt, double *qdd)
{
  vtg_wheel_rail_coupling *st = self;
  const size_t nt = st->rail.n, first = st->rail.first;
  const double *im = inv_mass + first;
  if (!vtg__wheel_rail_implicit_on(st->ws[0].e)) return VTG_OK;
  if (!st->track) return vtg__fail(ctx, VTG_E_STATE, "slab_track: not bound to the built system (t = %.9g s)", ev->t);
  if (st->rail_unit < 0) {
    st->rail_unit = 1;
    for (size_t i = 0; i < nt; ++i) st->rail_unit &= im[i] == 1.0;
  }
  int rc;
  for (size_t j = 0; j < st->nws; ++j) {
    const double x = st->ws[j].x0 + st->speed * ev->t + ev->q[st->ws[j].first];
    if (st->mob_ok[j] && fabs(x - st->mob_x[j]) <= MOB_DX) continue;
    if ((rc = rail_mobility(st, im, x, st->mob[j]))) return rc;
    st->mob_x[j] = x;
    st->mob_ok[j] = 1;
  }
  /* the rail corrections of all wheelsets: straight into qdd for unit modal masses, else through tw */
  double *rf = st->rail_unit ? qdd + first : st->tw;
  if (!st->rail_unit) memset(st->tw, 0, nt * sizeof *st->tw);
  for (size_t j = 0; j < st->nws; ++j) {
    vtg__coupling_ws *w = &st->ws[j];
    const double x = w->x0 + st->speed * ev->t + ev->q[w->first];
    double ws[VTG_WS_N], rail[2 * VTG_RS_N], extra[6], load[12], rl[6];
    int flex;
    if ((rc = rates(st, j, ev->q, qdd, x, ws, rail, extra, &flex))) return rc;
    if ((rc = vtg__wheel_rail_implicit(w->e, dt, ws, rail, flex ? extra : NULL, st->mob[j], load, rl)))
      return vtg__fail(ctx, rc, "slab_track: implicit creep update of wheelset %zu without its evaluation (t = %.9g s)",
                       j + 1, ev->t);
    if ((rc = vtg__coupling_ws_load_forces(st, w, load))) return rc;
    double *wa = qdd + w->first;
    const double *wim = inv_mass + w->first;
    for (size_t k = 0; k < w->n; ++k) wa[k] += wim[k] * st->wf[k];
    const double fy[2] = {rl[0], rl[3]}, fz[2] = {rl[1], rl[4]}, mx[2] = {rl[2], rl[5]};
    if ((rc = vtg__track_rails_load(st->track, x, fy, fz, mx, rf, nt))) return rc;
    if (ev->out)
      for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 3; ++k) ev->out[8 * j + 4 * s + k] += load[6 * s + k];
  }
  if (!st->rail_unit)
    for (size_t i = 0; i < nt; ++i) qdd[first + i] += im[i] * st->tw[i];
  return VTG_OK;
}
