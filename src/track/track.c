/* The slab track: rails (eqs. 5-7 of Wang et al.), fasteners, slabs, moving window (docs/track.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "core/clones.h"
#include "core/internal.h"
#include "params/param_def.h"
#include "track/track_internal.h"
#include "track/point_sums.h"
#include "track/track_rails.h"
#include "track/slab.h"

size_t vtg_track_dof_count(const vtg_track *t) { return t ? t->n : 0; }

int vtg_track_dof_name(const vtg_track *t, size_t i, char *buf, size_t size, size_t *needed)
{
  const char *fn = "vtg_track_dof_name";
  if (!t) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: argument 'track' is NULL", fn);
  if (i >= t->n) return vtg__fail(t->ctx, VTG_E_DIM, "%s: index %zu >= %zu coordinates", fn, i, t->n);
  char name[96];
  if (i < t->o_slab) {
    size_t r = i / t->rail_size, k = i % t->rail_size;
    if (k < t->o_zw) snprintf(name, sizeof name, "track.rail%zu.vertical.q%zu", r, k + 1);
    else if (k < t->o_yq) snprintf(name, sizeof name, "track.rail%zu.vertical.w%zu", r, k - t->o_zw + 1);
    else if (k < t->o_yw) snprintf(name, sizeof name, "track.rail%zu.lateral.q%zu", r, k - t->o_yq + 1);
    else if (k < t->o_t) snprintf(name, sizeof name, "track.rail%zu.lateral.w%zu", r, k - t->o_yw + 1);
    else snprintf(name, sizeof name, "track.rail%zu.torsion.q%zu", r, k - t->o_t + 1);
  } else {
    size_t j = i - t->o_slab, sl = j / t->slab_size, k = j % t->slab_size;
    if (k < t->ns) snprintf(name, sizeof name, "track.slab%zu.mode%zu", sl, k);
    else if (k == t->ns) snprintf(name, sizeof name, "track.slab%zu.lateral", sl);
    else snprintf(name, sizeof name, "track.slab%zu.yaw", sl);
  }
  size_t len = strlen(name) + 1;
  if (needed) *needed = len;
  if (!buf && size == 0) return VTG_OK;
  if (!buf || size < len) return vtg__fail(t->ctx, VTG_E_DIM, "%s: buffer of %zu bytes, %zu needed", fn, size, len);
  memcpy(buf, name, len);
  return VTG_OK;
}

int vtg_track_info(const vtg_track *t, const char *what, double *value)
{
  const char *fn = "vtg_track_info";
  if (!t) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: argument 'track' is NULL", fn);
  if (!what || !value) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'what' or 'value' is NULL", fn);
  struct {
    const char *k;
    double v;
  } tab[] = {{"window_start_m", t->x0},
             {"window_length_m", t->L},
             {"fastener_spacing_m", t->d},
             {"fasteners_per_rail", (double)t->M},
             {"slabs", (double)t->nslab},
             {"modes_vertical", (double)t->Nz},
             {"modes_lateral", (double)t->Ny},
             {"modes_torsion", (double)t->Nt},
             {"slab_modes", (double)t->ns},
             {"max_frequency_Hz", t->max_freq_Hz},
             {"shifts", (double)t->shifts},
             {"head_to_shear_centre_m", t->h_head},
             {"seat_y_m", t->seat_y},
             {"slab_mass_kg", t->slab_mass}};
  for (size_t i = 0; i < sizeof tab / sizeof tab[0]; ++i)
    if (strcmp(tab[i].k, what) == 0) {
      *value = tab[i].v;
      return VTG_OK;
    }
  return vtg__fail(t->ctx, VTG_E_UNKNOWN_KEY, "%s: no fact named '%s'", fn, what);
}

int vtg_track_rail_frequencies(const vtg_track *t, int direction, size_t n, double *lower, double *upper)
{
  const char *fn = "vtg_track_rail_frequencies";
  if (!t) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: argument 'track' is NULL", fn);
  if (direction < 0 || direction > 2)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: direction %d (0 vertical, 1 lateral, 2 torsion)", fn, direction);
  size_t N = direction == 0 ? t->Nz : direction == 1 ? t->Ny : t->Nt;
  if (n > N) return vtg__fail(t->ctx, VTG_E_DIM, "%s: %zu frequencies asked, the direction has %zu modes", fn, n, N);
  for (size_t k = 0; k < n; ++k) {
    double lo, hi;
    if (direction == 2) {
      lo = sqrt(t->wt2[k]);
      hi = NAN;
    } else if (!t->rot) {
      lo = sqrt(direction == 0 ? t->az[k] : t->ay[k]);
      hi = NAN;
    } else if (direction == 0) {
      vtg__timoshenko_branches(t->az[k], t->bz[k], t->cz[k], &lo, &hi);
    } else {
      vtg__timoshenko_branches(t->ay[k], t->by[k], t->cy[k], &lo, &hi);
    }
    if (lower) lower[k] = lo / (2 * M_PI);
    if (upper) upper[k] = hi / (2 * M_PI);
  }
  return VTG_OK;
}

int vtg__track_check(vtg_track *t, const double *q, size_t n, const char *func)
{
  if (!t) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: argument 'track' is NULL", func);
  if (!q) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: state array is NULL", func);
  if (n != t->n) return vtg__fail(t->ctx, VTG_E_DIM, "%s: n = %zu, the track has %zu coordinates", func, n, t->n);
  return VTG_OK;
}

/* The modes fold onto the DST bins in runs (fold_index): with K = k + 1 the mode number, the modes K = j 2M + 1 ..
 * j 2M + M - 1 go to bins 0..M-2 in order, K = j 2M + M + 1 .. j 2M + 2M - 1 to bins M-2..0 in reverse, and
 * K = j 2M + M, (j + 1) 2M vanish at every fastener. Walking the runs in ascending k visits every bin's modes in
 * the same order as a loop over k with a table of bins, without that index array, and the compiler
 * vectorises the runs (docs/performance.md). g[b] += fs_k (a x_k + c xd_k) for k < N: */
VTG__CLONES static void fold_add(double *restrict g, size_t M, size_t N, const double *restrict fs, double a,
                     const double *restrict x, double c, const double *restrict xd)
{
  for (size_t k0 = 0; k0 < N; k0 += 2 * M) {
    size_t n1 = N - k0 < M - 1 ? N - k0 : M - 1;
    const double *f1 = fs + k0, *x1 = x + k0, *d1 = xd + k0;
    for (size_t i = 0; i < n1; ++i) g[i] += f1[i] * (a * x1[i] + c * d1[i]);
    if (N <= k0 + M) break;
    size_t n2 = N - (k0 + M) < M - 1 ? N - (k0 + M) : M - 1;
    const double *f2 = fs + k0 + M, *x2 = x + k0 + M, *d2 = xd + k0 + M;
    double *gr = g + (M - 2);
    for (size_t i = 0; i < n2; ++i) gr[-(ptrdiff_t)i] += f2[i] * (a * x2[i] + c * d2[i]);
  }
}

/* f_k += scale fs_k d_b for k < N, b the bin of mode k (fold_add's runs; vanishing modes get nothing) */
VTG__CLONES static void fold_gather(double *restrict f, size_t M, size_t N, const double *restrict fs, double scale,
                        const double *restrict d)
{
  for (size_t k0 = 0; k0 < N; k0 += 2 * M) {
    size_t n1 = N - k0 < M - 1 ? N - k0 : M - 1;
    double *f1 = f + k0;
    const double *s1 = fs + k0;
    for (size_t i = 0; i < n1; ++i) f1[i] += scale * s1[i] * d[i];
    if (N <= k0 + M) break;
    size_t n2 = N - (k0 + M) < M - 1 ? N - (k0 + M) : M - 1;
    double *f2 = f + k0 + M;
    const double *s2 = fs + k0 + M, *dr = d + (M - 2);
    for (size_t i = 0; i < n2; ++i) f2[i] += scale * s2[i] * dr[-(ptrdiff_t)i];
  }
}

/* out_i = sum_k g_k sin(pi k i / M) at fasteners i = 1..M-1 (out[0] = value at i = 0 = 0), g from
 * two scaled modal combinations: g_k = s1 (a1 x_k + b1 xd_k) for k < N1 plus s2 (a2 y_k + b2 yd_k) for k < N2. */
static void modal_to_fasteners(vtg_track *t, size_t N1, const double *fs1, const double *x, const double *xd,
                               double s1a, double s1b, size_t N2, const double *fs2, const double *y, const double *yd,
                               double s2a, double s2b, double *out)
{
  size_t M = t->M;
  double *g = t->fold;
  memset(g, 0, M * sizeof(double));
  fold_add(g, M, N1, fs1, s1a, x, s1b, xd);
  if (N2) fold_add(g, M, N2, fs2, s2a, y, s2b, yd);
  vtg__dst_apply(&t->dst, g, out + 1);
  out[0] = 0.0;
}

/* f_k += scale * fs_k * DST(F)[bin k], k = 1..N */
static void fasteners_to_modal(vtg_track *t, const double *F, size_t N, const double *fs, double scale, double *f)
{
  vtg__dst_apply(&t->dst, F + 1, t->dout);
  fold_gather(f, t->M, N, fs, scale, t->dout);
}

int vtg_track_forces(vtg_track *t, double time, const double *q, const double *qd, size_t n, double *f)
{
  const char *fn = "vtg_track_forces";
  int rc = vtg__track_check(t, q, n, fn);
  if (rc) return rc;
  if (!qd || !f) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'qd' or 'f' is NULL", fn);
  vtg__track_forces(t, q, qd, f, 1);
  return VTG_OK;
}

/* modal = 0 leaves out what a system's modal block applies itself (free-rail modal stiffness, slab
 * and mortar diagonal terms): only the fastener coupling is computed. f is overwritten, except with
 * modal = 2 (coupling only, added into f: the system component's hot path, no copy). */
void vtg__track_forces(vtg_track *t, const double *q, const double *qd, double *f, int modal)
{
  size_t M = t->M, Nz = t->Nz, Ny = t->Ny, Nt = t->Nt;
  double b2 = t->b_pad * t->b_pad, a = t->a_pad;
  for (int r = 0; r < 2; ++r) {
    size_t base = r * t->rail_size;
    const double *zq = q + base + t->o_zq, *zw = q + base + t->o_zw, *yq = q + base + t->o_yq, *yw = q + base + t->o_yw,
                 *tq = q + base + t->o_t;
    const double *zqd = qd + base + t->o_zq, *yqd = qd + base + t->o_yq, *tqd = qd + base + t->o_t;
    double *fzq = f + base + t->o_zq, *fzw = f + base + t->o_zw, *fyq = f + base + t->o_yq, *fyw = f + base + t->o_yw,
           *ft = f + base + t->o_t;
    /* eqs. 5-7: modal stiffness of the free rail */
    if (modal == 1 && t->rot) {
      for (size_t k = 0; k < Nz; ++k) {
        fzq[k] = -t->az[k] * zq[k] + t->cz[k] * zw[k];
        fzw[k] = -t->bz[k] * zw[k] + t->cz[k] * zq[k];
      }
      for (size_t k = 0; k < Ny; ++k) {
        fyq[k] = -t->ay[k] * yq[k] + t->cy[k] * yw[k];
        fyw[k] = -t->by[k] * yw[k] + t->cy[k] * yq[k];
      }
      for (size_t k = 0; k < Nt; ++k) ft[k] = -t->wt2[k] * tq[k];
    } else if (modal == 1) {
      for (size_t k = 0; k < Nz; ++k) fzq[k] = -t->az[k] * zq[k];
      for (size_t k = 0; k < Ny; ++k) fyq[k] = -t->ay[k] * yq[k];
      for (size_t k = 0; k < Nt; ++k) ft[k] = -t->wt2[k] * tq[k];
    } else if (modal == 0) {
      memset(f + base, 0, t->rail_size * sizeof(double));
    }
    /* pad deformation forces from the rail side at every fastener (k z + c zdot, ...) */
    modal_to_fasteners(t, Nz, t->fold_sz, zq, zqd, t->cZ * t->kfz, t->cZ * t->cfz, 0, NULL, NULL, NULL, 0, 0,
                       t->vz + r * M);
    modal_to_fasteners(t, Nt, t->fold_s, tq, tqd, t->cT * t->kfz * b2, t->cT * t->cfz * b2, 0, NULL, NULL, NULL, 0, 0,
                       t->vp + r * M);
    modal_to_fasteners(t, Ny, t->fold_sy, yq, yqd, t->cY * t->kfy, t->cY * t->cfy, Nt, t->fold_s, tq, tqd, a * t->cT * t->kfy,
                       a * t->cT * t->cfy, t->vy + r * M);
  }
  /* slabs: seat motions (dgemm over all slabs), pad forces, slab generalized forces */
  size_t ns = t->ns, nsl = t->nslab, np2 = 2 * t->nf, ss = t->slab_size;
  double rMs = 1.0 / sqrt(t->slab_mass), rJz = 1.0 / sqrt(t->slab_jz);
  for (size_t sl = 0; sl < nsl; ++sl) {
    size_t o = t->o_slab + sl * ss;
    if (modal == 1)
      for (size_t m = 0; m < ns; ++m) f[o + m] = -t->slab_w2[m] * q[o + m] - t->slab_c[m] * qd[o + m];
    else if (modal == 0)
      memset(f + o, 0, ns * sizeof(double));
  }
  vtg__slab_seat_motion(t, q, qd);
  for (size_t sl = 0; sl < nsl; ++sl) {
    size_t o = t->o_slab + sl * ss;
    const double *p = q + o, *pd = qd + o;
    double u = p[ns], ud = pd[ns], w = p[ns + 1], wd = pd[ns + 1], fu = 0, fw = 0;
    if (modal == 1) {
      fu = -t->lat_k * u - t->lat_c * ud;
      fw = -t->yaw_k * w - t->yaw_c * wd;
    }
    for (size_t j = 0; j < t->nf; ++j) {
      size_t i = sl * t->nf + j;
      double ys = u * rMs + t->seat_dx[j] * w * rJz, yds = ud * rMs + t->seat_dx[j] * wd * rJz;
      for (int r = 0; r < 2; ++r) {
        size_t pz = (2 * j + r) * nsl + sl, pt = (np2 + 2 * j + r) * nsl + sl;
        double zs = t->slab_y[pz], zds = t->slab_yd[pz], ts = t->slab_y[pt], tds = t->slab_yd[pt];
        double Fz = -(t->vz[r * M + i] - t->kfz * zs - t->cfz * zds);
        double Mb = -(t->vp[r * M + i] - t->kfz * b2 * ts - t->cfz * b2 * tds);
        double Fy = -(t->vy[r * M + i] - t->kfy * ys - t->cfy * yds);
        t->Fz[r * M + i] = Fz;
        t->Fy[r * M + i] = Fy;
        t->Mt[r * M + i] = Mb + a * Fy;
        /* reactions on the slab: -Fz at the seat, -Mb about x (works on dw/dy), -Fy laterally */
        t->slab_F[pz] = Fz;
        t->slab_F[pt] = Mb;
        fu -= Fy * rMs;
        fw -= Fy * t->seat_dx[j] * rJz;
      }
    }
    if (modal == 2) {
      f[o + ns] += fu;
      f[o + ns + 1] += fw;
    } else {
      f[o + ns] = fu;
      f[o + ns + 1] = fw;
    }
  }
  vtg__slab_seat_forces(t, f);
  for (int r = 0; r < 2; ++r) {
    size_t base = r * t->rail_size;
    fasteners_to_modal(t, t->Fz + r * M, Nz, t->fold_sz, t->cZ, f + base + t->o_zq);
    fasteners_to_modal(t, t->Mt + r * M, Nt, t->fold_s, t->cT, f + base + t->o_t);
    fasteners_to_modal(t, t->Fy + r * M, Ny, t->fold_sy, t->cY, f + base + t->o_yq);
  }
}

/* sin(k theta), k = 1..Nmax, and k cos(k theta), k = 1..max(Nz, Ny) (the slopes; torsion needs none), by
 * rotation, cached for a few x; with the shear branches dropped only the gamma-weighted tables carry the k cos
 * (the plain C is then unscaled, unused). */
VTG__CLONES static int point_table(vtg_track *t, double x, const double **sn, const double **cs)
{
  double xi = x - t->x0;
  if (!(xi > 0.0 && xi < t->L)) return 0;
  for (int c = 0; c < VTG__EVAL_CACHE; ++c)
    if (t->cache_ok[c] && t->cache_x[c] == x) {
      *sn = t->cache_s + c * t->Nmax;
      *cs = t->cache_c + c * t->Nmax;
      return 1;
    }
  int c = t->cache_next;
  t->cache_next = (c + 1) % VTG__EVAL_CACHE;
  double th = M_PI * xi / t->L;
  double *S = t->cache_s + c * t->Nmax, *C = t->cache_c + c * t->Nmax;
  const size_t NC = t->Nz > t->Ny ? t->Nz : t->Ny;
  /* sin/cos of k theta in blocks of 256: the block's first mode by the rotation of 256 theta from the block before
   * (exact libm values in the first block), its first 8 by the angle-addition step of theta (the base), the rest
   * the base rotated by 8 j theta, j = 1..31, whose cos/sin come from the step of 8 theta once per table (error
   * ~ (7 + j + 2 b) eps in block b, b < 8 for the 1194 torsion modes of the default case). Every value depends on
   * the base and one rotation only, so the loops vectorise without a chain through memory; six libm calls per
   * table (docs/performance.md). C holds k cos(k theta). */
  double s8 = sin(8 * th), c8 = cos(8 * th), s1 = sin(th), c1 = cos(th), Rc[32], Rs[32];
  const double s256 = sin(256 * th), c256 = cos(256 * th);
  Rc[0] = 1.0, Rs[0] = 0.0;
  for (int j = 1; j < 32; ++j) {
    Rc[j] = Rc[j - 1] * c8 - Rs[j - 1] * s8;
    Rs[j] = Rs[j - 1] * c8 + Rc[j - 1] * s8;
  }
  double b0s = s1, b0c = c1; /* sin, cos of (k0 + 1) theta */
  for (size_t k0 = 0; k0 < t->Nmax; k0 += 256) {
    size_t k1 = k0 + 256 < t->Nmax ? k0 + 256 : t->Nmax;
    double bs[8], bc[8];
    if (k0) {
      const double ns = b0s * c256 + b0c * s256, nc = b0c * c256 - b0s * s256;
      b0s = ns, b0c = nc;
    }
    bs[0] = b0s;
    bc[0] = b0c;
    for (int l = 1; l < 8; ++l) {
      bs[l] = bs[l - 1] * c1 + bc[l - 1] * s1;
      bc[l] = bc[l - 1] * c1 - bs[l - 1] * s1;
    }
    for (size_t j = 0; j < 32 && k0 + 8 * j < k1; ++j) {
      size_t k = k0 + 8 * j, nl = k1 - k < 8 ? k1 - k : 8;
      const double rc = Rc[j], rs = Rs[j];
      double *restrict Sk = S + k, *restrict Ck = C + k;
      if (nl == 8) {
        for (int l = 0; l < 8; ++l) Sk[l] = bs[l] * rc + bc[l] * rs;
        if (k < NC)
          for (int l = 0; l < 8; ++l) Ck[l] = bc[l] * rc - bs[l] * rs;
      } else {
        for (size_t l = 0; l < nl; ++l) Sk[l] = bs[l] * rc + bc[l] * rs;
        if (k < NC)
          for (size_t l = 0; l < nl; ++l) Ck[l] = bc[l] * rc - bs[l] * rs;
      }
    }
  }
  /* k + 1 from a table (exact doubles): no integer conversion or running sum, so the loops vectorise */
  const double *restrict kp = t->kplus;
  if (!t->rot) { /* deflection shares gamma: [Sz | Cz | Sy | Cy]; C itself is then not used (weighted()) */
    double *w = t->cache_w + c * 2 * (t->Nz + t->Ny);
    double *restrict Sz = w, *restrict Cz = w + t->Nz, *restrict Sy = w + 2 * t->Nz, *restrict Cy = Sy + t->Ny;
    const double *restrict gz = t->gz, *restrict gy = t->gy, *restrict Sr = S, *restrict Cr = C;
    for (size_t k = 0; k < t->Nz; ++k) Sz[k] = gz[k] * Sr[k], Cz[k] = gz[k] * (kp[k] * Cr[k]);
    for (size_t k = 0; k < t->Ny; ++k) Sy[k] = gy[k] * Sr[k], Cy[k] = gy[k] * (kp[k] * Cr[k]);
  } else {
    for (size_t k = 0; k < NC; ++k) C[k] *= kp[k];
  }
  t->cache_x[c] = x;
  t->cache_ok[c] = 1;
  *sn = S;
  *cs = C;
  return 1;
}

/* the tables of cache slot holding S: vertical (Sz, Cz) and lateral (Sy, Cy) weighted by gamma */
static void weighted(const vtg_track *t, const double *S, const double *C, const double **Sz, const double **Cz,
                     const double **Sy, const double **Cy)
{
  if (t->rot) {
    *Sz = *Sy = S;
    *Cz = *Cy = C;
    return;
  }
  size_t c = (size_t)(S - t->cache_s) / t->Nmax;
  const double *w = t->cache_w + c * 2 * (t->Nz + t->Ny);
  *Sz = w, *Cz = w + t->Nz, *Sy = w + 2 * t->Nz, *Cy = *Sy + t->Ny;
}

static int check_point(vtg_track *t, const double *q, size_t n, int rail, double x, const char *fn)
{
  int rc = vtg__track_check(t, q, n, fn);
  if (rc) return rc;
  if (rail != 0 && rail != 1) return vtg__fail(t->ctx, VTG_E_RANGE, "%s: rail %d (0 left, 1 right)", fn, rail);
  if (!isfinite(x)) return vtg__fail(t->ctx, VTG_E_NONFINITE, "%s: x is not finite (%g)", fn, x);
  return VTG_OK;
}

/* The rail state at x of nr rails (rail_off: their first coordinate), eqs. 5-7: deflection, slope and
 * velocity sums over the modes in one pass per direction (point_sums.c); out has VTG_TRACK_EVAL_COUNT
 * entries per rail. x outside the window: zeros. */
static void rails_eval(vtg_track *t, const double *q, const double *qd, const size_t *rail_off, int nr, double x,
                       double *out)
{
  for (int i = 0; i < nr * VTG_TRACK_EVAL_COUNT; ++i) out[i] = 0.0;
  const double *S, *C;
  if (!point_table(t, x, &S, &C)) return;
  const double kw = M_PI / t->L;
  const double *Sz, *Cz, *Sy, *Cy;
  weighted(t, S, C, &Sz, &Cz, &Sy, &Cy);
  size_t oz[2], oy[2], ot[2];
  for (int i = 0; i < nr; ++i) oz[i] = rail_off[i] + t->o_zq, oy[i] = rail_off[i] + t->o_yq, ot[i] = rail_off[i] + t->o_t;
  double z[6], y[6], ph[6];
  vtg__point_sums3(t->Nz, Sz, Cz, q, qd, oz, nr, z);
  vtg__point_sums3(t->Ny, Sy, Cy, q, qd, oy, nr, y);
  vtg__point_sums3(t->Nt, S, NULL, q, qd, ot, nr, ph);
  for (int i = 0; i < nr; ++i) {
    double *o = out + i * VTG_TRACK_EVAL_COUNT;
    o[VTG_TRACK_EVAL_Z] = t->cZ * z[3 * i];
    o[VTG_TRACK_EVAL_DZDX] = t->cZ * kw * z[3 * i + 1];
    o[VTG_TRACK_EVAL_ZDOT] = t->cZ * z[3 * i + 2];
    o[VTG_TRACK_EVAL_Y] = t->cY * y[3 * i];
    o[VTG_TRACK_EVAL_DYDX] = t->cY * kw * y[3 * i + 1];
    o[VTG_TRACK_EVAL_YDOT] = t->cY * y[3 * i + 2];
    o[VTG_TRACK_EVAL_PHI] = t->cT * ph[3 * i];
    o[VTG_TRACK_EVAL_PHIDOT] = t->cT * ph[3 * i + 2];
  }
}

int vtg_track_rail_eval(vtg_track *t, const double *q, const double *qd, size_t n, int rail, double x, double *out)
{
  const char *fn = "vtg_track_rail_eval";
  int rc = check_point(t, q, n, rail, x, fn);
  if (rc) return rc;
  if (!qd || !out) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'qd' or 'out' is NULL", fn);
  const size_t off = (size_t)rail * t->rail_size;
  rails_eval(t, q, qd, &off, 1, x, out);
  return VTG_OK;
}

int vtg__track_rails_eval(vtg_track *t, const double *q, const double *qd, size_t n, double x, double *out)
{
  const char *fn = "vtg__track_rails_eval";
  int rc = check_point(t, q, n, 0, x, fn);
  if (rc) return rc;
  if (!qd || !out) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'qd' or 'out' is NULL", fn);
  const size_t off[2] = {0, t->rail_size};
  rails_eval(t, q, qd, off, 2, x, out);
  return VTG_OK;
}

/* Per direction one sum over the modes of both rails at x, scaled by the direction's constant: with im == NULL
 * the rates S.v (v the modal rates), else the unit-load mobility S.(c S im) (vtg__point_mobility2).
 * out[3 s + 0..2]: lateral, vertical, roll of rail s; zeros outside the window. */
static int rails_rate_sums(vtg_track *t, const double *v, const double *im, size_t n, double x, double out[6],
                           const char *fn)
{
  int rc = check_point(t, im ? im : v, n, 0, x, fn);
  if (rc) return rc;
  if (!out) return vtg__fail(t->ctx, VTG_E_INVALID_ARG, "%s: 'out' is NULL", fn);
  for (int i = 0; i < 6; ++i) out[i] = 0.0;
  const double *S, *C;
  if (!point_table(t, x, &S, &C)) return VTG_OK;
  const double *Sz, *Cz, *Sy, *Cy;
  weighted(t, S, C, &Sz, &Cz, &Sy, &Cy);
  const size_t oz[2] = {t->o_zq, t->rail_size + t->o_zq}, oy[2] = {t->o_yq, t->rail_size + t->o_yq},
               ot[2] = {t->o_t, t->rail_size + t->o_t};
  double z[2], y[2], ph[2];
  if (im) {
    vtg__point_mobility2(t->Nz, Sz, t->cZ, im, oz, z);
    vtg__point_mobility2(t->Ny, Sy, t->cY, im, oy, y);
    vtg__point_mobility2(t->Nt, S, t->cT, im, ot, ph);
  } else {
    vtg__point_rates2(t->Nz, Sz, v, oz, z);
    vtg__point_rates2(t->Ny, Sy, v, oy, y);
    vtg__point_rates2(t->Nt, S, v, ot, ph);
  }
  for (int i = 0; i < 2; ++i) {
    out[3 * i] = t->cY * y[i];
    out[3 * i + 1] = t->cZ * z[i];
    out[3 * i + 2] = t->cT * ph[i];
  }
  return VTG_OK;
}

/* The rates alone of both rails at x: the VTG_TRACK_EVAL_YDOT, _ZDOT, _PHIDOT entries of vtg__track_rails_eval,
 * bit-identical, one sum per direction instead of three (the implicit creep update needs the rails' accelerations
 * only, docs/timestep.md §8) */
int vtg__track_rails_rate(vtg_track *t, const double *qd, size_t n, double x, double out[6])
{
  return rails_rate_sums(t, qd, NULL, n, x, out, "vtg__track_rails_rate");
}

int vtg__track_rails_mobility(vtg_track *t, const double *im, size_t n, double x, double out[6])
{
  return rails_rate_sums(t, NULL, im, n, x, out, "vtg__track_rails_mobility");
}

/* point loads (fy, fz, mx) at x on nr rails: f_k += F phi_k(x) (the generalized forces of eqs. 5-7) */
static void rails_load(vtg_track *t, const size_t *rail_off, int nr, double x, const double *fy, const double *fz,
                       const double *mx, double *f)
{
  const double *S, *C;
  if (!point_table(t, x, &S, &C)) return;
  const double *Sz, *Cz, *Sy, *Cy;
  weighted(t, S, C, &Sz, &Cz, &Sy, &Cy);
  double az[2], ay[2], at[2];
  size_t oz[2], oy[2], ot[2];
  for (int i = 0; i < nr; ++i) {
    az[i] = t->cZ * fz[i], ay[i] = t->cY * fy[i], at[i] = t->cT * mx[i];
    oz[i] = rail_off[i] + t->o_zq, oy[i] = rail_off[i] + t->o_yq, ot[i] = rail_off[i] + t->o_t;
  }
  vtg__point_scatter(t->Nz, Sz, az, oz, nr, f);
  vtg__point_scatter(t->Ny, Sy, ay, oy, nr, f);
  vtg__point_scatter(t->Nt, S, at, ot, nr, f);
}

static int check_load(vtg_track *t, double fy, double fz, double mx, const char *fn)
{
  if (!isfinite(fy) || !isfinite(fz) || !isfinite(mx))
    return vtg__fail(t->ctx, VTG_E_NONFINITE, "%s: load (fy %g, fz %g, mx %g) not finite", fn, fy, fz, mx);
  return VTG_OK;
}

int vtg_track_point_load(vtg_track *t, int rail, double x, double fy, double fz, double mx, double *f, size_t n)
{
  const char *fn = "vtg_track_point_load";
  int rc = check_point(t, f, n, rail, x, fn);
  if (!rc) rc = check_load(t, fy, fz, mx, fn);
  if (rc) return rc;
  const size_t off = (size_t)rail * t->rail_size;
  rails_load(t, &off, 1, x, &fy, &fz, &mx, f);
  return VTG_OK;
}

int vtg__track_rails_load(vtg_track *t, double x, const double fy[2], const double fz[2], const double mx[2], double *f,
                          size_t n)
{
  const char *fn = "vtg__track_rails_load";
  int rc = check_point(t, f, n, 0, x, fn);
  for (int i = 0; !rc && i < 2; ++i) rc = check_load(t, fy[i], fz[i], mx[i], fn);
  if (rc) return rc;
  const size_t off[2] = {0, t->rail_size};
  rails_load(t, off, 2, x, fy, fz, mx, f);
  return VTG_OK;
}

/* Quasi-static flexibility of the rail modes above the kept ones at a point, sin^2 averaged to 1/2
 * (mode acceleration / residual flexibility). For the Timoshenko block h_k(0) = b/(ab - c^2) =
 * m/(EI kw^4) + m/(kGA kw^2) exactly, so the tail is (1/L) [(L/pi)^4/EI Z4(N) + (L/pi)^2/kGA Z2(N)],
 * Z_p(N) = sum_{k > N} k^-p = zeta(p) - sum_{k <= N} k^-p; torsion (L/pi^2)/GK Z2(N). Pads are
 * negligible against these modes (a_k >> k_pad/(m d)). */
int vtg_track_residual_flexibility(const vtg_track *t, int direction, double *value)
{
  const char *fn = "vtg_track_residual_flexibility";
  if (!t || !value) return vtg__fail(t ? t->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  if (direction < 0 || direction > 2)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: direction %d (0 vertical, 1 lateral, 2 torsion)", fn, direction);
  size_t N = direction == 0 ? t->Nz : direction == 1 ? t->Ny : t->Nt;
  double z2 = M_PI * M_PI / 6.0, z4 = pow(M_PI, 4) / 90.0;
  for (size_t k = N; k >= 1; --k) { /* small terms first */
    double kk = (double)k * (double)k;
    z2 -= 1.0 / kk;
    z4 -= 1.0 / (kk * kk);
  }
  const vtg__rail_section *s = &t->rs;
  double Lp = t->L / M_PI;
  if (direction == 2) {
    *value = Lp * Lp / t->L / s->GK * z2;
  } else {
    double EI = s->E * (direction == 0 ? s->Iy : s->Iz), kGA = (direction == 0 ? s->kappa_z : s->kappa_y) * s->G * s->A;
    *value = (pow(Lp, 4) / EI * z4 + Lp * Lp / kGA * z2) / t->L;
    if (!t->rot) { /* the kept modes' shear-branch share: h_full - gamma^2 / omega_lower^2 */
      double rhoI = s->rho * (direction == 0 ? s->Iy : s->Iz);
      const double *w2 = direction == 0 ? t->az : t->ay, *g = direction == 0 ? t->gz : t->gy;
      for (size_t k = 0; k < N; ++k) {
        double a, b, c;
        vtg__timoshenko_block(s->m, rhoI, EI, kGA, (k + 1) * M_PI / t->L, &a, &b, &c);
        *value += (b / (a * b - c * c) - g[k] * g[k] / w2[k]) / (s->m * t->L);
      }
    }
  }
  return VTG_OK;
}
