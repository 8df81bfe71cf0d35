/* A piecewise-linear table y(x) on strictly increasing breakpoints: the one copy of the validation, the
 * copying setter and the clamped interpolation (motor torque over rotor speed, and any other tabulated
 * characteristic). Never installed. */
#ifndef VTGEAR_SRC_CORE_TABLE_H
#define VTGEAR_SRC_CORE_TABLE_H

#include <stddef.h>
#include "vtgear/core.h"

typedef struct vtg__table {
  double *x, *y; /* n breakpoints and values (owned; one block of 2 n) */
  size_t n;      /* 0: empty */
} vtg__table;

/* Replace *t by a copy of (x, y). Checks: non-NULL, n >= 2, finite, x strictly increasing; the message names
 * fn and the argument (xname, yname). On failure *t is unchanged.
 * Returns VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM, VTG_E_NONFINITE, VTG_E_RANGE, VTG_E_NOMEM. */
int vtg__table_set(vtg_context *ctx, const char *fn, const char *xname, const char *yname, const double x[],
                   const double y[], size_t n, vtg__table *t);
/* Linear interpolation, held constant beyond the end points. The table must not be empty. */
double vtg__table_eval(const vtg__table *t, double x);
void vtg__table_free(vtg__table *t);

#endif
