/* Private: the library's shared numerics. Column statistics of a (strided) series in one pass, and the solve of a
 * symmetric positive definite banded system through LAPACK (interpolation tables: core/table.h). Never installed. */
#ifndef VTGEAR_SRC_CORE_NUMERICS_H
#define VTGEAR_SRC_CORE_NUMERICS_H

#include <stddef.h>
#include "vtgear/core.h"

/* Count, sum, sum of squares and extremes of a series. */
typedef struct {
  size_t n;
  double sum, sumsq, min, max;
} vtg__stats;

/* Statistics of x[0], x[stride], ..., x[(n - 1) stride] (a column of a row-major table: x = data + col, stride =
 * columns), summed in that order. n = 0 gives sums 0, min +inf, max -inf. A NaN adds to the sums but not to the
 * extremes. No checks: the callers check their input. libc only (the vtgear command compiles it in too). */
void vtg__stats_strided(const double *x, size_t n, size_t stride, vtg__stats *s);

/* Mean sum / n, RMS sqrt(sumsq / n), mean square sumsq / n; NaN for n = 0. */
double vtg__stats_mean(const vtg__stats *s);
double vtg__stats_rms(const vtg__stats *s);
double vtg__stats_mean_square(const vtg__stats *s);

/* Solve A x = b for a symmetric positive definite band matrix of n rows with w - 1 sub-diagonals (A[i][j] = 0
 * for |i - j| >= w), by LAPACK dpbsv (banded Cholesky, Golub & Van Loan, Matrix Computations, 4th ed., sec.
 * 4.3.5). band holds the lower triangle row by row, band[i w + d] = A[i][i - d], d = 0..w-1 (entries with d > i
 * unused); it is overwritten by the factor. rhs holds b and receives x. VTG_OK, VTG_E_NUMERIC when A is not
 * positive definite, VTG_E_DIM for a size beyond int (neither recorded on ctx), VTG_E_NOMEM (recorded). */
int vtg__band_spd_solve(vtg_context *ctx, double *band, size_t n, size_t w, double *rhs);

#endif
