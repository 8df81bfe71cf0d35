/* Column statistics in one pass (src/core/numerics.h). libc only: the vtgear command compiles this file in too. */
#include <math.h>
#include "core/numerics.h"

void vtg__stats_strided(const double *x, size_t n, size_t stride, vtg__stats *s)
{
  double s1 = 0.0, s2 = 0.0, mn = INFINITY, mx = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    const double v = x[i * stride];
    s1 += v;
    s2 += v * v;
    if (v < mn) mn = v;
    if (v > mx) mx = v;
  }
  s->n = n;
  s->sum = s1;
  s->sumsq = s2;
  s->min = mn;
  s->max = mx;
}

double vtg__stats_mean(const vtg__stats *s) { return s->n ? s->sum / (double)s->n : NAN; }
double vtg__stats_rms(const vtg__stats *s) { return s->n ? sqrt(s->sumsq / (double)s->n) : NAN; }
double vtg__stats_mean_square(const vtg__stats *s) { return s->n ? s->sumsq / (double)s->n : NAN; }
