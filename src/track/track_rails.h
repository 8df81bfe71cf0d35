/* Both rails at one point in one call (internal; the coupled runs' per-step path, src/contact/coupling_eval.c):
 * the same as vtg_track_rail_eval / vtg_track_point_load for rail 0 and rail 1, with the mode tables read
 * once for both rails (docs/performance.md). */
#ifndef VTG_TRACK_RAILS_H
#define VTG_TRACK_RAILS_H

#include <stddef.h>
#include "vtgear/track.h"

/* out[0 .. VTG_TRACK_EVAL_COUNT - 1]: rail 0 (left), the next VTG_TRACK_EVAL_COUNT: rail 1 */
int vtg__track_rails_eval(vtg_track *t, const double *q, const double *qd, size_t n, double x, double *out);

/* the rates alone: out[3 s] = ydot, out[3 s + 1] = zdot, out[3 s + 2] = phidot of rail s at x, from the modal rates
 * qd (bit-identical to vtg__track_rails_eval's _YDOT, _ZDOT, _PHIDOT entries) */
int vtg__track_rails_rate(vtg_track *t, const double *qd, size_t n, double x, double out[6]);

/* the diagonal point mobility of both rails at x: out[3 s + 0..2] = the lateral, vertical and roll rates of rail s
 * under unit loads (fy, fz, mx) = 1 at x through the rail modes with inverse modal masses im (n values, the rail
 * block), sum_k c^2 phi_k(x)^2 im_k per direction in one pass: bit-identical to vtg__track_rails_load of unit loads
 * into a zeroed vector, scaled by im, then vtg__track_rails_rate (the implicit creep update's W,
 * docs/timestep.md §8) */
int vtg__track_rails_mobility(vtg_track *t, const double *im, size_t n, double x, double out[6]);

/* loads (fy[s], fz[s], mx[s]) of rail s = 0, 1 at x added into f */
int vtg__track_rails_load(vtg_track *t, double x, const double fy[2], const double fz[2], const double mx[2], double *f,
                          size_t n);

#endif
