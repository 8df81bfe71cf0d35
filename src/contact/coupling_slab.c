/* The slab track of src/track (Wang et al. §2.2, eqs. 5-8) as the rail of the wheel-rail coupling
 * (include/vtgear/coupling.h): the state of both rail heads under a wheelset, deflected and irregular, and the
 * wheel loads back into the rails' modal forces. The track's own forces are the system's
 * (vtg_track_add_to_system). */
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "track/track_rails.h"
#include "vtgear/track.h"

int vtg__coupling_slab_state(void *user, double t, double x, const double *q, const double *qd, size_t n,
                             double rail[2 * VTG_RS_N])
{
  (void)t;
  vtg_wheel_rail_coupling *c = user;
  double irr[VTG_IRR_COUNT], evs[2 * VTG_TRACK_EVAL_COUNT];
  int rc;
  memset(irr, 0, sizeof irr);
  if (c->irr && (rc = vtg_irregularity_eval(c->irr, x, irr))) return rc;
  if ((rc = vtg__track_rails_eval(c->track, q, qd, n, x, evs))) return rc;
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
    r[VTG_RS_VY] = ev[VTG_TRACK_EVAL_YDOT] + c->speed * diy;
    r[VTG_RS_VZ] = ev[VTG_TRACK_EVAL_ZDOT] + c->speed * diz;
    r[VTG_RS_ROLL_RATE] = ev[VTG_TRACK_EVAL_PHIDOT];
  }
  return VTG_OK;
}

int vtg__coupling_slab_load(void *user, double t, double x, const double fy[2], const double fz[2], const double mx[2],
                            double *f, size_t n)
{
  (void)t;
  vtg_wheel_rail_coupling *c = user;
  return vtg__track_rails_load(c->track, x, fy, fz, mx, f, n);
}
