/* The internal numerics (src/core/numerics.h): column statistics of a strided series against sums written out by
 * hand, and the banded SPD solve against closed-form solutions of the second-difference matrix. */
#include <math.h>
#include <stdlib.h>
#include "harness.h"
#include "core/internal.h"
#include "core/numerics.h"

/* Column 1 of a 4 x 3 row-major table: 1, -2, 4, 0.5. */
static void stats_checks(void)
{
  const double t[12] = {9, 1, 9, 9, -2, 9, 9, 4, 9, 9, 0.5, 9};
  vtg__stats s;
  vtg__stats_strided(t + 1, 4, 3, &s);
  CHECK(s.n == 4 && s.sum == 3.5 && s.sumsq == 21.25 && s.min == -2 && s.max == 4, "stats of a strided column: n 4, "
        "sum 3.5, sum of squares 21.25, min -2, max 4 (got %zu, %g, %g, %g, %g)", s.n, s.sum, s.sumsq, s.min, s.max);
  CHECK(vtg__stats_mean(&s) == 0.875 && vtg__stats_mean_square(&s) == 5.3125 && vtg__stats_rms(&s) == sqrt(5.3125),
        "mean 3.5/4, mean square 21.25/4, rms its root");
  vtg__stats_strided(t, 0, 3, &s);
  CHECK(s.n == 0 && isnan(vtg__stats_mean(&s)) && isnan(vtg__stats_rms(&s)) && s.min == INFINITY && s.max == -INFINITY,
        "no samples: mean and rms NaN, min +inf, max -inf");
}

/* A = tridiag(-1, 2, -1) of n rows: A^-1 e_1 = ((n + 1 - i) / (n + 1)), i = 1..n (Golub & Van Loan sec. 4.3). */
static void band_checks(vtg_context *ctx)
{
  const size_t n = 50, w = 4; /* stored with 3 sub-diagonals, the outer two zero */
  double *band = calloc(n * w, sizeof *band), *x = calloc(n, sizeof *x);
  for (size_t i = 0; i < n; ++i) {
    band[i * w] = 2.0;
    if (i > 0) band[i * w + 1] = -1.0;
  }
  x[0] = 1.0;
  int rc = vtg__band_spd_solve(ctx, band, n, w, x);
  double err = 0.0;
  for (size_t i = 0; i < n; ++i) err = fmax(err, fabs(x[i] - (double)(n - i) / (double)(n + 1)));
  CHECK(rc == VTG_OK && err < 1e-14, "second-difference matrix, n = 50: x = (n + 1 - i)/(n + 1) within %.1e", err);
  /* factor: L[i][i] = sqrt((i + 2)/(i + 1)), L[i][i-1] = -sqrt(i/(i + 1)) (0-based) */
  CHECK_REL(band[9 * w], sqrt(11.0 / 10.0), 1e-15, "Cholesky factor diagonal L[9][9] = sqrt(11/10)");
  CHECK_REL(band[9 * w + 1], -sqrt(9.0 / 10.0), 1e-15, "Cholesky factor sub-diagonal L[9][8] = -sqrt(9/10)");
  for (size_t i = 0; i < n * w; ++i) band[i] = 0.0;
  for (size_t i = 0; i < n; ++i) band[i * w] = i == 7 ? -1.0 : 1.0;
  CHECK(vtg__band_spd_solve(ctx, band, n, w, x) == VTG_E_NUMERIC, "a negative pivot: VTG_E_NUMERIC");
  CHECK(vtg__band_spd_solve(ctx, band, 0, w, x) == VTG_OK, "n = 0: nothing to solve");
  CHECK(vtg__band_spd_solve(ctx, band, n, 0, x) == VTG_E_DIM, "bandwidth 0: VTG_E_DIM");
  free(band);
  free(x);
}

int main(void)
{
  vtg_context *ctx = NULL;
  if (vtg_context_create(&ctx)) return 1;
  stats_checks();
  band_checks(ctx);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
