/* Forces of the wheel-rail coupling (include/vtgear/coupling.h): the wheelset state into the contact element
 * (src/contact/wheel_rail.c, Wang et al. §2.4, eqs. 10-11), its wheel loads back onto the wheelset's
 * coordinates and, as reactions, onto the rail.
 *  - A rail with DOFs (the slab track, a user's rail block): one solver component (src/solver/component.h)
 *    evaluates every wheelset on the deflected, irregular rails and adds the contact forces on the rails and
 *    the wheelsets straight into the system's force vector (no gather or scatter of the ~6200 track DOFs,
 *    docs/performance.md). It declares no stiffness hints (Zhai's method, docs/solver.md); on the slab track its
 *    creep forces may be updated linearly-implicitly (coupling_implicit.c, docs/timestep.md §8).
 *  - A rail without (the rigid ideal track, a prescribed user rail): one callback element per wheelset
 *    (public elements.h API) with the linearised contact stiffness and creep damping as stiffness hints.
 * Checked in test_slab_track (static start, action = reaction of the coupling, smooth-track and low-disturbance
 * runs at 300 km/h) and test_coupling (a quarter car through the public API). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "solver/component.h"
#include "vtgear/elements.h"

enum { N_OUT = 8 }; /* per wheelset: <left|right>.<fx|fy|fz|normal> */

/* ---- a rail with DOFs: one component for all wheelsets, forces ADDED into ev->f */
static int component_eval(void *self, vtg_context *ctx, const vtg_component_eval *ev)
{
  vtg_wheel_rail_coupling *c = self;
  const vtg_rail_interface *r = &c->rail;
  const size_t nt = r->n;
  const double t = ev->t;
  const double *tq = ev->q + r->first, *tqd = ev->qd + r->first;
  double *tf = ev->f + r->first;
  int rc;
  if (c->rail_kind == VTG__RAIL_SLAB && !c->track)
    return vtg__fail(ctx, VTG_E_STATE, "wheel-rail coupling: not bound to the built system (t = %.9g s)", t);
  for (size_t j = 0; j < c->nws; ++j) {
    vtg__coupling_ws *w = &c->ws[j];
    const double *wq = ev->q + w->first, *wqd = ev->qd + w->first;
    double *wf = ev->f + w->first;
    vtg__flex_contact *fc = w->flex.ws ? &w->flex : NULL;
    double du[6] = {0}, extra[6] = {0};
    if (fc && (rc = vtg__flex_contact_state(fc, wq, wqd, du, extra))) return rc;
    const double x = w->x0 + c->speed * t + wq[0];
    double rail[2 * VTG_RS_N];
    if ((rc = r->state(r->user, t, x, tq, tqd, nt, rail))) return rc;
    for (int s = 0; s < 2; ++s) { /* flexible wheelset: the wheel's elastic displacement enters as a relative one */
      rail[s * VTG_RS_N + VTG_RS_Y] -= du[3 * s + 1];
      rail[s * VTG_RS_N + VTG_RS_Z] -= du[3 * s + 2];
    }
    double ws[VTG_WS_N], load[12];
    vtg__coupling_ws_input(c, w, wq, wqd, ws);
    if ((rc = vtg_wheel_rail_evaluate(w->e, ws, rail, fc ? extra : NULL, load))) return rc;
    /* the generalized forces overwrite a workspace of the wheelset's size, then go into f */
    if ((rc = vtg__coupling_ws_load_forces(c, w, load))) return rc;
    for (size_t k = 0; k < w->n; ++k) wf[k] += c->wf[k];
    /* the reactions on the rails, at the wheelset's position (both rails in one call) */
    double fy[2] = {0}, fz[2] = {0}, mx[2] = {0};
    for (int s = 0; s < 2; ++s) {
      double o[VTG_CO_N];
      for (int k = 0; k < 2; ++k)
        if (vtg_wheel_rail_contact(w->e, s, k, o) == VTG_OK) {
          fy[s] += o[VTG_CO_RAIL_FY];
          fz[s] += o[VTG_CO_RAIL_FZ];
          mx[s] += o[VTG_CO_RAIL_MX];
        }
    }
    vtg__coupling_ws_outputs(w, load, ev->out + N_OUT * j);
    if ((rc = r->load(r->user, t, x, fy, fz, mx, tf, nt))) return rc;
  }
  return VTG_OK;
}

/* c stays the caller's (destroyed after the system): no destroy hook */
static const vtg_component_ops slab_ops = {"wheel_rail_slab_track", component_eval, NULL, NULL};
static const vtg_component_ops rail_ops = {"wheel_rail_coupling", component_eval, NULL, NULL};

static void channel_names(vtg_wheel_rail_coupling *c, size_t j, const char *np[N_OUT], const char *up[N_OUT])
{
  static const char *const comp[4] = {"fx", "fy", "fz", "normal"};
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 4; ++k) {
      const size_t i = N_OUT * j + 4 * (size_t)s + (size_t)k;
      snprintf(c->names + VTG__COUPLING_NAME * i, VTG__COUPLING_NAME, "%s.%s.%s", c->ws[j].name,
               s == 0 ? "left" : "right", comp[k]);
      np[4 * s + k] = c->names + VTG__COUPLING_NAME * i;
      up[4 * s + k] = "N";
    }
}

int vtg__coupling_add_component(vtg_wheel_rail_coupling *c, vtg_system_builder *b)
{
  vtg_context *ctx = c->ctx;
  const size_t nout = N_OUT * c->nws;
  c->wf = vtg__calloc(ctx, c->ws_n_max, sizeof *c->wf);
  c->tw = vtg__calloc(ctx, c->rail.n, sizeof *c->tw);
  c->names = vtg__calloc(ctx, nout, VTG__COUPLING_NAME);
  c->rail_unit = -1;
  if (!c->wf || !c->tw || !c->names) return VTG_E_NOMEM;
  const char *np[N_OUT * VTG__COUPLING_MAX_WS], *up[N_OUT * VTG__COUPLING_MAX_WS];
  for (size_t j = 0; j < c->nws; ++j) channel_names(c, j, np + N_OUT * j, up + N_OUT * j);
  /* the element name of the slab track's coupling stays "slab_track" (the element lists of earlier runs) */
  const int slab = c->rail_kind == VTG__RAIL_SLAB;
  vtg_component_desc d = {slab ? "slab_track" : "wheel_rail_coupling", slab ? &slab_ops : &rail_ops, c, 0, NULL, 0.0,
                          nout, np, up};
  size_t idx = 0;
  int rc = vtg__builder_add_component(b, &d, &idx); /* no destroy hook: c is still the caller's */
  /* on the slab track the creep forces may be updated linearly-implicitly (contact.creep.implicit) */
  if (!rc && slab) rc = vtg__builder_component_implicit(b, idx, vtg__coupling_slab_implicit);
  return rc;
}

/* ---- a rail without DOFs: one callback element per wheelset */
static int contact_cb(void *user, double t, size_t n, const double *q, const double *qd, double *force, size_t n_out,
                      double *out)
{
  (void)n;
  vtg__coupling_ws *w = user;
  const vtg_wheel_rail_coupling *c = w->c;
  double ws[VTG_WS_N], rail[2 * VTG_RS_N] = {0}, load[12], du[6] = {0}, extra[6] = {0};
  vtg__flex_contact *fc = w->flex.ws ? &w->flex : NULL;
  int rc;
  vtg__coupling_ws_input(c, w, q, qd, ws);
  if (c->rail.state && (rc = c->rail.state(c->rail.user, t, w->x0 + c->speed * t + q[0], NULL, NULL, 0, rail)))
    return rc;
  if (fc) {
    /* flexible wheelset: elastic displacement at the contacts as a relative rail displacement, elastic
     * velocity as the element's extra wheel velocity, loads through the contact points' shapes */
    if ((rc = vtg__flex_contact_state(fc, q, qd, du, extra))) return rc;
    for (int s = 0; s < 2; ++s) {
      double *rs = rail + s * VTG_RS_N;
      if (c->rail.state) {
        rs[VTG_RS_Y] -= du[3 * s + 1];
        rs[VTG_RS_Z] -= du[3 * s + 2];
      } else {
        rs[VTG_RS_Y] = -du[3 * s + 1];
        rs[VTG_RS_Z] = -du[3 * s + 2];
      }
    }
  }
  if ((rc = vtg_wheel_rail_evaluate(w->e, ws, rail, fc ? extra : NULL, load))) return rc;
  if (fc) {
    if ((rc = vtg__flex_contact_forces(fc, load, force))) return rc;
  } else {
    vtg__coupling_ws_forces(w, load, force);
  }
  if (n_out >= N_OUT) vtg__coupling_ws_outputs(w, load, out);
  return 0;
}

/* Linearised contact stiffness and creep damping at the static state, by central differences: tells the
 * integrators (stable step, Newmark matrix) how stiff the callback is. */
static int add_hints(vtg_wheel_rail_coupling *c, vtg_system_builder *b, vtg__coupling_ws *w, const size_t *dofs,
                     double z_static)
{
  const size_t nw = w->n;
  double q0[VTG__COUPLING_MAX_WS_DOFS] = {0, 0, z_static, 0, 0, 0}, qd0[VTG__COUPLING_MAX_WS_DOFS] = {0};
  double fp[VTG__COUPLING_MAX_WS_DOFS], fm[VTG__COUPLING_MAX_WS_DOFS], out0[N_OUT];
  static const double hq6[6] = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6}, hv6[6] = {1e-4, 1e-4, 1e-4, 1e-4, 1e-3, 1e-4};
  int rc;
  if (w->absolute_spin) qd0[4] = c->speed / c->r0; /* rolling freely */
  for (size_t k = 0; k < nw; ++k) { /* flexible: the modes too (unit modal mass: 1e-6 is ~0.03 um at a wheel) */
    const double hq = k < 6 ? hq6[k] : 1e-6, hv = k < 6 ? hv6[k] : 1e-4;
    double kk, cc;
    q0[k] += hq;
    if ((rc = contact_cb(w, 0, nw, q0, qd0, fp, N_OUT, out0))) return rc;
    q0[k] -= 2 * hq;
    if ((rc = contact_cb(w, 0, nw, q0, qd0, fm, N_OUT, out0))) return rc;
    q0[k] += hq;
    kk = -(fp[k] - fm[k]) / (2 * hq);
    qd0[k] += hv;
    if ((rc = contact_cb(w, 0, nw, q0, qd0, fp, N_OUT, out0))) return rc;
    qd0[k] -= 2 * hv;
    if ((rc = contact_cb(w, 0, nw, q0, qd0, fm, N_OUT, out0))) return rc;
    qd0[k] += hv;
    cc = -(fp[k] - fm[k]) / (2 * hv);
    if ((rc = vtg_system_builder_add_stiffness_hint(b, dofs[k], dofs[k], kk > 0 ? kk : 0.0, cc > 0 ? cc : 0.0)))
      return rc;
  }
  return VTG_OK;
}

int vtg__coupling_add_callbacks(vtg_wheel_rail_coupling *c, vtg_system_builder *b)
{
  vtg_context *ctx = c->ctx;
  c->names = vtg__calloc(ctx, N_OUT * c->nws, VTG__COUPLING_NAME);
  if (!c->names) return VTG_E_NOMEM;
  for (size_t j = 0; j < c->nws; ++j) {
    vtg__coupling_ws *w = &c->ws[j];
    size_t dofs[VTG__COUPLING_MAX_WS_DOFS];
    for (size_t k = 0; k < w->n; ++k) dofs[k] = w->first + k;
    const char *np[N_OUT], *up[N_OUT];
    channel_names(c, j, np, up);
    double z_static = 0.0; /* the axle height at which the two wheels carry the static axle load */
    int rc = vtg_wheel_rail_coupling_contact_approach(c, j, w->load[0] + w->load[1], &z_static);
    if (!rc) rc = vtg_system_builder_add_callback(b, w->name, w->n, dofs, N_OUT, np, up, contact_cb, w);
    if (!rc) rc = add_hints(c, b, w, dofs, z_static);
    if (rc) return rc;
  }
  return VTG_OK;
}
