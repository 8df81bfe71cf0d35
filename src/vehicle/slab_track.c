/* The motor car's wheelsets on the slab track of the track subsystem (Wang et al. §2.2, eqs. 5-8) through
 * the contact subsystem's wheel-rail element (docs/vehicle.md §5.1d). The track's generalized coordinates
 * (unit modal mass) become a block of the system; one solver component (src/solver/component.h) evaluates
 * the four wheelsets' contacts on the deflected, irregular rails and adds the contact forces on the rails and
 * the wheelsets straight into the system's force vector (no gather or scatter of the ~6200 track DOFs,
 * docs/performance.md). The track's own forces are the system's (vtg_track_add_to_system). The calculation
 * window of the track follows the car (vtg__vehicle_slab_track_follow).
 * Checked in test_slab_track (static start, action = reaction of the coupling, smooth-track and
 * low-disturbance runs at 300 km/h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"
#include "params/param_def.h"
#include "solver/component.h"
#include "track/track_rails.h"
#include "vehicle/vehicle_internal.h"
#include "vtgear/contact.h"
#include "vtgear/track.h"

enum { N_OUT = 4 * 8 };

/* The rail state under a wheelset at x for the contact element (VTG_RS_*), both rails. */
static int rail_state(vtg__vehicle_slab_track *st, const double *tq, const double *tqd, double x, const double du[6],
                      double rail[2 * VTG_RS_N])
{
  double irr[VTG_IRR_COUNT], evs[2 * VTG_TRACK_EVAL_COUNT];
  int rc;
  memset(irr, 0, sizeof irr);
  if (st->irr && (rc = vtg_irregularity_eval(st->irr, x, irr))) return rc;
  if ((rc = vtg__track_rails_eval(st->track, tq, tqd, st->n_track, x, evs))) return rc;
  for (int s = 0; s < 2; ++s) {
    const double *ev = evs + s * VTG_TRACK_EVAL_COUNT;
    const double iz = irr[s == 0 ? VTG_IRR_LEFT_VERTICAL : VTG_IRR_RIGHT_VERTICAL];
    const double iy = irr[s == 0 ? VTG_IRR_LEFT_LATERAL : VTG_IRR_RIGHT_LATERAL];
    const double diz = irr[s == 0 ? VTG_IRR_DLEFT_VERTICAL : VTG_IRR_DRIGHT_VERTICAL];
    const double diy = irr[s == 0 ? VTG_IRR_DLEFT_LATERAL : VTG_IRR_DRIGHT_LATERAL];
    double *r = rail + s * VTG_RS_N;
    r[VTG_RS_Y] = ev[VTG_TRACK_EVAL_Y] + iy;
    r[VTG_RS_Z] = ev[VTG_TRACK_EVAL_Z] + iz;
    r[VTG_RS_ROLL] = ev[VTG_TRACK_EVAL_PHI];
    /* material velocity of the rail plus the rate at which the wheel runs over the irregularity */
    r[VTG_RS_VY] = ev[VTG_TRACK_EVAL_YDOT] + st->speed * diy;
    r[VTG_RS_VZ] = ev[VTG_TRACK_EVAL_ZDOT] + st->speed * diz;
    r[VTG_RS_ROLL_RATE] = ev[VTG_TRACK_EVAL_PHIDOT];
    /* flexible wheelset: the wheel's elastic displacement at the contact enters as a relative one */
    r[VTG_RS_Y] -= du[3 * s + 1];
    r[VTG_RS_Z] -= du[3 * s + 2];
  }
  return VTG_OK;
}

/* Component eval: the wheel-rail coupling of the four wheelsets, forces ADDED into ev->f. */
static int coupling_eval(void *self, vtg_context *ctx, const vtg_component_eval *ev)
{
  vtg__vehicle_slab_track *st = self;
  const size_t nt = st->n_track, nw = st->ws_n;
  const double t = ev->t;
  const double *tq = ev->q + st->first, *tqd = ev->qd + st->first;
  double *tf = ev->f + st->first;
  int rc;
  if (!st->track) return vtg__fail(ctx, VTG_E_STATE, "slab_track: not bound to the built system (t = %.9g s)", t);
  for (int j = 0; j < 4; ++j) {
    const double *wq = ev->q + st->ws_first[j], *wqd = ev->qd + st->ws_first[j];
    double *wf = ev->f + st->ws_first[j];
    vtg__vehicle_flex_contact *fc = st->flex[j].ws ? &st->flex[j] : NULL;
    double du[6] = {0}, extra[6] = {0};
    if (fc && (rc = vtg__vehicle_flex_contact_state(fc, wq, wqd, du, extra))) return rc;
    const double x = st->x0[j] + st->speed * t + wq[0];
    double rail[2 * VTG_RS_N];
    if ((rc = rail_state(st, tq, tqd, x, du, rail))) return rc;
    double ws[VTG_WS_N], load[12];
    const double c = st->cgy;
    ws[VTG_WS_Y] = wq[1];
    ws[VTG_WS_Z] = wq[2] - c * wq[3];
    ws[VTG_WS_ROLL] = wq[3];
    ws[VTG_WS_YAW] = wq[5];
    ws[VTG_WS_VY] = wqd[1];
    ws[VTG_WS_VZ] = wqd[2] - c * wqd[3];
    ws[VTG_WS_ROLL_RATE] = wqd[3];
    ws[VTG_WS_YAW_RATE] = wqd[5];
    ws[VTG_WS_SPEED] = st->speed + wqd[0] + c * wqd[5];
    ws[VTG_WS_SPIN] = st->speed / st->r0 + wqd[4];
    if ((rc = vtg_wheel_rail_evaluate(st->contact[j], ws, rail, fc ? extra : NULL, load))) return rc;
    /* the generalized forces overwrite a workspace of the wheelset's size, then go into f */
    if ((rc = vtg__vehicle_slab_wheel_forces(st, fc, load))) return rc;
    for (size_t k = 0; k < nw; ++k) wf[k] += st->wf[k];
    /* the reactions on the rails, at the wheelset's position (both rails in one call) */
    double fy[2] = {0}, fz[2] = {0}, mx[2] = {0};
    for (int s = 0; s < 2; ++s) {
      double nn = 0, o[VTG_CO_N];
      for (int k = 0; k < 2; ++k)
        if (vtg_wheel_rail_contact(st->contact[j], s, k, o) == VTG_OK) {
          fy[s] += o[VTG_CO_RAIL_FY];
          fz[s] += o[VTG_CO_RAIL_FZ];
          mx[s] += o[VTG_CO_RAIL_MX];
          nn += o[VTG_CO_NORMAL];
        }
      double *oo = ev->out + 8 * j + 4 * s;
      oo[0] = load[6 * s + 0];
      oo[1] = load[6 * s + 1];
      oo[2] = load[6 * s + 2];
      oo[3] = nn;
    }
    if ((rc = vtg__track_rails_load(st->track, x, fy, fz, mx, tf, nt))) return rc;
  }
  return VTG_OK;
}

int vtg__vehicle_slab_wheel_forces(vtg__vehicle_slab_track *st, vtg__vehicle_flex_contact *fc, const double load[12])
{
  if (fc) return vtg__vehicle_flex_contact_forces(fc, load, st->wf);
  double F[3], M[3], *wf = st->wf;
  const double c = st->cgy;
  for (int k = 0; k < 3; ++k) {
    F[k] = load[k] + load[6 + k];
    M[k] = load[3 + k] + load[9 + k];
  }
  memset(wf, 0, st->ws_n * sizeof *wf);
  wf[0] = F[0];
  wf[1] = F[1];
  wf[2] = F[2];
  wf[3] = M[0] - c * F[2];
  wf[4] = M[1];
  wf[5] = M[2] + c * F[0];
  return VTG_OK;
}

/* st stays the vehicle run's (destroyed after the system): no destroy hook */
static const vtg_component_ops coupling_ops = {"wheel_rail_slab_track", coupling_eval, NULL, NULL};

void vtg__vehicle_slab_track_destroy(vtg__vehicle_slab_track *st)
{
  if (!st) return;
  for (int j = 0; j < 4; ++j) {
    vtg_wheel_rail_destroy(st->contact[j]);
    vtg__vehicle_flex_contact_free(&st->flex[j]);
  }
  vtg_irregularity_destroy(st->irr);
  vtg__free(st->wf);
  vtg__free(st->names);
  vtg__free(st->tw);
  vtg__free(st->wz);

  vtg__free(st);
}

int vtg__vehicle_add_slab_track(vtg_context *ctx, const vtg_params *p, vtg_system_builder *b,
                                const vtg__vehicle_car *car, double speed, double wheel_radius, double cgy,
                                vtg__vehicle_slab_track **out)
{
  static const char *func = "vtg__vehicle_add_slab_track";
  int rc = vtg__vehicle_check_track_args(ctx, func, p, b, car, out, speed, wheel_radius, cgy);
  if (rc) return rc;
  *out = NULL;
  vtg__vehicle_slab_track *st = vtg__calloc(ctx, 1, sizeof *st);
  if (!st) return VTG_E_NOMEM;
  st->speed = speed;
  st->r0 = wheel_radius;
  st->cgy = cgy;
  for (int j = 0; j < 4; ++j) st->x0[j] = car->wheelset_x[j];
  double spec = 0.0, rough = 0.0;
  if ((rc = vtg__param_get(p, "track.irregularity.spectrum", &spec))) goto fail;
  if ((rc = vtg__param_get(p, "track.roughness.spectrum", &rough))) goto fail;
  if ((spec != 0.0 || rough != 0.0) && (rc = vtg_irregularity_create(ctx, p, &st->irr))) goto fail; /* 0 = none */
  if ((rc = vtg__vehicle_make_contacts(ctx, p, func, st->contact))) goto fail;
  /* the track inside the system (its modal block, linear parts, stiffness hints and fastener component) */
  const size_t before = vtg_system_builder_dof_count(b);
  if ((rc = vtg_track_add_to_system(b, p, "track", &st->first))) goto fail;
  st->n_track = vtg_system_builder_dof_count(b) - before;
  st->ws_n = car->ws_n;
  if (car->flex)
    for (int j = 0; j < 4; ++j)
      if ((rc = vtg__vehicle_flex_contact_init(ctx, &st->flex[j], car->flex, speed / wheel_radius, cgy))) goto fail;
  for (int j = 0; j < 4; ++j) st->ws_first[j] = car->wheelset[j];
  st->wf = vtg__calloc(ctx, st->ws_n, sizeof *st->wf);
  st->wz = vtg__calloc(ctx, st->ws_n, sizeof *st->wz);
  st->tw = vtg__calloc(ctx, st->n_track, sizeof *st->tw);
  st->rail_unit = -1;
  if (!st->wf || !st->wz || !st->tw) {
    rc = VTG_E_NOMEM;
    goto fail;
  }
  st->names = vtg__calloc(ctx, N_OUT, 48);
  if (!st->names) {
    rc = VTG_E_NOMEM;
    goto fail;
  }
  const char *np[N_OUT], *up[N_OUT];
  static const char *const comp[4] = {"fx", "fy", "fz", "normal"};
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 4; ++k) {
        int i = 8 * j + 4 * s + k;
        snprintf(st->names + 48 * i, 48, "wheel_rail%d.%s.%s", j + 1, s == 0 ? "left" : "right", comp[k]);
        np[i] = st->names + 48 * i;
        up[i] = "N";
      }
  vtg_component_desc d = {"slab_track", &coupling_ops, st, 0, NULL, 0.0, N_OUT, np, up};
  size_t idx = 0;
  if ((rc = vtg__builder_add_component(b, &d, &idx))) goto fail; /* no destroy hook: st is still ours */
  if ((rc = vtg__builder_component_implicit(b, idx, vtg__vehicle_slab_implicit))) goto fail;
  *out = st;
  return VTG_OK;
fail:
  vtg__vehicle_slab_track_destroy(st);
  return rc;
}

int vtg__vehicle_slab_track_bind(vtg__vehicle_slab_track *st, vtg_system *sys)
{
  if (!st || !sys) return VTG_E_INVALID_ARG;
  st->track = vtg_track_of_system(sys, "track");
  return st->track ? VTG_OK : vtg__fail(vtg_system_context(sys), VTG_E_UNKNOWN_KEY, "no track in the system");
}

int vtg__vehicle_slab_track_start(vtg__vehicle_slab_track *st, const vtg__vehicle_car *car, vtg_context *ctx,
                                  double *q, size_t n)
{
  /* the track deflected under the static wheel loads; the mean rail deflection under the wheels in
   * st->z_rail_static and the contact approach in st->z_contact (lower the car by their sum) */
  if (!st || !car || !q) return vtg__fail(ctx, VTG_E_INVALID_ARG, "vtg__vehicle_slab_track_start: NULL argument");
  if (!st->track) return vtg__fail(ctx, VTG_E_STATE, "vtg__vehicle_slab_track_start: not bound to a system");
  const size_t nt = st->n_track;
  if (st->first + nt > n) return vtg__fail(ctx, VTG_E_DIM, "vtg__vehicle_slab_track_start: %zu DOFs, track needs %zu",
                                            n, st->first + nt);
  int rails[8];
  double x[8], fz[8];
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      rails[2 * j + s] = s;
      x[2 * j + s] = st->x0[j];
      fz[2 * j + s] = -(s == 0 ? car->statics.wheel_left : car->statics.wheel_right);
    }
  int rc = vtg_track_static_solve(st->track, 8, rails, x, NULL, fz, NULL, q + st->first, nt);
  if (rc) return rc;
  double zsum = 0.0, ev[VTG_TRACK_EVAL_COUNT];
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      /* only the deflection is read: the displacements stand in for the (unused) velocities */
      if ((rc = vtg_track_rail_eval(st->track, q + st->first, q + st->first, nt, s, st->x0[j], ev))) return rc;
      zsum += ev[VTG_TRACK_EVAL_Z];
    }
  st->z_rail_static = zsum / 8.0;
  return vtg__vehicle_contact_approach(st->contact[0], car->statics.wheel_left + car->statics.wheel_right, st->speed,
                                       st->r0, st->cgy, &st->z_contact);
}

int vtg__vehicle_slab_track_follow(vtg__vehicle_slab_track *st, vtg_system *sys, int *shifted)
{
  if (!st || !sys) return VTG_E_INVALID_ARG;
  const double t = vtg_system_time(sys);
  double xmin = INFINITY, xmax = -INFINITY;
  for (int j = 0; j < 4; ++j) {
    double x = st->x0[j] + st->speed * t;
    if (x < xmin) xmin = x;
    if (x > xmax) xmax = x;
  }
  return vtg_track_system_follow(sys, "track", xmin, xmax, shifted);
}
