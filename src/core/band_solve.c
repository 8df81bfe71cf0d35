/* Symmetric positive definite band systems through LAPACK dpbsv (src/core/numerics.h). */
#include <limits.h>
#include "core/internal.h"
#include "core/numerics.h"

void dpbsv_(const char *uplo, const int *n, const int *kd, const int *nrhs, double *ab, const int *ldab, double *b,
            const int *ldb, int *info);

int vtg__band_spd_solve(vtg_context *ctx, double *band, size_t n, size_t w, double *rhs)
{
  if (n == 0) return VTG_OK;
  if (w == 0 || n > INT_MAX || w > INT_MAX) return VTG_E_DIM;
  /* LAPACK's lower band storage, column-major: AB[d + j w] = A[j + d][j], here from band[i w + d] = A[i][i - d] */
  double *ab = vtg__calloc(ctx, n * w, sizeof *ab);
  if (!ab) return VTG_E_NOMEM;
  for (size_t i = 0; i < n; ++i)
    for (size_t d = 0; d < w && d <= i; ++d) ab[d + (i - d) * w] = band[i * w + d];
  const int nn = (int)n, kd = (int)w - 1, nrhs = 1, ld = (int)w;
  int info = 0;
  vtg__blas_serial_begin();
  dpbsv_("L", &nn, &kd, &nrhs, ab, &ld, rhs, &nn, &info);
  vtg__blas_serial_end();
  for (size_t i = 0; i < n; ++i) /* the factor L back into band */
    for (size_t d = 0; d < w && d <= i; ++d) band[i * w + d] = ab[d + (i - d) * w];
  vtg__free(ab);
  return info == 0 ? VTG_OK : VTG_E_NUMERIC;
}
