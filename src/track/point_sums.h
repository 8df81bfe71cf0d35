/* Fused modal sums of the rail point evaluation and point loads (Wang et al. eqs. 5-7: the rail's
 * deflection at x is sum_k phi_k(x) q_k, a point load F adds F phi_k(x) to each modal force). One pass over
 * the modes per table instead of one BLAS call per sum: the tables and the coordinates are read once
 * (docs/performance.md). Sums in 4 interleaved lanes: the rounding of a reordered sum, as any BLAS
 * ddot. */
#ifndef VTG_TRACK_POINT_SUMS_H
#define VTG_TRACK_POINT_SUMS_H

#include <stddef.h>

/* r[0] = S.q, r[1] = C.q, r[2] = S.qd (C may be NULL: r[1] = 0), for each of the nr rails whose
 * coordinates start at q + rail_off[i] / qd + rail_off[i] (nr = 1 or 2); r has 3 nr entries. */
void vtg__point_sums3(size_t n, const double *S, const double *C, const double *q, const double *qd,
                      const size_t *rail_off, int nr, double *r);

/* r[i] = S.qd for the two rails at qd + rail_off[i]: the third sums of vtg__point_sums3 alone, bit-identical */
void vtg__point_rates2(size_t n, const double *S, const double *qd, const size_t rail_off[2], double r[2]);

/* r[i] = sum_k S_k ((c S_k) im_k) for the two rails at im + rail_off[i], in the lanes of vtg__point_rates2: the
 * point mobility of unit loads, bit-identical to scattering c S into zeros, scaling by im and summing with S */
void vtg__point_mobility2(size_t n, const double *S, double c, const double *im, const size_t rail_off[2], double r[2]);

/* f + rail_off[i] += a[i] S, i < nr (nr = 1 or 2). */
void vtg__point_scatter(size_t n, const double *S, const double *a, const size_t *rail_off, int nr, double *f);

#endif
