/* The slab side of the fastener coupling (docs/track.md, Slabs; docs/performance.md): the seat motions of every
 * slab from its plate modes and the seat forces back onto them. Every plate mode is even or odd about the slab
 * centre in x and in y (slab.c solves the four parity classes apart) and the rail seats lie symmetric about it,
 * so a mode's values at the 2 nf seats follow from those at the ceil(nf/2) seats of one quarter with signs: the
 * coupling works on 2 ceil(nf/2) rows (shape W and dw/dy T) per class instead of 4 nf rows per mode, a quarter of
 * the products of the full [W; T] x modes. */
#include <string.h>
#include "core/clones.h"
#include "core/internal.h"
#include "track/track_internal.h"
#include "track/slab.h"

/* rows per class: W at the quarter's nh seats, then dw/dy, padded with zero rows to whole 4-double vectors */
static size_t seat_rows(size_t nh) { return (2 * nh + 3) / 4 * 4; }

int vtg__slab_seats_init(vtg_track *t, vtg__slab_result *sr)
{
  vtg_context *ctx = t->ctx;
  size_t ns = sr->ns, np = 2 * t->nf, nh = (t->nf + 1) / 2, R = seat_rows(nh);
  size_t *perm = vtg__calloc(ctx, ns, sizeof(size_t));
  t->slab_w2 = vtg__calloc(ctx, ns, sizeof(double));
  t->seat_w = vtg__calloc(ctx, np * ns, sizeof(double));
  t->seat_t = vtg__calloc(ctx, np * ns, sizeof(double));
  t->seat_a = vtg__calloc(ctx, R * ns, sizeof(double));
  t->seat_at = vtg__calloc(ctx, R * ns, sizeof(double));
  int rc = VTG_OK;
  if (!perm || !t->slab_w2 || !t->seat_w || !t->seat_t || !t->seat_a || !t->seat_at) {
    rc = VTG_E_NOMEM;
    goto done;
  }
  /* the modes class by class, ascending within a class (sr holds them ascending overall) */
  size_t k = 0;
  t->cls_off[0] = 0;
  for (size_t c = 0; c < 4; ++c) {
    for (size_t m = 0; m < ns; ++m)
      if (sr->cls[m] == c) perm[k++] = m;
    t->cls_off[c + 1] = k;
  }
  t->ns = ns, t->nh = nh;
  for (size_t m = 0; m < ns; ++m) {
    size_t s = perm[m];
    t->slab_w2[m] = sr->w2[s];
    for (size_t p = 0; p < np; ++p) {
      t->seat_w[p * ns + m] = sr->W[p * ns + s];
      t->seat_t[p * ns + m] = sr->T[p * ns + s];
    }
  }
  /* per class c (modes o = cls_off[c] .. cls_off[c+1]): seat_a[o R + (m - o) R + row] and its transpose
   * seat_at[o R + row nc + (m - o)], rows 0..nh-1 the shapes at the quarter's seats (j, rail 0), nh..R-1 dw/dy */
  for (size_t c = 0; c < 4; ++c) {
    size_t o = t->cls_off[c], nc = t->cls_off[c + 1] - o;
    for (size_t m = 0; m < nc; ++m)
      for (size_t j = 0; j < nh; ++j) {
        double W = t->seat_w[(2 * j) * ns + o + m], T = t->seat_t[(2 * j) * ns + o + m];
        t->seat_a[o * R + m * R + j] = W, t->seat_a[o * R + m * R + nh + j] = T;
        t->seat_at[o * R + j * nc + m] = W, t->seat_at[o * R + (nh + j) * nc + m] = T;
      }
  }
done:
  vtg__free(perm);
  vtg__free(sr->w2), vtg__free(sr->W), vtg__free(sr->T), vtg__free(sr->wplate), vtg__free(sr->cls);
  memset(sr, 0, sizeof *sr);
  return rc;
}

/* 4 doubles per vector (core/clones.h): AVX2 or two SSE2 halves, the same lane arithmetic */
typedef vtg__v4d v4d;
#define ld(p) VTG__LD4(p)

/* y[row] = sum_m x_m a[m R + row] over the nc modes of a class, 4 rows per vector (R a multiple of 4) */
VTG__CLONES static void class_rows(size_t nc, size_t R, const double *restrict a, const double *restrict x,
                                   const double *restrict xd, double *restrict y, double *restrict yd)
{
  for (size_t b = 0; b < R; b += 4) {
    v4d s = {0, 0, 0, 0}, sd = s;
    for (size_t m = 0; m < nc; ++m) {
      const v4d am = ld(a + m * R + b);
      s += x[m] * am;
      sd += xd[m] * am;
    }
    for (int l = 0; l < 4; ++l) y[b + l] = s[l], yd[b + l] = sd[l];
  }
}

/* f_m -= sum_row at[row nc + m] g[row]: modes in the inner loop */
VTG__CLONES static void class_back(size_t nc, size_t R, const double *restrict at, const double *restrict g,
                                   double *restrict f)
{
  for (size_t r = 0; r < R; ++r) {
    const double gr = g[r], *restrict ar = at + r * nc;
    for (size_t m = 0; m < nc; ++m) f[m] -= ar[m] * gr;
  }
}

#define VTG__SEAT_ROWS 44 /* seat_rows(ceil(nf/2)) <= 40 (track.slab.fasteners <= 40) */

/* The four seats mirrored about the slab centre from a quarter seat jh, (j, r) = (jh, 0), (jh, 1), (j', 0), (j', 1),
 * j' = nf - 1 - jh: with the class values y[c] (c = 2 (x odd) + (y odd)) the shapes are a Walsh-Hadamard
 * butterfly, W = (y0 + y2) +- (y1 + y3) at jh and (y0 - y2) +- (y1 - y3) at j' (y-odd classes change sign on rail
 * 1, x-odd ones at j'); the slopes dw/dy the same with the y parity swapped. The seat forces go back by the
 * transposed butterflies. */
void vtg__slab_seat_motion(vtg_track *t, const double *q, const double *qd)
{
  size_t nsl = t->nslab, ss = t->slab_size, nf = t->nf, nh = t->nh, R = seat_rows(nh), np2 = 2 * nf;
  double y[2][4][VTG__SEAT_ROWS];
  for (size_t sl = 0; sl < nsl; ++sl) {
    size_t o = t->o_slab + sl * ss;
    for (size_t c = 0; c < 4; ++c) {
      size_t a = t->cls_off[c];
      class_rows(t->cls_off[c + 1] - a, R, t->seat_a + a * R, q + o + a, qd + o + a, y[0][c], y[1][c]);
    }
    for (size_t jh = 0; jh < nh; ++jh) {
      size_t jm = nf - 1 - jh, pw[4] = {2 * jh, 2 * jh + 1, 2 * jm, 2 * jm + 1};
      for (int v = 0; v < 2; ++v) { /* v = 0: from q, 1: from qd */
        double *out = v == 0 ? t->slab_y : t->slab_yd;
        const double *y0 = y[v][0], *y1 = y[v][1], *y2 = y[v][2], *y3 = y[v][3];
        double a = y0[jh] + y2[jh], b = y1[jh] + y3[jh], c = y0[jh] - y2[jh], d = y1[jh] - y3[jh];
        size_t k = nh + jh;
        double ta = y0[k] + y2[k], tb = y1[k] + y3[k], tc = y0[k] - y2[k], td = y1[k] - y3[k];
        double w[4] = {a + b, a - b, c + d, c - d}, tt[4] = {ta + tb, tb - ta, tc + td, td - tc};
        for (int i = 0; i < (jm == jh ? 2 : 4); ++i) {
          out[pw[i] * nsl + sl] = w[i];
          out[(np2 + pw[i]) * nsl + sl] = tt[i];
        }
      }
    }
  }
}

void vtg__slab_seat_forces(vtg_track *t, double *f)
{
  size_t nsl = t->nslab, ss = t->slab_size, nf = t->nf, nh = t->nh, R = seat_rows(nh), np2 = 2 * nf;
  double g[4][VTG__SEAT_ROWS];
  for (size_t sl = 0; sl < nsl; ++sl) {
    for (size_t jh = 0; jh < nh; ++jh) {
      size_t jm = nf - 1 - jh, pw[4] = {2 * jh, 2 * jh + 1, 2 * jm, 2 * jm + 1};
      double F[4] = {0, 0, 0, 0}, M[4] = {0, 0, 0, 0};
      for (int i = 0; i < (jm == jh ? 2 : 4); ++i) {
        F[i] = t->slab_F[pw[i] * nsl + sl];
        M[i] = t->slab_F[(np2 + pw[i]) * nsl + sl];
      }
      double p = F[0] + F[1], m = F[0] - F[1], P = F[2] + F[3], Q = F[2] - F[3];
      g[0][jh] = p + P, g[1][jh] = m + Q, g[2][jh] = p - P, g[3][jh] = m - Q;
      double tp = M[0] + M[1], tm = M[0] - M[1], TP = M[2] + M[3], TQ = M[2] - M[3];
      g[0][nh + jh] = tm + TQ, g[1][nh + jh] = tp + TP, g[2][nh + jh] = tm - TQ, g[3][nh + jh] = tp - TP;
    }
    size_t o = t->o_slab + sl * ss;
    for (size_t c = 0; c < 4; ++c) {
      size_t a = t->cls_off[c];
      class_back(t->cls_off[c + 1] - a, 2 * nh, t->seat_at + a * R, g[c], f + o + a);
    }
  }
}
