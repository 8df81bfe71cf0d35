/* One wheelset of the wheel-rail coupling (include/vtgear/coupling.h): its coordinates (x, y, z, roll, spin, yaw of
 * the CG) as the contact element's input about the geometric axle centre, the element's wheel loads back as
 * generalized forces on the CG, and the wheelset's output channels. */
#include <string.h>

#include "contact/coupling_internal.h"

void vtg__coupling_ws_input(const vtg_wheel_rail_coupling *c, const vtg__coupling_ws *w, const double *q,
                            const double *qd, double ws[VTG_WS_N])
{
  const double cg = w->cgy;
  ws[VTG_WS_Y] = q[1];
  ws[VTG_WS_Z] = q[2] - cg * q[3];
  ws[VTG_WS_ROLL] = q[3];
  ws[VTG_WS_YAW] = q[5];
  ws[VTG_WS_VY] = qd[1];
  ws[VTG_WS_VZ] = qd[2] - cg * qd[3];
  ws[VTG_WS_ROLL_RATE] = qd[3];
  ws[VTG_WS_YAW_RATE] = qd[5];
  ws[VTG_WS_SPEED] = c->speed + qd[0] + cg * qd[5];
  ws[VTG_WS_SPIN] = w->absolute_spin ? qd[4] : c->speed / c->r0 + qd[4];
}

/* Generalized forces g on (x, y, z, phi, beta, psi) of the CG from the loads about the axle centre. */
void vtg__coupling_ws_forces(const vtg__coupling_ws *w, const double load[12], double g[6])
{
  const double cg = w->cgy;
  double F[3], M[3];
  for (int k = 0; k < 3; ++k) {
    F[k] = load[k] + load[6 + k];
    M[k] = load[3 + k] + load[9 + k];
  }
  g[0] = F[0];
  g[1] = F[1];
  g[2] = F[2];
  g[3] = M[0] - cg * F[2]; /* (r_centre - r_cg) x F with r_centre - r_cg = (0, -c, 0) */
  g[4] = M[1];
  g[5] = M[2] + cg * F[0];
}

void vtg__coupling_ws_add_forces(const vtg__coupling_ws *w, const double load[12], double *force)
{
  double g[6];
  vtg__coupling_ws_forces(w, load, g);
  for (int k = 0; k < 6; ++k) force[k] += g[k];
}

void vtg__coupling_ws_outputs(const vtg__coupling_ws *w, const double load[12], double *out)
{
  for (int s = 0; s < 2; ++s) {
    double nsum = 0.0, o[VTG_CO_N];
    for (int k = 0; k < 2; ++k)
      if (vtg_wheel_rail_contact(w->e, s, k, o) == VTG_OK) nsum += o[VTG_CO_NORMAL];
    out[4 * s + 0] = load[6 * s + 0]; /* longitudinal force on the wheelset from this wheel (LCF) */
    out[4 * s + 1] = load[6 * s + 1];
    out[4 * s + 2] = load[6 * s + 2];
    out[4 * s + 3] = nsum;
  }
}

int vtg__coupling_ws_load_forces(vtg_wheel_rail_coupling *c, const vtg__coupling_ws *w, const double load[12])
{
  if (w->flex.ws) return vtg__flex_contact_forces(&w->flex, load, c->wf);
  memset(c->wf, 0, w->n * sizeof *c->wf);
  vtg__coupling_ws_forces(w, load, c->wf);
  return VTG_OK;
}
