/* Fused modal sums of the rail point evaluation and point loads (point_sums.h). */
#include "track/point_sums.h"
#include "core/clones.h"

/* running sums in 4 lanes, two clones (core/clones.h) */
typedef vtg__v4d v4d;
#define CLONES VTG__CLONES
#define ld(p) VTG__LD4(p)
#define total(a) VTG__TOTAL4(a)

/* one rail: S.q, C.q, S.qd in one pass */
CLONES static void sums_one(size_t n, const double *restrict S, const double *restrict C, const double *restrict q,
                            const double *restrict qd, double *r)
{
  v4d a = {0, 0, 0, 0}, c = a, d = a;
  size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const v4d s = ld(S + k), x = ld(q + k);
    a += s * x;
    d += s * ld(qd + k);
    if (C) c += ld(C + k) * x;
  }
  double r0 = total(a), r1 = total(c), r2 = total(d);
  for (; k < n; ++k) {
    r0 += S[k] * q[k];
    if (C) r1 += C[k] * q[k];
    r2 += S[k] * qd[k];
  }
  r[0] = r0, r[1] = r1, r[2] = r2;
}

/* both rails at one point: the table is read once */
CLONES static void sums_two(size_t n, const double *restrict S, const double *restrict C, const double *restrict q0,
                            const double *restrict qd0, const double *restrict q1, const double *restrict qd1,
                            double *r)
{
  v4d a0 = {0, 0, 0, 0}, c0 = a0, d0 = a0, a1 = a0, c1 = a0, d1 = a0;
  size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const v4d s = ld(S + k), x0 = ld(q0 + k), x1 = ld(q1 + k);
    a0 += s * x0, a1 += s * x1;
    d0 += s * ld(qd0 + k), d1 += s * ld(qd1 + k);
    if (C) {
      const v4d c = ld(C + k);
      c0 += c * x0, c1 += c * x1;
    }
  }
  double r0 = total(a0), r1 = total(c0), r2 = total(d0), r3 = total(a1), r4 = total(c1), r5 = total(d1);
  for (; k < n; ++k) {
    r0 += S[k] * q0[k], r2 += S[k] * qd0[k];
    r3 += S[k] * q1[k], r5 += S[k] * qd1[k];
    if (C) r1 += C[k] * q0[k], r4 += C[k] * q1[k];
  }
  r[0] = r0, r[1] = r1, r[2] = r2, r[3] = r3, r[4] = r4, r[5] = r5;
}

void vtg__point_sums3(size_t n, const double *S, const double *C, const double *q, const double *qd,
                      const size_t *rail_off, int nr, double *r)
{
  if (nr == 2)
    sums_two(n, S, C, q + rail_off[0], qd + rail_off[0], q + rail_off[1], qd + rail_off[1], r);
  else
    sums_one(n, S, C, q + rail_off[0], qd + rail_off[0], r);
}

/* the velocity sums alone, S.qd of both rails (the implicit creep update's rail rates): the same lanes and order
 * as sums_two's third sum, so the values are bit-identical to it */
CLONES static void rates_two(size_t n, const double *restrict S, const double *restrict qd0,
                             const double *restrict qd1, double *r)
{
  v4d d0 = {0, 0, 0, 0}, d1 = d0;
  size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const v4d s = ld(S + k);
    d0 += s * ld(qd0 + k), d1 += s * ld(qd1 + k);
  }
  double r0 = total(d0), r1 = total(d1);
  for (; k < n; ++k) r0 += S[k] * qd0[k], r1 += S[k] * qd1[k];
  r[0] = r0, r[1] = r1;
}

void vtg__point_rates2(size_t n, const double *S, const double *qd, const size_t rail_off[2], double r[2])
{
  rates_two(n, S, qd + rail_off[0], qd + rail_off[1], r);
}

/* the unit-load mobility of both rails in rates_two's lanes and order: each term s (c s im) rounded as the three
 * passes it replaces (scatter c s into zeros, scale by im, multiply by s) */
CLONES static void mobility_two(size_t n, const double *restrict S, double c, const double *restrict im0,
                                const double *restrict im1, double *r)
{
  v4d d0 = {0, 0, 0, 0}, d1 = d0;
  size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const v4d s = ld(S + k), cs = c * s;
    d0 += s * (cs * ld(im0 + k)), d1 += s * (cs * ld(im1 + k));
  }
  double r0 = total(d0), r1 = total(d1);
  for (; k < n; ++k) r0 += S[k] * ((c * S[k]) * im0[k]), r1 += S[k] * ((c * S[k]) * im1[k]);
  r[0] = r0, r[1] = r1;
}

void vtg__point_mobility2(size_t n, const double *S, double c, const double *im, const size_t rail_off[2], double r[2])
{
  mobility_two(n, S, c, im + rail_off[0], im + rail_off[1], r);
}

/* static: the resolver of a cloned global function would be exported (GCC 12) */
CLONES static void scatter(size_t n, const double *S, const double *a, const size_t *rail_off, int nr, double *f)
{
  if (nr == 2) {
    double *restrict f0 = f + rail_off[0], *restrict f1 = f + rail_off[1];
    const double *restrict s = S, a0 = a[0], a1 = a[1];
    for (size_t k = 0; k < n; ++k) {
      f0[k] += a0 * s[k];
      f1[k] += a1 * s[k];
    }
  } else {
    double *restrict f0 = f + rail_off[0];
    const double *restrict s = S, a0 = a[0];
    for (size_t k = 0; k < n; ++k) f0[k] += a0 * s[k];
  }
}

void vtg__point_scatter(size_t n, const double *S, const double *a, const size_t *rail_off, int nr, double *f)
{
  scatter(n, S, a, rail_off, nr, f);
}
