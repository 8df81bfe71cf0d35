/* Private: slab plate modes (slab.c). */
#ifndef VTGEAR_SRC_TRACK_SLAB_H
#define VTGEAR_SRC_TRACK_SLAB_H
#include <stddef.h>
#include <string.h>
#include "vtgear/core.h"

typedef struct {
  double len, wid, h, rho, E, nu;
  size_t basis_x, basis_y;
  double cutoff_Hz;
  double k_mortar; /* N/m^3 */
} vtg__slab_spec;

typedef struct vtg__slab_result {
  size_t ns;
  size_t ncls[4];     /* modes per parity class about the slab centre, 2 (x odd) + (y odd) */
  unsigned char *cls; /* [ns]: each mode's class */
  double *w2;     /* omega^2 on the mortar (rad^2/s^2) */
  double *wplate; /* free-plate omega (rad/s), 0 for the rigid modes */
  double *W, *T;  /* [npts][ns] shape and dw/dy at the points, unit modal mass */
} vtg__slab_result;

/* Points (px, py) in slab coordinates: x in [0, len] along, y in [0, wid] across (y = wid/2 is the axis). */
int vtg__slab_modes(vtg_context *ctx, const vtg__slab_spec *sp, size_t npts, const double *px, const double *py,
                    vtg__slab_result *res);
void vtg__slab_result_free(vtg__slab_result *r);
#endif
