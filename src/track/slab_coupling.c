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

/* Sign of a class-c mode's shape (tr = 0) or of its dw/dy (tr = 1) at the seat (j, r) against the quarter's seat
 * (min(j, nf-1-j), rail 0): x-odd modes change sign across the centre in x, y-odd shapes (and y-even slopes)
 * across the track axis. */
static double seat_sign(size_t c, int mirror_x, int r, int tr)
{
  double s = (mirror_x && (c & 2)) ? -1.0 : 1.0;
  int y_odd = (int)(c & 1) ^ tr;
  return (r == 1 && y_odd) ? -s : s;
}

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
  t->seat_sg = vtg__calloc(ctx, 16 * t->nf, sizeof(double));
  int rc = VTG_OK;
  if (!perm || !t->slab_w2 || !t->seat_w || !t->seat_t || !t->seat_a || !t->seat_at || !t->seat_sg) {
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
  for (size_t j = 0; j < t->nf; ++j) /* signs against the quarter's seats */
    for (int r = 0; r < 2; ++r)
      for (size_t c = 0; c < 4; ++c)
        for (int tr = 0; tr < 2; ++tr) t->seat_sg[((j * 2 + r) * 4 + c) * 2 + tr] = seat_sign(c, j > t->nf - 1 - j, r, tr);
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

/* 4 doubles per vector, loaded unaligned (as in point_sums.c): AVX2 or two SSE2 halves, the same lane arithmetic */
typedef double v4d __attribute__((vector_size(32), aligned(8), may_alias));
#define ld(p) (*(const v4d *)(p))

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

void vtg__slab_seat_motion(vtg_track *t, const double *q, const double *qd)
{
  size_t nsl = t->nslab, ss = t->slab_size, nf = t->nf, nh = t->nh, R = seat_rows(nh), np2 = 2 * nf;
  double y[4][VTG__SEAT_ROWS], yd[4][VTG__SEAT_ROWS];
  for (size_t sl = 0; sl < nsl; ++sl) {
    size_t o = t->o_slab + sl * ss;
    for (size_t c = 0; c < 4; ++c) {
      size_t a = t->cls_off[c];
      class_rows(t->cls_off[c + 1] - a, R, t->seat_a + a * R, q + o + a, qd + o + a, y[c], yd[c]);
    }
    for (size_t j = 0; j < nf; ++j) {
      int mx = j > nf - 1 - j;
      size_t jh = mx ? nf - 1 - j : j;
      for (int r = 0; r < 2; ++r) {
        double zs = 0, zds = 0, ts = 0, tds = 0;
        const double *sg = t->seat_sg + (j * 2 + r) * 8;
        for (size_t c = 0; c < 4; ++c) {
          double sw = sg[2 * c], st = sg[2 * c + 1];
          zs += sw * y[c][jh], zds += sw * yd[c][jh];
          ts += st * y[c][nh + jh], tds += st * yd[c][nh + jh];
        }
        size_t pz = (2 * j + r) * nsl + sl, pt = (np2 + 2 * j + r) * nsl + sl;
        t->slab_y[pz] = zs, t->slab_yd[pz] = zds, t->slab_y[pt] = ts, t->slab_yd[pt] = tds;
      }
    }
  }
}

void vtg__slab_seat_forces(vtg_track *t, double *f)
{
  size_t nsl = t->nslab, ss = t->slab_size, nf = t->nf, nh = t->nh, R = seat_rows(nh), np2 = 2 * nf;
  double g[4][VTG__SEAT_ROWS];
  for (size_t sl = 0; sl < nsl; ++sl) {
    memset(g, 0, sizeof g);
    for (size_t j = 0; j < nf; ++j) {
      int mx = j > nf - 1 - j;
      size_t jh = mx ? nf - 1 - j : j;
      for (int r = 0; r < 2; ++r) {
        double Fz = t->slab_F[(2 * j + r) * nsl + sl], Mb = t->slab_F[(np2 + 2 * j + r) * nsl + sl];
        const double *sg = t->seat_sg + (j * 2 + r) * 8;
        for (size_t c = 0; c < 4; ++c) {
          g[c][jh] += sg[2 * c] * Fz;
          g[c][nh + jh] += sg[2 * c + 1] * Mb;
        }
      }
    }
    size_t o = t->o_slab + sl * ss;
    for (size_t c = 0; c < 4; ++c) {
      size_t a = t->cls_off[c];
      class_back(t->cls_off[c + 1] - a, 2 * nh, t->seat_at + a * R, g[c], f + o + a);
    }
  }
}
