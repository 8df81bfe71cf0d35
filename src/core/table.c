/* Piecewise-linear tables (src/core/table.h). */
#include <string.h>
#include "core/internal.h"
#include "core/table.h"

int vtg__table_set(vtg_context *ctx, const char *fn, const char *xname, const char *yname, const double x[],
                   const double y[], size_t n, vtg__table *t)
{
  if (!x || !y) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: %s or %s is NULL", fn, xname, yname);
  if (n < 2) return vtg__fail(ctx, VTG_E_DIM, "%s: n = %zu, at least 2 points needed", fn, n);
  int rc;
  if ((rc = vtg__check_finite_array(ctx, x, n, fn, xname)) || (rc = vtg__check_finite_array(ctx, y, n, fn, yname)))
    return rc;
  for (size_t i = 1; i < n; ++i)
    if (!(x[i] > x[i - 1]))
      return vtg__fail(ctx, VTG_E_RANGE, "%s: %s[%zu] = %g is not above %s[%zu] = %g", fn, xname, i, x[i], xname, i - 1,
                       x[i - 1]);
  double *a = vtg__calloc(ctx, 2 * n, sizeof *a);
  if (!a) return VTG_E_NOMEM;
  memcpy(a, x, n * sizeof *a);
  memcpy(a + n, y, n * sizeof *a);
  vtg__table_free(t);
  t->x = a;
  t->y = a + n;
  t->n = n;
  return VTG_OK;
}

double vtg__table_eval(const vtg__table *t, double x)
{
  const double *tx = t->x, *ty = t->y;
  const size_t n = t->n;
  if (x <= tx[0]) return ty[0];
  if (x >= tx[n - 1]) return ty[n - 1];
  size_t i = 0;
  while (i + 2 < n && tx[i + 1] < x) ++i;
  return ty[i] + (ty[i + 1] - ty[i]) * (x - tx[i]) / (tx[i + 1] - tx[i]);
}

void vtg__table_free(vtg__table *t)
{
  if (!t) return;
  vtg__free(t->x);
  t->x = t->y = NULL;
  t->n = 0;
}
