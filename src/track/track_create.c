/* Building the slab track (docs/track.md): the track.* keys read into a spec, then the layout, the rail modes
 * (eqs. 5-7 of Wang et al.), the slab modes and the workspaces of the per-step calls. */
#include <math.h>
#include <string.h>
#include "core/internal.h"
#include "params/param_def.h"
#include "track/track_internal.h"
#include "track/slab.h"

/* the track.* keys of one track */
typedef struct {
  vtg__rail_section rs;
  int rot;
  double a_pad, b_pad, h_head, seat_y, cut, mz, my, mt;
  double d, kfz, cfz, kfy, cfy;
  vtg__slab_spec sp;
  double nf, bx, byy, scut, cmz, kmy, cmy, nslab, shift, x0;
} track_spec;

static int get(const vtg_params *p, const char *key, double *v, int *rc)
{
  if (*rc) return *rc;
  *rc = vtg__param_get(p, key, v);
  return *rc;
}

static int read_section(vtg_context *ctx, const vtg_params *params, vtg__rail_section *s, const char *fn)
{
  const char *prof = vtg__param_text(params, "track.rail_profile");
  if (!prof) return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: key 'track.rail_profile' missing", fn);
  if (strcmp(prof, "custom") != 0) {
    if (vtg__rail_profile(prof, s) != 0) return vtg__fail(ctx, VTG_E_RANGE, "%s: track.rail_profile '%s' unknown", fn, prof);
    return VTG_OK;
  }
  int rc = VTG_OK;
  get(params, "track.rail.mass", &s->m, &rc);
  get(params, "track.rail.youngs_modulus", &s->E, &rc);
  get(params, "track.rail.shear_modulus", &s->G, &rc);
  get(params, "track.rail.density", &s->rho, &rc);
  get(params, "track.rail.area", &s->A, &rc);
  get(params, "track.rail.iy", &s->Iy, &rc);
  get(params, "track.rail.iz", &s->Iz, &rc);
  get(params, "track.rail.i0", &s->I0, &rc);
  get(params, "track.rail.torsional_stiffness", &s->GK, &rc);
  get(params, "track.rail.shear_coef_vertical", &s->kappa_z, &rc);
  get(params, "track.rail.shear_coef_lateral", &s->kappa_y, &rc);
  return rc;
}

static int read_spec(vtg_context *ctx, const vtg_params *params, track_spec *ts, const char *fn)
{
  int rc = read_section(ctx, params, &ts->rs, fn);
  if (rc) return rc;
  const char *sb = vtg__param_text(params, "track.rail.shear_branch");
  ts->rot = !(sb && strcmp(sb, "dropped") == 0);
  vtg__slab_spec *sp = &ts->sp;
  get(params, "track.rail.pad_to_shear_centre", &ts->a_pad, &rc);
  get(params, "track.rail.pad_half_width", &ts->b_pad, &rc);
  get(params, "track.rail.head_to_shear_centre", &ts->h_head, &rc);
  get(params, "track.rail.seat_y", &ts->seat_y, &rc);
  get(params, "track.rail.cutoff_Hz", &ts->cut, &rc);
  get(params, "track.rail.modes_vertical", &ts->mz, &rc);
  get(params, "track.rail.modes_lateral", &ts->my, &rc);
  get(params, "track.rail.modes_torsion", &ts->mt, &rc);
  get(params, "track.fastener.spacing", &ts->d, &rc);
  get(params, "track.fastener.stiffness_vertical", &ts->kfz, &rc);
  get(params, "track.fastener.damping_vertical", &ts->cfz, &rc);
  get(params, "track.fastener.stiffness_lateral", &ts->kfy, &rc);
  get(params, "track.fastener.damping_lateral", &ts->cfy, &rc);
  get(params, "track.slab.length", &sp->len, &rc);
  get(params, "track.slab.width", &sp->wid, &rc);
  get(params, "track.slab.thickness", &sp->h, &rc);
  get(params, "track.slab.density", &sp->rho, &rc);
  get(params, "track.slab.youngs_modulus", &sp->E, &rc);
  get(params, "track.slab.poisson", &sp->nu, &rc);
  get(params, "track.slab.fasteners", &ts->nf, &rc);
  get(params, "track.slab.basis_x", &ts->bx, &rc);
  get(params, "track.slab.basis_y", &ts->byy, &rc);
  get(params, "track.slab.cutoff_Hz", &ts->scut, &rc);
  get(params, "track.mortar.stiffness_vertical", &sp->k_mortar, &rc);
  get(params, "track.mortar.damping_vertical", &ts->cmz, &rc);
  get(params, "track.mortar.stiffness_lateral", &ts->kmy, &rc);
  get(params, "track.mortar.damping_lateral", &ts->cmy, &rc);
  get(params, "track.window_slabs", &ts->nslab, &rc);
  get(params, "track.window_shift_slabs", &ts->shift, &rc);
  get(params, "track.window_start", &ts->x0, &rc);
  sp->basis_x = (size_t)ts->bx;
  sp->basis_y = (size_t)ts->byy;
  sp->cutoff_Hz = ts->scut;
  return rc;
}

/* window, fasteners and pads, with the checks of the slab geometry */
static int build_layout(vtg_track *t, const track_spec *ts, const char *fn)
{
  const vtg__slab_spec *sp = &ts->sp;
  t->rs = ts->rs;
  t->rot = ts->rot;
  t->a_pad = ts->a_pad, t->b_pad = ts->b_pad, t->h_head = ts->h_head, t->seat_y = ts->seat_y;
  t->d = ts->d, t->kfz = ts->kfz, t->cfz = ts->cfz, t->kfy = ts->kfy, t->cfy = ts->cfy;
  t->x0 = ts->x0;
  t->nf = (size_t)ts->nf;
  t->nslab = (size_t)ts->nslab;
  t->shift_slabs = (size_t)ts->shift;
  t->pitch = t->nf * t->d;
  t->M = t->nf * t->nslab;
  t->L = t->M * t->d;
  if (t->pitch < sp->len)
    return vtg__fail(t->ctx, VTG_E_RANGE,
                     "%s: slab pitch track.slab.fasteners x track.fastener.spacing = %g m is shorter than "
                     "track.slab.length = %g m",
                     fn, t->pitch, sp->len);
  if ((t->nf - 1) * t->d >= sp->len)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: %zu fasteners at %g m do not fit on a %g m slab", fn, t->nf, t->d, sp->len);
  if (t->seat_y >= 0.5 * sp->wid)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: track.rail.seat_y = %g m lies outside the %g m wide slab", fn, t->seat_y,
                     sp->wid);
  if (t->shift_slabs >= t->nslab)
    return vtg__fail(t->ctx, VTG_E_RANGE, "%s: track.window_shift_slabs = %zu must be below track.window_slabs = %zu", fn,
                     t->shift_slabs, t->nslab);
  return VTG_OK;
}

/* Modes with lower branch <= cutoff (the branches grow with k). */
static size_t modes_below(double m, double rhoI, double EI, double kGA, double L, double wc, size_t cap)
{
  size_t k = 0;
  for (;;) {
    double a, b, c, lo, hi;
    vtg__timoshenko_block(m, rhoI, EI, kGA, (k + 1) * M_PI / L, &a, &b, &c);
    vtg__timoshenko_branches(a, b, c, &lo, &hi);
    if (lo > wc || k >= cap) break;
    ++k;
  }
  return k;
}

/* One bending direction's modes (eqs. 5-6): the 2x2 blocks, or with the shear branches dropped the lower-branch
 * eigenvector (cos a, sin a) of [[a, -c], [-c, b]] with its deflection share g = |cos a|. Returns the fastest
 * frequency (rad/s). */
static double bending_modes(const vtg_track *t, size_t N, double rhoI, double EI, double kGA, double *A, double *B,
                            double *C, double *g)
{
  double wmax = 0;
  for (size_t k = 0; k < N; ++k) {
    double lo, hi;
    g[k] = 1.0;
    vtg__timoshenko_block(t->rs.m, rhoI, EI, kGA, (k + 1) * M_PI / t->L, &A[k], &B[k], &C[k]);
    vtg__timoshenko_branches(A[k], B[k], C[k], &lo, &hi);
    if (!t->rot) {
      double l2 = lo * lo, vq = C[k], vw = A[k] - l2, nv = hypot(vq, vw);
      g[k] = nv > 0 ? fabs(vq) / nv : 1.0;
      A[k] = l2;
      C[k] = 0.0;
      hi = lo;
    }
    if (hi > wmax) wmax = hi;
  }
  return wmax;
}

static int build_rails(vtg_track *t, const track_spec *ts, double *wmax)
{
  vtg_context *ctx = t->ctx;
  const vtg__rail_section *s = &t->rs;
  double wc = 2.0 * M_PI * ts->cut, rIy = s->rho * s->Iy, rIz = s->rho * s->Iz;
  double EIy = s->E * s->Iy, EIz = s->E * s->Iz, kGAz = s->kappa_z * s->G * s->A, kGAy = s->kappa_y * s->G * s->A;
  size_t cap = 20000;
  t->Nz = ts->mz > 0 ? (size_t)ts->mz : modes_below(s->m, rIy, EIy, kGAz, t->L, wc, cap);
  t->Ny = ts->my > 0 ? (size_t)ts->my : modes_below(s->m, rIz, EIz, kGAy, t->L, wc, cap);
  if (ts->mt > 0)
    t->Nt = (size_t)ts->mt;
  else
    t->Nt = (size_t)floor(wc * t->L / (M_PI * sqrt(s->GK / (s->rho * s->I0))));
  if (t->Nz < 1) t->Nz = 1;
  if (t->Ny < 1) t->Ny = 1;
  if (t->Nt < 1) t->Nt = 1;
  t->Nmax = t->Nz > t->Ny ? t->Nz : t->Ny;
  if (t->Nt > t->Nmax) t->Nmax = t->Nt;
  t->Nzw = t->rot ? t->Nz : 0;
  t->Nyw = t->rot ? t->Ny : 0;
  t->o_zq = 0, t->o_zw = t->Nz, t->o_yq = t->Nz + t->Nzw, t->o_yw = t->o_yq + t->Ny, t->o_t = t->o_yw + t->Nyw;
  t->rail_size = t->o_t + t->Nt;
  t->az = vtg__calloc(ctx, t->Nz, sizeof(double));
  t->bz = vtg__calloc(ctx, t->Nz, sizeof(double));
  t->cz = vtg__calloc(ctx, t->Nz, sizeof(double));
  t->ay = vtg__calloc(ctx, t->Ny, sizeof(double));
  t->by = vtg__calloc(ctx, t->Ny, sizeof(double));
  t->cy = vtg__calloc(ctx, t->Ny, sizeof(double));
  t->wt2 = vtg__calloc(ctx, t->Nt, sizeof(double));
  t->gz = vtg__calloc(ctx, t->Nz, sizeof(double));
  t->gy = vtg__calloc(ctx, t->Ny, sizeof(double));
  if (!t->az || !t->bz || !t->cz || !t->ay || !t->by || !t->cy || !t->wt2 || !t->gz || !t->gy) return VTG_E_NOMEM;
  double wz = bending_modes(t, t->Nz, rIy, EIy, kGAz, t->az, t->bz, t->cz, t->gz);
  double wy = bending_modes(t, t->Ny, rIz, EIz, kGAy, t->ay, t->by, t->cy, t->gy);
  *wmax = wz > wy ? wz : wy;
  /* eq. 7 with the wavenumber squared (the paper prints k pi / l unsquared: a typo, the torsion
   * wave equation GK phi'' = rho I0 phidd gives (k pi / l)^2). */
  for (size_t k = 0; k < t->Nt; ++k) {
    double kw = (k + 1) * M_PI / t->L;
    t->wt2[k] = s->GK / (s->rho * s->I0) * kw * kw;
    if (sqrt(t->wt2[k]) > *wmax) *wmax = sqrt(t->wt2[k]);
  }
  t->cZ = t->cY = sqrt(2.0 / (s->m * t->L));
  t->cT = sqrt(2.0 / (s->rho * s->I0 * t->L));
  t->cWz = sqrt(2.0 / (s->rho * s->Iy * t->L));
  t->cWy = sqrt(2.0 / (s->rho * s->Iz * t->L));
  return VTG_OK;
}

/* slab plate modes at the rail seats (slab.c, slab_coupling.c), mortar terms and the DOF layout */
static int build_slabs(vtg_track *t, const track_spec *ts, double *wmax)
{
  vtg_context *ctx = t->ctx;
  const vtg__slab_spec *sp = &ts->sp;
  size_t npts = 2 * t->nf;
  double px[80], py[80];
  t->seat_dx = vtg__calloc(ctx, t->nf, sizeof(double));
  if (!t->seat_dx) return VTG_E_NOMEM;
  for (size_t j = 0; j < t->nf; ++j) {
    t->seat_dx[j] = (j - 0.5 * (t->nf - 1)) * t->d;
    for (int r = 0; r < 2; ++r) {
      px[2 * j + r] = 0.5 * sp->len + t->seat_dx[j];
      py[2 * j + r] = 0.5 * sp->wid + (r == 0 ? t->seat_y : -t->seat_y);
    }
  }
  vtg__slab_result sr;
  int rc = vtg__slab_modes(ctx, sp, npts, px, py, &sr);
  if (!rc) rc = vtg__slab_seats_init(t, &sr);
  if (rc) return rc;
  t->slab_len = sp->len, t->slab_wid = sp->wid, t->slab_rho_h = sp->rho * sp->h;
  t->slab_mass = t->slab_rho_h * sp->len * sp->wid;
  t->slab_jz = t->slab_mass * (sp->len * sp->len + sp->wid * sp->wid) / 12.0;
  t->slab_c = vtg__calloc(ctx, t->ns, sizeof(double));
  if (!t->slab_c) return VTG_E_NOMEM;
  for (size_t m = 0; m < t->ns; ++m) {
    t->slab_c[m] = ts->cmz / t->slab_rho_h;
    if (sqrt(t->slab_w2[m]) > *wmax) *wmax = sqrt(t->slab_w2[m]);
  }
  double area = sp->len * sp->wid;
  t->lat_k = ts->kmy * area / t->slab_mass;
  t->lat_c = ts->cmy * area / t->slab_mass;
  t->yaw_k = ts->kmy * sp->wid * pow(sp->len, 3) / 12.0 / t->slab_jz;
  t->yaw_c = ts->cmy * sp->wid * pow(sp->len, 3) / 12.0 / t->slab_jz;
  t->slab_size = t->ns + 2;
  t->o_slab = 2 * t->rail_size;
  t->n = t->o_slab + t->nslab * t->slab_size;
  return VTG_OK;
}

/* ---- discrete sine transform with mode folding (docs/track.md, "Speed") ----
 * sin(pi k i / M) for k > M equals +-sin(pi r i / M), r = k mod 2M folded into 1..M-1. */
static inline int fold_index(size_t k, size_t M, double *sign)
{
  size_t r = k % (2 * M);
  if (r == 0 || r == M) return -1;
  if (r < M) {
    *sign = 1.0;
    return (int)r - 1;
  }
  *sign = -1.0;
  return (int)(2 * M - r) - 1;
}

/* the DST, fastener and seat buffers, the point-table cache, the folding signs and the window-shift tables */
static int build_workspaces(vtg_track *t)
{
  vtg_context *ctx = t->ctx;
  int rc = vtg__dst_init(ctx, &t->dst, t->M);
  if (rc) return rc;
  size_t M = t->M, ns4 = 4 * t->nf;
  t->fold = vtg__calloc(ctx, M, sizeof(double));
  t->dout = vtg__calloc(ctx, M, sizeof(double));
  t->vz = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->vp = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->vy = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->Fz = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->Mt = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->Fy = vtg__calloc(ctx, 2 * M, sizeof(double));
  t->zero = vtg__calloc(ctx, t->n, sizeof(double));
  t->shift_tmp = vtg__calloc(ctx, 4 * t->Nmax, sizeof(double));
  t->shift_sin = vtg__calloc(ctx, t->Nmax + 1, sizeof(double));
  t->shift_alt = vtg__calloc(ctx, t->Nmax + 1, sizeof(double));
  t->shift_rm = vtg__calloc(ctx, 2 * t->Nmax + 1, sizeof(double));
  t->shift_rp = vtg__calloc(ctx, 2 * t->Nmax + 1, sizeof(double));
  t->cache_s = vtg__calloc(ctx, VTG__EVAL_CACHE * t->Nmax, sizeof(double));
  t->cache_c = vtg__calloc(ctx, VTG__EVAL_CACHE * t->Nmax, sizeof(double));
  /* seat motions and forces of every slab, [4 nf][nslab] (slab_coupling.c) */
  t->slab_y = vtg__calloc(ctx, ns4 * t->nslab, sizeof(double));
  t->slab_yd = vtg__calloc(ctx, ns4 * t->nslab, sizeof(double));
  t->slab_F = vtg__calloc(ctx, ns4 * t->nslab, sizeof(double));
  /* sign of mode k+1 on its DST bin (sin(pi k i/M) folds onto 1..M-1; the bins: fold_add); 0 when it vanishes,
   * and the same times the deflection share gamma of each mode (1 with rotary inertia) */
  t->fold_s = vtg__calloc(ctx, t->Nmax, sizeof(double));
  t->kplus = vtg__calloc(ctx, t->Nmax, sizeof(double));
  t->fold_sz = vtg__calloc(ctx, t->Nz, sizeof(double));
  t->fold_sy = vtg__calloc(ctx, t->Ny, sizeof(double));
  t->cache_w = t->rot ? NULL : vtg__calloc(ctx, VTG__EVAL_CACHE * 2 * (t->Nz + t->Ny), sizeof(double));
  if (!t->fold || !t->dout || !t->vz || !t->vp || !t->vy || !t->Fz || !t->Mt || !t->Fy || !t->zero || !t->shift_tmp ||
      !t->shift_sin || !t->shift_alt || !t->shift_rm || !t->shift_rp || !t->cache_s || !t->cache_c || !t->slab_y ||
      !t->slab_yd || !t->slab_F || !t->fold_s || !t->kplus || !t->fold_sz || !t->fold_sy || (!t->rot && !t->cache_w))
    return VTG_E_NOMEM;
  for (size_t k = 1; k <= t->Nmax; ++k) {
    double sg = 0.0;
    int r = fold_index(k, M, &sg);
    t->fold_s[k - 1] = r >= 0 ? sg : 0.0;
    t->kplus[k - 1] = (double)k;
  }
  for (size_t k = 0; k < t->Nz; ++k) t->fold_sz[k] = t->fold_s[k] * t->gz[k];
  for (size_t k = 0; k < t->Ny; ++k) t->fold_sy[k] = t->fold_s[k] * t->gy[k];
  double sigma = M_PI * (double)t->shift_slabs / (double)t->nslab;
  for (size_t k = 0; k <= t->Nmax; ++k) t->shift_sin[k] = sin(k * sigma);
  /* the reciprocals of the projection's kernels 1 / ((j - k) pi) and 1 / ((j + k) pi) (window.c, project) */
  for (size_t k = 0; k <= t->Nmax; ++k) t->shift_alt[k] = (k & 1) ? -1.0 : 1.0;
  for (size_t m = 0; m <= 2 * t->Nmax; ++m) {
    const double d = (double)t->Nmax - (double)m;
    t->shift_rm[m] = m == t->Nmax ? 0.0 : 1.0 / (d * M_PI);
    t->shift_rp[m] = m == 0 ? 0.0 : 1.0 / ((double)m * M_PI);
  }
  return VTG_OK;
}

void vtg_track_destroy(vtg_track *t)
{
  if (!t) return;
  vtg__free(t->az), vtg__free(t->bz), vtg__free(t->cz);
  vtg__free(t->ay), vtg__free(t->by), vtg__free(t->cy), vtg__free(t->wt2);
  vtg__free(t->slab_w2), vtg__free(t->slab_c), vtg__free(t->seat_w), vtg__free(t->seat_t), vtg__free(t->seat_dx);
  vtg__dst_free(&t->dst);
  vtg__free(t->fold), vtg__free(t->dout);
  vtg__free(t->vz), vtg__free(t->vp), vtg__free(t->vy), vtg__free(t->Fz), vtg__free(t->Mt), vtg__free(t->Fy);
  vtg__free(t->zero), vtg__free(t->shift_tmp), vtg__free(t->shift_sin);
  vtg__free(t->shift_alt), vtg__free(t->shift_rm), vtg__free(t->shift_rp);
  vtg__free(t->cache_s), vtg__free(t->cache_c);
  vtg__free(t->sys_f), vtg__free(t->sys_q), vtg__free(t->sys_qd);
  vtg__free(t->fold_s), vtg__free(t->kplus), vtg__free(t->fold_sz), vtg__free(t->fold_sy);
  vtg__free(t->gz), vtg__free(t->gy), vtg__free(t->cache_w);
  vtg__free(t->seat_a), vtg__free(t->seat_at), vtg__free(t->slab_y), vtg__free(t->slab_yd),
      vtg__free(t->slab_F);
  vtg__free(t);
}

int vtg_track_create(vtg_context *ctx, const vtg_params *params, vtg_track **out)
{
  const char *fn = "vtg_track_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, out, fn, "out");
  if (!rc) rc = vtg__check_ptr(ctx, params, fn, "params");
  if (rc) return rc;
  vtg__gsl_quiet();
  track_spec ts;
  memset(&ts, 0, sizeof ts);
  if ((rc = read_spec(ctx, params, &ts, fn))) return rc;
  vtg_track *t = vtg__calloc(ctx, 1, sizeof *t);
  if (!t) return VTG_E_NOMEM;
  t->ctx = ctx;
  double w_rail = 0, w_slab = 0;
  rc = build_layout(t, &ts, fn);
  if (!rc) rc = build_rails(t, &ts, &w_rail);
  if (!rc) rc = build_slabs(t, &ts, &w_slab);
  if (!rc) rc = build_workspaces(t);
  if (rc) {
    vtg_track_destroy(t);
    return rc;
  }
  /* pads stiffen the modes: add the smeared pad stiffness to the estimate of the fastest mode */
  const vtg__rail_section *s = &t->rs;
  double wmax = w_rail > w_slab ? w_rail : w_slab;
  double pad_w2 = (t->kfz + t->kfy) * t->M / (s->m * t->L) +
                  (t->kfz * t->b_pad * t->b_pad + t->kfy * t->a_pad * t->a_pad) * t->M / (s->rho * s->I0 * t->L);
  t->max_freq_Hz = sqrt(wmax * wmax + pad_w2) / (2.0 * M_PI);
  *out = t;
  return VTG_OK;
}
