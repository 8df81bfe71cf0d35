/* Moving calculation window and static equilibrium of the track (docs/track.md). */
#include <math.h>
#include <string.h>
#include "core/clones.h"
#include "core/internal.h"
#include "track/track_internal.h"

/* Project rail coordinates onto the window moved by s = shift pitch (new local x' = x - s):
 *   q'_j = sum_k P_jk q_k,  P_jk = (2/L) int_0^{L-s} sin(j pi x'/L) sin(k pi (x'+s)/L) dx'
 *   w'_j = sum_k Q_jk w_k,  Q_jk = the same with cosines (section rotations),
 * in closed form with sigma = pi s / L (the rail beyond the old window end is at rest):
 *   P_jk = [ (S_k - (-1)^(j+k) S_j)/(j-k) + (S_k + (-1)^(j+k) S_j)/(j+k) ] / pi,  S_k = sin(k sigma)
 *   Q_jk = [ (S_k - (-1)^(j+k) S_j)/(j-k) - (S_k + (-1)^(j+k) S_j)/(j+k) ] / pi
 *   P_jj = (1 - s/L) cos(j sigma) + S_j/(j pi),  Q_jj = (1 - s/L) cos(j sigma) - S_j/(j pi). */
VTG__CLONES static void project(vtg_track *t, size_t N, double *a, double *ad, double *b, double *bd)
{
  double *na = t->shift_tmp, *nad = na + t->Nmax, *nb = nad + t->Nmax, *nbd = nb + t->Nmax;
  const double *restrict S = t->shift_sin + 1, *restrict alt = t->shift_alt + 1, *restrict rp = t->shift_rp;
  const size_t Nm = t->Nmax;
  double TL = 1.0 - (double)t->shift_slabs / (double)t->nslab, sigma = M_PI * (double)t->shift_slabs / (double)t->nslab;
  for (size_t j = 1; j <= N; ++j) {
    /* (-1)^(j+k) S_j = alt_k sa; the kernels from tables: rm[k] = 1 / ((j - k) pi) (0 at k = j), rp[j + k] */
    const double sj = t->shift_sin[j], sa = t->shift_alt[j] * sj, cj = cos(j * sigma);
    const double *restrict rm = t->shift_rm + Nm - j + 1, *restrict rpj = rp + j + 1;
    vtg__v4d A = {0, 0, 0, 0}, Ad = A, B = A, Bd = A;
    size_t k = 0;
    for (; k + 4 <= N; k += 4) {
      const vtg__v4d s = VTG__LD4(S + k), as = VTG__LD4(alt + k) * sa;
      const vtg__v4d d1 = (s - as) * VTG__LD4(rm + k), d2 = (s + as) * VTG__LD4(rpj + k), P = d1 + d2;
      A += P * VTG__LD4(a + k), Ad += P * VTG__LD4(ad + k);
      if (b) {
        const vtg__v4d Q = d1 - d2;
        B += Q * VTG__LD4(b + k), Bd += Q * VTG__LD4(bd + k);
      }
    }
    double pa = VTG__TOTAL4(A), pad = VTG__TOTAL4(Ad), qb = VTG__TOTAL4(B), qbd = VTG__TOTAL4(Bd);
    for (; k < N; ++k) {
      const double d1 = (S[k] - alt[k] * sa) * rm[k], d2 = (S[k] + alt[k] * sa) * rpj[k];
      pa += (d1 + d2) * a[k], pad += (d1 + d2) * ad[k];
      if (b) qb += (d1 - d2) * b[k], qbd += (d1 - d2) * bd[k];
    }
    /* at k = j the loop gave +-S_j / (j pi) (rm = 0): the diagonal adds (1 - s/L) cos(j sigma) */
    pa += TL * cj * a[j - 1], pad += TL * cj * ad[j - 1];
    na[j - 1] = pa, nad[j - 1] = pad;
    if (b) {
      qb += TL * cj * b[j - 1], qbd += TL * cj * bd[j - 1];
      nb[j - 1] = qb, nbd[j - 1] = qbd;
    }
  }
  memcpy(a, na, N * sizeof(double));
  memcpy(ad, nad, N * sizeof(double));
  if (b) {
    memcpy(b, nb, N * sizeof(double));
    memcpy(bd, nbd, N * sizeof(double));
  }
}

/* shear branch dropped: the deflection field is sum gamma_k eta_k phi_k, so project gamma eta */
static void scale(double *a, const double *g, size_t n, int inverse)
{
  for (size_t k = 0; k < n; ++k) a[k] = inverse ? a[k] / g[k] : a[k] * g[k];
}

static void shift_once(vtg_track *t, double *q, double *qd)
{
  for (int r = 0; r < 2; ++r) {
    size_t o = r * t->rail_size;
    if (!t->rot) {
      scale(q + o + t->o_zq, t->gz, t->Nz, 0), scale(qd + o + t->o_zq, t->gz, t->Nz, 0);
      scale(q + o + t->o_yq, t->gy, t->Ny, 0), scale(qd + o + t->o_yq, t->gy, t->Ny, 0);
    }
    project(t, t->Nz, q + o + t->o_zq, qd + o + t->o_zq, t->rot ? q + o + t->o_zw : NULL, qd + o + t->o_zw);
    project(t, t->Ny, q + o + t->o_yq, qd + o + t->o_yq, t->rot ? q + o + t->o_yw : NULL, qd + o + t->o_yw);
    project(t, t->Nt, q + o + t->o_t, qd + o + t->o_t, NULL, NULL);
    if (!t->rot) {
      scale(q + o + t->o_zq, t->gz, t->Nz, 1), scale(qd + o + t->o_zq, t->gz, t->Nz, 1);
      scale(q + o + t->o_yq, t->gy, t->Ny, 1), scale(qd + o + t->o_yq, t->gy, t->Ny, 1);
    }
  }
  size_t keep = t->nslab - t->shift_slabs, ss = t->slab_size;
  double *sq = q + t->o_slab, *sqd = qd + t->o_slab;
  memmove(sq, sq + t->shift_slabs * ss, keep * ss * sizeof(double));
  memmove(sqd, sqd + t->shift_slabs * ss, keep * ss * sizeof(double));
  memset(sq + keep * ss, 0, t->shift_slabs * ss * sizeof(double));
  memset(sqd + keep * ss, 0, t->shift_slabs * ss * sizeof(double));
  t->x0 += t->shift_slabs * t->pitch;
  t->shifts++;
  for (int c = 0; c < VTG__EVAL_CACHE; ++c) t->cache_ok[c] = 0;
}

int vtg_track_follow(vtg_track *t, double x_min, double x_max, double *q, double *qd, size_t n, int *shifted)
{
  const char *fn = "vtg_track_follow";
  int rc = vtg__track_check(t, q, n, fn);
  if (rc) return rc;
  if (!qd) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'qd' is NULL", fn);
  if (!isfinite(x_min) || !isfinite(x_max))
    return vtg__fail(t->ctx, VTG_E_NONFINITE, "%s: load span [%g, %g] not finite", fn, x_min, x_max);
  if (x_max < x_min) return vtg__fail(t->ctx, VTG_E_RANGE, "%s: x_max %g < x_min %g", fn, x_max, x_min);
  if (x_max - x_min > t->L - 2.0 * t->pitch - t->shift_slabs * t->pitch)
    return vtg__fail(t->ctx, VTG_E_RANGE,
                     "%s: loads spanning %g m do not fit in the %g m window with a slab of margin at each end "
                     "(raise track.window_slabs)",
                     fn, x_max - x_min, t->L);
  int count = 0;
  double S = t->shift_slabs * t->pitch;
  while (0.5 * (x_min + x_max) - (t->x0 + 0.5 * t->L) > 0.5 * S) {
    shift_once(t, q, qd);
    ++count;
  }
  if (shifted) *shifted = count;
  if (x_min < t->x0 + t->pitch || x_max > t->x0 + t->L - t->pitch)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: loads [%g, %g] m are not inside the window [%g, %g] m with one slab of margin",
                     fn, x_min, x_max, t->x0, t->x0 + t->L);
  return VTG_OK;
}

/* Block-Jacobi preconditioner: 2x2 Timoshenko blocks with the smeared pad stiffness, diagonal elsewhere. */
static void precondition(const vtg_track *t, const double *r, double *z)
{
  double halfM = 0.5 * (double)t->M, b2 = t->b_pad * t->b_pad, a2 = t->a_pad * t->a_pad;
  double pz = t->kfz * t->cZ * t->cZ * halfM, py = t->kfy * t->cY * t->cY * halfM;
  double pt = (t->kfz * b2 + t->kfy * a2) * t->cT * t->cT * halfM;
  for (int rl = 0; rl < 2; ++rl) {
    size_t o = rl * t->rail_size;
    if (!t->rot) {
      for (size_t k = 0; k < t->Nz; ++k) z[o + t->o_zq + k] = r[o + t->o_zq + k] / (t->az[k] + pz);
      for (size_t k = 0; k < t->Ny; ++k) z[o + t->o_yq + k] = r[o + t->o_yq + k] / (t->ay[k] + py);
    }
    for (size_t k = 0; k < t->Nzw; ++k) {
      double A = t->az[k] + pz, B = t->bz[k], C = -t->cz[k], det = A * B - C * C;
      double r1 = r[o + t->o_zq + k], r2 = r[o + t->o_zw + k];
      z[o + t->o_zq + k] = (B * r1 - C * r2) / det;
      z[o + t->o_zw + k] = (A * r2 - C * r1) / det;
    }
    for (size_t k = 0; k < t->Nyw; ++k) {
      double A = t->ay[k] + py, B = t->by[k], C = -t->cy[k], det = A * B - C * C;
      double r1 = r[o + t->o_yq + k], r2 = r[o + t->o_yw + k];
      z[o + t->o_yq + k] = (B * r1 - C * r2) / det;
      z[o + t->o_yw + k] = (A * r2 - C * r1) / det;
    }
    for (size_t k = 0; k < t->Nt; ++k) z[o + t->o_t + k] = r[o + t->o_t + k] / (t->wt2[k] + pt);
  }
  for (size_t sl = 0; sl < t->nslab; ++sl) {
    size_t o = t->o_slab + sl * t->slab_size;
    for (size_t m = 0; m < t->ns; ++m) {
      double d = t->slab_w2[m];
      for (size_t p = 0; p < 2 * t->nf; ++p) {
        double W = t->seat_w[p * t->ns + m], T = t->seat_t[p * t->ns + m];
        d += t->kfz * (W * W + b2 * T * T);
      }
      z[o + m] = r[o + m] / d;
    }
    double dl = t->lat_k + t->kfy * 2.0 * t->nf / t->slab_mass, dw = t->yaw_k;
    for (size_t j = 0; j < t->nf; ++j) dw += t->kfy * 2.0 * t->seat_dx[j] * t->seat_dx[j] / t->slab_jz;
    z[o + t->ns] = r[o + t->ns] / dl;
    z[o + t->ns + 1] = r[o + t->ns + 1] / dw;
  }
}

static double dot(const double *a, const double *b, size_t n)
{
  double s = 0;
  for (size_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

int vtg_track_static_solve(vtg_track *t, size_t nloads, const int *rails, const double *x, const double *fy,
                           const double *fz, const double *mx, double *q, size_t n)
{
  const char *fn = "vtg_track_static_solve";
  int rc = vtg__track_check(t, q, n, fn);
  if (rc) return rc;
  if (nloads > 0 && (!rails || !x)) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'rails' or 'x' is NULL", fn);
  double *w = vtg__calloc(t->ctx, 4 * n, sizeof(double));
  if (!w) return VTG_E_NOMEM;
  double *r = w, *z = w + n, *p = w + 2 * n, *Ap = w + 3 * n;
  memset(q, 0, n * sizeof(double));
  for (size_t l = 0; l < nloads; ++l) {
    rc = vtg_track_point_load(t, rails[l], x[l], fy ? fy[l] : 0.0, fz ? fz[l] : 0.0, mx ? mx[l] : 0.0, r, n);
    if (rc) goto done;
  }
  double bn = sqrt(dot(r, r, n));
  if (bn == 0.0) goto done;
  precondition(t, r, z);
  memcpy(p, z, n * sizeof(double));
  double rz = dot(r, z, n);
  size_t maxit = 20000, it;
  for (it = 0; it < maxit; ++it) {
    vtg_track_forces(t, 0.0, p, t->zero, n, Ap);
    for (size_t i = 0; i < n; ++i) Ap[i] = -Ap[i];
    double pAp = dot(p, Ap, n);
    if (!(pAp > 0)) {
      rc = vtg__fail(t->ctx, VTG_E_NUMERIC, "%s: stiffness not positive definite (p'Kp = %g) at iteration %zu", fn, pAp,
                     it);
      goto done;
    }
    double alpha = rz / pAp;
    for (size_t i = 0; i < n; ++i) {
      q[i] += alpha * p[i];
      r[i] -= alpha * Ap[i];
    }
    if (sqrt(dot(r, r, n)) <= 1e-10 * bn) break;
    precondition(t, r, z);
    double rz2 = dot(r, z, n), beta = rz2 / rz;
    rz = rz2;
    for (size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  if (it == maxit)
    rc = vtg__fail(t->ctx, VTG_E_NUMERIC, "%s: conjugate gradients did not converge in %zu iterations", fn, maxit);
done:
  vtg__free(w);
  return rc;
}
