/* CRTS II slab: free-edged Kirchhoff plate by the Ritz method on products of free-free beam
 * functions (Warburton's basis), solved as K a = omega^2 M a with LAPACK dsygvd (OpenBLAS, one thread: vtg__dsygvd),
 * on a uniform Winkler-Kelvin CA-mortar foundation over a rigid base (docs/track.md). */
#include <math.h>
#include <gsl/gsl_integration.h>
#include "core/internal.h"
#include "track/track_internal.h"
#include "track/slab.h"

/* Integrals over [0, len] of products of beam functions and derivatives: I[(da*3+db)][i*nb+j] =
 * int X_i^(da) X_j^(db) for (da, db) in {(0,0), (1,1), (2,2), (2,0)}. */
static void beam_integrals(const gsl_integration_glfixed_table *tab, size_t nb, double len, double *I00, double *I11,
                           double *I22, double *I20, double *vals)
{
  size_t nq = tab->n;
  /* vals: [nq][nb][3] */
  for (size_t q = 0; q < nq; ++q) {
    double xq, wq;
    gsl_integration_glfixed_point(0.0, len, q, &xq, &wq, tab);
    for (size_t i = 0; i < nb; ++i) {
      double *v = vals + (q * nb + i) * 3;
      vtg__ff_beam(i, len, xq, v, v + 1, v + 2);
    }
  }
  for (size_t i = 0; i < nb; ++i)
    for (size_t j = 0; j < nb; ++j) {
      double s00 = 0, s11 = 0, s22 = 0, s20 = 0;
      for (size_t q = 0; q < nq; ++q) {
        double xq, wq;
        gsl_integration_glfixed_point(0.0, len, q, &xq, &wq, tab);
        const double *a = vals + (q * nb + i) * 3, *b = vals + (q * nb + j) * 3;
        s00 += wq * a[0] * b[0];
        s11 += wq * a[1] * b[1];
        s22 += wq * a[2] * b[2];
        s20 += wq * a[2] * b[0];
      }
      I00[i * nb + j] = s00, I11[i * nb + j] = s11, I22[i * nb + j] = s22, I20[i * nb + j] = s20;
    }
}

/* Parity class of the basis product X_m(x) Y_n(y): free-free beam function i is even about the centre for even
 * i (translation, first elastic, ...) and odd for odd i, so K and M couple only products of the same class
 * (m mod 2, n mod 2). */
static size_t basis_class(size_t r, size_t by) { return (r / by % 2) * 2 + r % by % 2; }

/* Shape and dw/dy at (x, y) of the mode with Ritz coefficients a (index m by + n), times sg. */
static void mode_at(const vtg__slab_spec *sp, size_t bx, size_t by, const double *a, double sg, double x, double y,
                    double *w, double *t)
{
  double sw = 0, st = 0;
  for (size_t m = 0; m < bx; ++m) {
    double X, dX, ddX;
    vtg__ff_beam(m, sp->len, x, &X, &dX, &ddX);
    for (size_t n = 0; n < by; ++n) {
      double Y, dY, ddY;
      vtg__ff_beam(n, sp->wid, y, &Y, &dY, &ddY);
      sw += a[m * by + n] * X * Y;
      st += a[m * by + n] * X * dY;
    }
  }
  *w = sg * sw;
  *t = sg * st;
}

/* K a = omega^2 M a solved per parity class (4 problems of about nb/4, LAPACK dsygvd): every mode has a definite
 * parity in x and y, also where modes of two classes are (nearly) degenerate, which the slab coupling uses
 * (track.c, slab_seats). The modes below the cut-off are stored in ascending frequency with their class
 * (res->cls; res->ncls counts them). K and Mm (nb x nb, row-major, symmetric) are used as workspace. */
static int class_modes(vtg_context *ctx, const vtg__slab_spec *sp, size_t bx, size_t by, double *K, double *Mm,
                       size_t npts, const double *px, const double *py, vtg__slab_result *res)
{
  const char *fn = "vtg_track_create";
  size_t nb = bx * by;
  double rho_h = sp->rho * sp->h, w_mortar2 = sp->k_mortar / rho_h, wc = 2.0 * M_PI * sp->cutoff_Hz;
  double *Kc = vtg__calloc(ctx, nb * nb, sizeof(double)), *Mc = vtg__calloc(ctx, nb * nb, sizeof(double));
  double *w = vtg__calloc(ctx, nb, sizeof(double)), *vec = vtg__calloc(ctx, nb * nb, sizeof(double));
  double *val = vtg__calloc(ctx, nb, sizeof(double));
  size_t *idx = vtg__calloc(ctx, nb, sizeof(size_t));
  int rc = VTG_OK;
  if (!Kc || !Mc || !w || !vec || !val || !idx) {
    rc = vtg__fail(ctx, VTG_E_NOMEM, "%s: slab Ritz matrices (%zu functions)", fn, nb);
    goto done;
  }
  size_t keep = 0;
  double w2_low = INFINITY;
  for (size_t c = 0; c < 4; ++c) { /* the kept eigenpairs of every class, in class order */
    size_t nc = 0;
    for (size_t r = 0; r < nb; ++r)
      if (basis_class(r, by) == c) idx[nc++] = r;
    if (nc == 0) continue;
    for (size_t i = 0; i < nc; ++i)
      for (size_t j = 0; j < nc; ++j) {
        Kc[i * nc + j] = K[idx[i] * nb + idx[j]];
        Mc[i * nc + j] = Mm[idx[i] * nb + idx[j]];
      }
    int info = 0;
    if ((rc = vtg__dsygvd(ctx, nc, Kc, Mc, w, &info))) goto done;
    if (info != 0) {
      rc = vtg__fail(ctx, VTG_E_NUMERIC, "%s: slab plate eigenproblem (dsygvd) failed, info = %d", fn, info);
      goto done;
    }
    res->ncls[c] = 0;
    for (size_t j = 0; j < nc; ++j) { /* Kc: eigenvector j at Kc[j nc ..], M-normalised */
      double w2 = (w[j] > 0 ? w[j] : 0.0) + w_mortar2;
      if (w2 < w2_low) w2_low = w2;
      if (sqrt(w2) > wc) continue;
      memset(vec + keep * nb, 0, nb * sizeof(double));
      for (size_t i = 0; i < nc; ++i) vec[keep * nb + idx[i]] = Kc[j * nc + i];
      val[keep++] = w[j];
      ++res->ncls[c];
    }
  }
  if (keep == 0) {
    rc = vtg__fail(ctx, VTG_E_RANGE, "%s: no slab mode below track.slab.cutoff_Hz = %g Hz (lowest %g Hz)", fn,
                   sp->cutoff_Hz, sqrt(w2_low) / (2 * M_PI));
    goto done;
  }
  res->ns = keep;
  res->w2 = vtg__calloc(ctx, keep, sizeof(double));
  res->wplate = vtg__calloc(ctx, keep, sizeof(double));
  res->W = vtg__calloc(ctx, npts * keep, sizeof(double));
  res->T = vtg__calloc(ctx, npts * keep, sizeof(double));
  res->cls = vtg__calloc(ctx, keep, 1);
  if (!res->w2 || !res->W || !res->T || !res->wplate || !res->cls) {
    rc = vtg__fail(ctx, VTG_E_NOMEM, "%s: slab modes", fn);
    goto done;
  }
  /* ascending frequency over all classes (insertion sort of the collected order; ties keep the class order) */
  for (size_t j = 0; j < keep; ++j) idx[j] = j;
  for (size_t j = 1; j < keep; ++j)
    for (size_t i = j; i > 0 && val[idx[i]] < val[idx[i - 1]]; --i) {
      size_t tmp = idx[i];
      idx[i] = idx[i - 1], idx[i - 1] = tmp;
    }
  for (size_t j = 0; j < keep; ++j) {
    size_t src = idx[j], c = 0;
    for (size_t acc = res->ncls[0]; src >= acc; acc += res->ncls[++c]) {
    }
    res->cls[j] = (unsigned char)c;
    res->w2[j] = (val[src] > 0 ? val[src] : 0.0) + w_mortar2;
    res->wplate[j] = val[src] > 0 ? sqrt(val[src]) : 0.0;
    const double *v = vec + src * nb;
    /* sign convention: the largest coefficient positive (deterministic shapes) */
    size_t imax = 0;
    for (size_t r = 1; r < nb; ++r)
      if (fabs(v[r]) > fabs(v[imax])) imax = r;
    double sg = v[imax] < 0 ? -1.0 : 1.0;
    for (size_t p = 0; p < npts; ++p) mode_at(sp, bx, by, v, sg, px[p], py[p], &res->W[p * keep + j], &res->T[p * keep + j]);
  }
done:
  vtg__free(Kc), vtg__free(Mc), vtg__free(w), vtg__free(vec), vtg__free(val), vtg__free(idx);
  return rc;
}

int vtg__slab_modes(vtg_context *ctx, const vtg__slab_spec *sp, size_t npts, const double *px, const double *py,
                    vtg__slab_result *res)
{
  const char *fn = "vtg_track_create";
  size_t bx = sp->basis_x, by = sp->basis_y, nb = bx * by, nmax = bx > by ? bx : by;
  int rc = VTG_OK;
  double D = sp->E * pow(sp->h, 3) / (12.0 * (1.0 - sp->nu * sp->nu));
  double rho_h = sp->rho * sp->h;
  size_t nq = 8 * nmax + 24;
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(nq);
  double *Ix = vtg__calloc(ctx, 4 * bx * bx, sizeof(double));
  double *Iy = vtg__calloc(ctx, 4 * by * by, sizeof(double));
  double *vals = vtg__calloc(ctx, nq * nmax * 3, sizeof(double));
  double *K = vtg__calloc(ctx, nb * nb, sizeof(double));
  double *Mm = vtg__calloc(ctx, nb * nb, sizeof(double));
  memset(res, 0, sizeof *res);
  if (!tab || !Ix || !Iy || !vals || !K || !Mm) {
    rc = vtg__fail(ctx, VTG_E_NOMEM, "%s: slab Ritz matrices (%zu functions)", fn, nb);
    goto done;
  }
  double *Ix00 = Ix, *Ix11 = Ix + bx * bx, *Ix22 = Ix + 2 * bx * bx, *Ix20 = Ix + 3 * bx * bx;
  double *Iy00 = Iy, *Iy11 = Iy + by * by, *Iy22 = Iy + 2 * by * by, *Iy20 = Iy + 3 * by * by;
  beam_integrals(tab, bx, sp->len, Ix00, Ix11, Ix22, Ix20, vals);
  beam_integrals(tab, by, sp->wid, Iy00, Iy11, Iy22, Iy20, vals);
  for (size_t m = 0; m < bx; ++m)
    for (size_t n = 0; n < by; ++n)
      for (size_t p = 0; p < bx; ++p)
        for (size_t q = 0; q < by; ++q) {
          size_t r = m * by + n, s = p * by + q;
          double k = Ix22[m * bx + p] * Iy00[n * by + q] + Ix00[m * bx + p] * Iy22[n * by + q] +
                     sp->nu * (Ix20[m * bx + p] * Iy20[q * by + n] + Ix20[p * bx + m] * Iy20[n * by + q]) +
                     2.0 * (1.0 - sp->nu) * Ix11[m * bx + p] * Iy11[n * by + q];
          K[r * nb + s] = D * k;
          Mm[r * nb + s] = rho_h * Ix00[m * bx + p] * Iy00[n * by + q];
        }
  /* symmetrise against quadrature round-off */
  for (size_t r = 0; r < nb; ++r)
    for (size_t s = r + 1; s < nb; ++s) {
      double a = 0.5 * (K[r * nb + s] + K[s * nb + r]), b = 0.5 * (Mm[r * nb + s] + Mm[s * nb + r]);
      K[r * nb + s] = K[s * nb + r] = a;
      Mm[r * nb + s] = Mm[s * nb + r] = b;
    }
  rc = class_modes(ctx, sp, bx, by, K, Mm, npts, px, py, res);
done:
  if (tab) gsl_integration_glfixed_table_free(tab);
  vtg__free(Ix);
  vtg__free(Iy);
  vtg__free(vals);
  vtg__free(K);
  vtg__free(Mm);
  if (rc) vtg__slab_result_free(res);
  return rc;
}

void vtg__slab_result_free(vtg__slab_result *r)
{
  vtg__free(r->w2);
  vtg__free(r->wplate);
  vtg__free(r->W);
  vtg__free(r->T);
  vtg__free(r->cls);
  memset(r, 0, sizeof *r);
}
