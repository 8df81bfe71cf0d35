/* Wheel and rail profiles: analytic S1002 wheel (S12), 60E1 and CHN60 rail heads
 * built from tangent arcs R300/R80/R13 and a 1:20 flank (construction of GENSYS 'create_UIC60',
 * gensys.se/doc_html/kpf/create_UIC60.html), and profiles read from two-column files. Every profile
 * is fitted by a least-squares cubic B-spline (GSL gsl_bspline) and resampled on a uniform grid. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_bspline.h>
#include <gsl/gsl_errno.h>
#include "core/internal.h"
#include "core/numerics.h"
#include "params/param_def.h"
#include "contact/contact_internal.h"

/* Profiles are trimmed at both ends where the raw slope |dz/dy| exceeds this (78.7 deg): contact
 * never occurs there and a z(y) spline cannot follow near-vertical flanks. */
#define VTG_PROFILE_MAX_SLOPE 5.0
/* widest profile accepted, m: wheel profiles are about 140 mm wide, rail heads about 75 mm; a wider one is a unit
 * mistake, and its fit and grid would grow with the width (a point at y = -350 m took minutes) */
#define VTG_PROFILE_MAX_WIDTH 0.5

int vtg__contact_param(vtg_context *ctx, const vtg_params *params, const char *key, double *out)
{
  if (params) return vtg__param_get(params, key, out);
  size_t i;
  if (vtg_param_find(key, &i) != VTG_OK)
    return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "contact: unknown parameter key '%s'", key);
  *out = vtg_param_default(i);
  return VTG_OK;
}

const char *vtg__contact_param_text(vtg_context *ctx, const vtg_params *params, const char *key)
{
  if (params) return vtg__param_text(params, key);
  size_t i;
  if (vtg_param_find(key, &i) != VTG_OK) {
    vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "contact: unknown parameter key '%s'", key);
    return NULL;
  }
  return vtg_param_default_text(i);
}

void vtg_profile_destroy(vtg_profile *p)
{
  if (!p) return;
  vtg__free(p->z);
  vtg__free(p->dz);
  vtg__free(p->d2z);
  vtg__free(p->yraw);
  vtg__free(p->zraw);
  vtg__free(p);
}

int vtg_profile_kind(const vtg_profile *p) { return p ? p->kind : -1; }

int vtg_profile_range(const vtg_profile *p, double *y_min, double *y_max)
{
  if (!p || !y_min || !y_max) return vtg__fail(p ? p->ctx : NULL, VTG_E_INVALID_ARG, "vtg_profile_range: NULL argument");
  *y_min = p->y0;
  *y_max = p->y0 + (double)(p->n - 1) * p->dy;
  return VTG_OK;
}

void vtg__profile_at(const vtg_profile *p, double y, double *z, double *dz, double *d2z)
{
  double t = (y - p->y0) / p->dy;
  if (t < 0.0) t = 0.0;
  if (t > (double)(p->n - 1)) t = (double)(p->n - 1);
  size_t i = (size_t)t;
  if (i >= p->n - 1) i = p->n - 2;
  double f = t - (double)i;
  if (z) {
    /* cubic Hermite on z with the spline slopes: keeps the interpolation C1 */
    double h = p->dy, f2 = f * f, f3 = f2 * f;
    *z = (2 * f3 - 3 * f2 + 1) * p->z[i] + (f3 - 2 * f2 + f) * h * p->dz[i] + (-2 * f3 + 3 * f2) * p->z[i + 1] +
         (f3 - f2) * h * p->dz[i + 1];
  }
  if (dz) *dz = (1.0 - f) * p->dz[i] + f * p->dz[i + 1];
  if (d2z) *d2z = (1.0 - f) * p->d2z[i] + f * p->d2z[i + 1];
}

int vtg_profile_eval(const vtg_profile *p, double y, double *z, double *dzdy, double *d2zdy2)
{
  const char *fn = "vtg_profile_eval";
  if (!p) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: NULL profile", fn);
  int rc = vtg__check_finite(p->ctx, y, fn, "y");
  if (rc) return rc;
  double lo = p->y0, hi = p->y0 + (double)(p->n - 1) * p->dy;
  if (y < lo - 1e-12 || y > hi + 1e-12)
    return vtg__fail(p->ctx, VTG_E_RANGE, "%s: y = %g m outside the profile [%g, %g] m", fn, y, lo, hi);
  vtg__profile_at(p, y, z, dzdy, d2zdy2);
  return VTG_OK;
}

vtg_profile *vtg__profile_clone(vtg_context *ctx, const vtg_profile *s)
{
  vtg_profile *p = vtg__calloc(ctx, 1, sizeof *p);
  if (!p) return NULL;
  *p = *s;
  p->ctx = ctx;
  p->z = vtg__calloc(ctx, s->n, sizeof(double));
  p->dz = vtg__calloc(ctx, s->n, sizeof(double));
  p->d2z = vtg__calloc(ctx, s->n, sizeof(double));
  p->yraw = vtg__calloc(ctx, s->nraw, sizeof(double));
  p->zraw = vtg__calloc(ctx, s->nraw, sizeof(double));
  if (!p->z || !p->dz || !p->d2z || !p->yraw || !p->zraw) {
    vtg_profile_destroy(p);
    return NULL;
  }
  memcpy(p->z, s->z, s->n * sizeof(double));
  memcpy(p->dz, s->dz, s->n * sizeof(double));
  memcpy(p->d2z, s->d2z, s->n * sizeof(double));
  memcpy(p->yraw, s->yraw, s->nraw * sizeof(double));
  memcpy(p->zraw, s->zraw, s->nraw * sizeof(double));
  return p;
}

/* Fit (y, z) (sorted, metres) with a cubic B-spline of uniform knots and fill the profile's grid. */
static int fit_and_sample(vtg_context *ctx, vtg_profile *p, const double *y, const double *z, size_t n,
                          double knot, double step)
{
  const char *fn = "vtg_profile_create";
  double ya = y[0], yb = y[n - 1];
  size_t nbreak = (size_t)ceil((yb - ya) / knot) + 1;
  if (nbreak < 2) nbreak = 2;
  gsl_bspline_workspace *bw = gsl_bspline_alloc(4, nbreak);
  size_t nc = bw ? gsl_bspline_ncoeffs(bw) : 0;
  gsl_matrix *dB = gsl_matrix_alloc(4, 3);
  double *band = vtg__calloc(ctx, nc * 4, sizeof(double));
  double *rhs = vtg__calloc(ctx, nc, sizeof(double));
  int rc = VTG_OK;
  if (!bw || !dB || !band || !rhs) {
    rc = bw && dB ? VTG_E_NOMEM : vtg__fail(ctx, VTG_E_NOMEM, "%s: out of memory for the B-spline", fn);
    goto done;
  }
  gsl_bspline_knots_uniform(ya, yb, bw);
  for (size_t i = 0; i < n; ++i) {
    size_t is, ie;
    if (gsl_bspline_deriv_eval_nonzero(y[i], 0, dB, &is, &ie, bw) != GSL_SUCCESS) {
      rc = vtg__fail(ctx, VTG_E_NUMERIC, "%s: B-spline evaluation failed at y = %g m", fn, y[i]);
      goto done;
    }
    for (size_t r = is; r <= ie; ++r) {
      double br = gsl_matrix_get(dB, r - is, 0);
      rhs[r] += br * z[i];
      for (size_t c = is; c <= r; ++c) band[r * 4 + (r - c)] += br * gsl_matrix_get(dB, c - is, 0);
    }
  }
  /* tiny ridge: keeps spans without data solvable, negligible elsewhere */
  double tr = 0.0;
  for (size_t r = 0; r < nc; ++r) tr += band[r * 4];
  for (size_t r = 0; r < nc; ++r) band[r * 4] += 1e-10 * tr / (double)nc;
  /* the normal equations B^T B c = B^T z: symmetric positive definite, 3 sub-diagonals (cubic B-splines) */
  int brc = vtg__band_spd_solve(ctx, band, nc, 4, rhs);
  if (brc) {
    rc = brc == VTG_E_NOMEM ? brc : vtg__fail(ctx, VTG_E_NUMERIC, "%s: least-squares B-spline fit is singular", fn);
    goto done;
  }
  p->y0 = ya;
  p->n = (size_t)floor((yb - ya) / step) + 1;
  if (p->n < 4) p->n = 4;
  p->dy = (yb - ya) / (double)(p->n - 1);
  p->z = vtg__calloc(ctx, p->n, sizeof(double));
  p->dz = vtg__calloc(ctx, p->n, sizeof(double));
  p->d2z = vtg__calloc(ctx, p->n, sizeof(double));
  if (!p->z || !p->dz || !p->d2z) {
    rc = VTG_E_NOMEM;
    goto done;
  }
  for (size_t i = 0; i < p->n; ++i) {
    double yi = ya + (double)i * p->dy;
    if (yi > yb) yi = yb;
    size_t is, ie;
    gsl_bspline_deriv_eval_nonzero(yi, 2, dB, &is, &ie, bw);
    double v[3] = {0, 0, 0};
    for (size_t r = is; r <= ie; ++r)
      for (int d = 0; d < 3; ++d) v[d] += rhs[r] * gsl_matrix_get(dB, r - is, (size_t)d);
    p->z[i] = v[0];
    p->dz[i] = v[1];
    p->d2z[i] = v[2];
  }
done:
  if (bw) gsl_bspline_free(bw);
  if (dB) gsl_matrix_free(dB);
  vtg__free(band);
  vtg__free(rhs);
  return rc;
}

typedef struct {
  double y, z;
} pt;

static int cmp_pt(const void *a, const void *b)
{
  double d = ((const pt *)a)->y - ((const pt *)b)->y;
  return d < 0 ? -1 : d > 0 ? 1 : 0;
}

/* Common constructor: points in metres (any order). Takes ownership of nothing. */
static int build(vtg_context *ctx, const vtg_params *params, int kind, const double *y, const double *z, size_t n,
                 vtg_profile **out)
{
  const char *fn = "vtg_profile_create";
  double knot, step;
  int rc = vtg__contact_param(ctx, params, "contact.profile.knot_spacing", &knot);
  if (!rc) rc = vtg__contact_param(ctx, params, "contact.profile.sample_step", &step);
  if (rc) return rc;
  if (n < 10) return vtg__fail(ctx, VTG_E_DIM, "%s: a profile needs at least 10 points (got %zu)", fn, n);
  pt *q = vtg__calloc(ctx, n, sizeof *q);
  if (!q) return VTG_E_NOMEM;
  for (size_t i = 0; i < n; ++i) {
    q[i].y = y[i];
    q[i].z = z[i];
  }
  qsort(q, n, sizeof *q, cmp_pt);
  /* drop duplicates in y */
  size_t m = 0;
  for (size_t i = 0; i < n; ++i) {
    if (m > 0 && q[i].y - q[m - 1].y < 1e-9) continue;
    q[m++] = q[i];
  }
  /* trim steep ends (raw slope over ~0.5 mm) */
  size_t lo = 0, hi = m - 1;
  for (;;) {
    size_t j = lo + 1;
    while (j < hi && q[j].y - q[lo].y < 5e-4) ++j;
    if (j >= hi) break;
    if (fabs((q[j].z - q[lo].z) / (q[j].y - q[lo].y)) <= VTG_PROFILE_MAX_SLOPE) break;
    lo = j;
  }
  for (;;) {
    size_t j = hi - 1;
    while (j > lo && q[hi].y - q[j].y < 5e-4) --j;
    if (j <= lo) break;
    if (fabs((q[hi].z - q[j].z) / (q[hi].y - q[j].y)) <= VTG_PROFILE_MAX_SLOPE) break;
    hi = j;
  }
  if (hi - lo + 1 < 10 || q[hi].y - q[lo].y < 10.0 * knot) {
    vtg__free(q);
    return vtg__fail(ctx, VTG_E_DIM, "%s: too few usable points after trimming the steep ends (%zu left)", fn,
                     hi - lo + 1);
  }
  if (q[hi].y - q[lo].y > VTG_PROFILE_MAX_WIDTH) {
    const double w = q[hi].y - q[lo].y;
    vtg__free(q);
    return vtg__fail(ctx, VTG_E_RANGE, "%s: the points span %.6g mm laterally, more than %g mm (a wheel or rail "
                     "profile is about 70-140 mm wide; profile files are in millimetres)", fn, 1e3 * w,
                     1e3 * VTG_PROFILE_MAX_WIDTH);
  }
  vtg_profile *p = vtg__calloc(ctx, 1, sizeof *p);
  double *ys = vtg__calloc(ctx, hi - lo + 1, sizeof(double)), *zs = vtg__calloc(ctx, hi - lo + 1, sizeof(double));
  if (!p || !ys || !zs) {
    vtg__free(q);
    vtg__free(p);
    vtg__free(ys);
    vtg__free(zs);
    return VTG_E_NOMEM;
  }
  p->ctx = ctx;
  p->kind = kind;
  p->nraw = m;
  p->yraw = vtg__calloc(ctx, m, sizeof(double));
  p->zraw = vtg__calloc(ctx, m, sizeof(double));
  if (!p->yraw || !p->zraw) {
    rc = VTG_E_NOMEM;
  } else {
    for (size_t i = 0; i < m; ++i) {
      p->yraw[i] = q[i].y;
      p->zraw[i] = q[i].z;
    }
    for (size_t i = lo; i <= hi; ++i) {
      ys[i - lo] = q[i].y;
      zs[i - lo] = q[i].z;
    }
    vtg__gsl_quiet();
    rc = fit_and_sample(ctx, p, ys, zs, hi - lo + 1, knot, step);
  }
  vtg__free(q);
  vtg__free(ys);
  vtg__free(zs);
  if (rc) {
    vtg_profile_destroy(p);
    return rc;
  }
  *out = p;
  return VTG_OK;
}

int vtg_profile_create_from_points(vtg_context *ctx, const vtg_params *params, int kind, const double *y,
                                   const double *z, size_t n, vtg_profile **out)
{
  const char *fn = "vtg_profile_create_from_points";
  VTG__REQUIRE_CTX(ctx);
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  if (!y || !z) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL point array", fn);
  if (kind != VTG_PROFILE_WHEEL && kind != VTG_PROFILE_RAIL)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: unknown profile kind %d (0 wheel, 1 rail)", fn, kind);
  int rc = vtg__check_finite_array(ctx, y, n, fn, "y");
  if (!rc) rc = vtg__check_finite_array(ctx, z, n, fn, "z");
  if (rc) return rc;
  return build(ctx, params, kind, y, z, n, out);
}

/* Profile file layout: the columns of y and z and their unit, from an optional header line (docs/contact.md). */
typedef struct {
  int iy, iz, ncol; /* column indices (0-based) and count; without a header: 0, 1, 2 */
  double scale;     /* to metres: 1e-3 (mm, the default) or 1 */
} profile_layout;

/* Split a line at commas, semicolons, tabs and spaces; returns the number of fields (at most max). */
static int split_fields(char *s, char **field, int max)
{
  int n = 0;
  for (char *t = s; *t; ++t)
    if (*t == ',' || *t == ';' || *t == '\t' || *t == '\r' || *t == '\n') *t = ' ';
  for (char *t = strtok(s, " "); t && n < max; t = strtok(NULL, " ")) field[n++] = t;
  return n;
}

/* A header names y and z with their unit: y_mm,z_mm or y_m,z_m (any order, other columns ignored). */
static int parse_header(vtg_context *ctx, const char *fn, const char *path, size_t line, char **field, int n,
                        profile_layout *lay)
{
  lay->iy = lay->iz = -1;
  lay->ncol = n;
  int unit_m = -1;
  for (int i = 0; i < n; ++i) {
    int m = strcmp(field[i] + 1, "_m") == 0, mm = strcmp(field[i] + 1, "_mm") == 0;
    if (!(m || mm) || (field[i][0] != 'y' && field[i][0] != 'z')) continue;
    if (unit_m >= 0 && unit_m != m)
      return vtg__fail(ctx, VTG_E_PARSE, "%s: '%s' line %zu: y and z in different units", fn, path, line);
    unit_m = m;
    if (field[i][0] == 'y') lay->iy = i;
    else lay->iz = i;
  }
  if (lay->iy < 0 || lay->iz < 0)
    return vtg__fail(ctx, VTG_E_PARSE,
                     "%s: '%s' line %zu: a header must name the columns y_mm and z_mm (or y_m and z_m); or give two "
                     "numbers 'y z' in mm per line", fn, path, line);
  lay->scale = unit_m ? 1.0 : 1e-3;
  return VTG_OK;
}

/* One data line into (y, z) in metres; the error names file, line and column. */
static int parse_point(vtg_context *ctx, const char *fn, const char *path, size_t line, char **field, int n,
                       const profile_layout *lay, double *y, double *z)
{
  if (n != lay->ncol)
    return vtg__fail(ctx, VTG_E_PARSE, "%s: '%s' line %zu: %d fields, expected %d ('y z' in mm, or the header's columns)",
                     fn, path, line, n, lay->ncol);
  double v[2];
  const int col[2] = {lay->iy, lay->iz};
  for (int k = 0; k < 2; ++k) {
    char *e;
    errno = 0;
    v[k] = strtod(field[col[k]], &e);
    if (e == field[col[k]] || *e || errno == ERANGE)
      return vtg__fail(ctx, VTG_E_PARSE, "%s: '%s' line %zu column %d: '%s' is not a number", fn, path, line,
                       col[k] + 1, field[col[k]]);
    if (!isfinite(v[k]))
      return vtg__fail(ctx, VTG_E_NONFINITE, "%s: '%s' line %zu column %d: non-finite value", fn, path, line, col[k] + 1);
  }
  *y = v[0] * lay->scale;
  *z = v[1] * lay->scale;
  return VTG_OK;
}

int vtg_profile_create_from_file(vtg_context *ctx, const vtg_params *params, int kind, const char *path,
                                 vtg_profile **out)
{
  const char *fn = "vtg_profile_create_from_file";
  VTG__REQUIRE_CTX(ctx);
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  if (!path || !*path) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL or empty path", fn);
  if (kind != VTG_PROFILE_WHEEL && kind != VTG_PROFILE_RAIL)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: unknown profile kind %d (0 wheel, 1 rail)", fn, kind);
  FILE *f = fopen(path, "r");
  if (!f) return vtg__fail(ctx, VTG_E_IO, "%s: cannot open '%s': %s", fn, path, strerror(errno));
  size_t cap = 1024, n = 0, line = 0;
  double *y = vtg__calloc(ctx, cap, sizeof(double)), *z = vtg__calloc(ctx, cap, sizeof(double));
  char buf[512], *field[16];
  profile_layout lay = {0, 1, 2, 1e-3};
  int rc = (y && z) ? VTG_OK : VTG_E_NOMEM, first = 1;
  while (!rc && fgets(buf, sizeof buf, f)) {
    ++line;
    char *h = strchr(buf, '#');
    if (h) *h = '\0';
    int nf = split_fields(buf, field, 16);
    if (nf == 0) continue;
    char *e;
    strtod(field[0], &e);
    if (first && (e == field[0] || *e)) { /* the first line is a header when it does not start with a number */
      first = 0;
      rc = parse_header(ctx, fn, path, line, field, nf, &lay);
      continue;
    }
    first = 0;
    if (n == cap) {
      cap *= 2;
      double *ny = vtg__realloc(ctx, y, cap * sizeof(double));
      if (!ny) {
        rc = VTG_E_NOMEM;
        break;
      }
      y = ny;
      double *nz = vtg__realloc(ctx, z, cap * sizeof(double));
      if (!nz) {
        rc = VTG_E_NOMEM;
        break;
      }
      z = nz;
    }
    if ((rc = parse_point(ctx, fn, path, line, field, nf, &lay, &y[n], &z[n]))) break;
    ++n;
  }
  if (!rc && ferror(f)) rc = vtg__fail(ctx, VTG_E_IO, "%s: read error on '%s'", fn, path);
  fclose(f);
  if (!rc && n < 10) rc = vtg__fail(ctx, VTG_E_DIM, "%s: '%s' has %zu points (at least 10 needed)", fn, path, n);
  if (!rc) rc = build(ctx, params, kind, y, z, n, out);
  vtg__free(y);
  vtg__free(z);
  return rc;
}

/* S1002 analytic definition (S12); y, z in mm, z positive towards the rail. */
static double s1002_down(double y)
{
  if (y >= 32.15796) return 1.364323640 - 0.066666667 * y;
  if (y >= -26.0) {
    static const double c[9] = {0.0, -3.358537058e-2, 1.565681624e-3, -2.810427944e-5, 5.844240864e-8,
                                -1.562379023e-8, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13};
    double s = 0.0;
    for (int k = 8; k >= 0; --k) s = s * y + c[k];
    return s;
  }
  if (y >= -35.0) {
    static const double c[8] = {4.320221063e3, 1.038384026e3, 1.065501873e2, 6.051367875,
                                2.054332446e-1, 4.169739389e-3, 4.687195829e-5, 2.252755540e-7};
    double s = 0.0;
    for (int k = 7; k >= 0; --k) s = s * y + c[k];
    return -s;
  }
  if (y >= -38.426669071) return 16.446 - sqrt(13.0 * 13.0 - (y + 26.210665) * (y + 26.210665));
  if (y >= -39.764473993) return -93.576667419 - 2.747477419 * y;
  if (y >= -49.662510381) {
    double d = 20.0 * 20.0 - (y + 58.558326413) * (y + 58.558326413);
    return 8.834924130 + sqrt(d > 0 ? d : 0);
  }
  if (y >= -62.764705882) {
    double d = 12.0 * 12.0 - (y + 55.0) * (y + 55.0);
    return 16.0 + sqrt(d > 0 ? d : 0);
  }
  double d = 20.5 * 20.5 - (y + 49.5) * (y + 49.5);
  return 9.519259302 + sqrt(d > 0 ? d : 0);
}

/* Rail head of tangent arcs R1 (crown) - R2 - R3 (gauge corner) and a straight flank of slope
 * 1:flank (GENSYS construction): breakpoints X1, X2, X3 (mm, half widths). Returns z up (mm) at |y|,
 * top of rail z = 0, down to 'depth' mm below the top. */
typedef struct {
  double R1, R2, R3, X1, X2, X3, flank;
  double x20, y20, x30, y30, x40, y40;
} arc_rail;

static void arc_rail_init(arc_rail *r)
{
  double fi1 = asin(r->X1 / r->R1);
  r->x20 = (r->R1 - r->R2) * sin(fi1);
  r->y20 = r->R1 - (r->R1 - r->R2) * cos(fi1);
  double fi2 = asin((r->X2 - r->x20) / r->R2);
  r->x30 = r->x20 + (r->R2 - r->R3) * sin(fi2);
  r->y30 = r->y20 - (r->R2 - r->R3) * cos(fi2);
  double fi3 = asin((r->X3 - r->x30) / r->R3);
  r->x40 = r->x30 + r->R3 * sin(fi3);
  r->y40 = r->y30 - r->R3 * cos(fi3);
}

static double arc_rail_z(const arc_rail *r, double y)
{
  double a = fabs(y), d;
  if (a <= r->X1) d = r->R1 - sqrt(r->R1 * r->R1 - a * a);
  else if (a <= r->X2) d = r->y20 - sqrt(r->R2 * r->R2 - (a - r->x20) * (a - r->x20));
  else if (a <= r->X3) d = r->y30 - sqrt(r->R3 * r->R3 - (a - r->x30) * (a - r->x30));
  else d = r->y40 + (a - r->x40) * r->flank;
  return -d;
}

int vtg_profile_create_named(vtg_context *ctx, const vtg_params *params, const char *name, vtg_profile **out)
{
  const char *fn = "vtg_profile_create_named";
  VTG__REQUIRE_CTX(ctx);
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  if (!name) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL name", fn);
  int kind;
  size_t n;
  double *y = NULL, *z = NULL;
  const double h = 0.01; /* mm */
  if (strcmp(name, "S1002") == 0) {
    kind = VTG_PROFILE_WHEEL;
    double ya = -70.0, yb = 60.0;
    n = (size_t)((yb - ya) / h + 0.5) + 1;
    y = vtg__calloc(ctx, n, sizeof(double));
    z = vtg__calloc(ctx, n, sizeof(double));
    if (!y || !z) goto nomem;
    for (size_t i = 0; i < n; ++i) {
      double yy = ya + (double)i * h;
      y[i] = yy * 1e-3;
      z[i] = -s1002_down(yy) * 1e-3;
    }
  } else if (strcmp(name, "60E1") == 0 || strcmp(name, "CHN60") == 0) {
    kind = VTG_PROFILE_RAIL;
    arc_rail r = {300.0, 80.0, 13.0, 20.456 / 2.0, 52.053 / 2.0, 72.0 / 2.0, 20.0, 0, 0, 0, 0, 0, 0};
    if (strcmp(name, "CHN60") == 0) {
      /* 73 mm head ([T]); X2 chosen so that R13 meets the 1:20 flank tangentially at
       * the half width 36.5 mm, with the 60E1 crown width X1 kept (approximation, low confidence). */
      double fi3 = M_PI / 2.0 - atan(1.0 / 20.0);
      double fi1 = asin(r.X1 / r.R1);
      double x20 = (r.R1 - r.R2) * sin(fi1);
      double x30 = 36.5 - r.R3 * sin(fi3);
      double fi2 = asin((x30 - x20) / (r.R2 - r.R3));
      r.X2 = x20 + r.R2 * sin(fi2);
      r.X3 = 36.5;
    }
    arc_rail_init(&r);
    double depth = 30.0;
    double ymax = r.x40 + (depth - r.y40) / r.flank;
    n = (size_t)(2.0 * ymax / h) + 1;
    y = vtg__calloc(ctx, n, sizeof(double));
    z = vtg__calloc(ctx, n, sizeof(double));
    if (!y || !z) goto nomem;
    for (size_t i = 0; i < n; ++i) {
      double yy = -ymax + (double)i * h;
      y[i] = yy * 1e-3;
      z[i] = arc_rail_z(&r, yy) * 1e-3;
    }
  } else if ((kind = vtg__data_profile_kind(name)) >= 0) {
    char path[4096];
    int rc = vtg_profile_data_path(ctx, name, path, sizeof path);
    return rc ? rc : vtg_profile_create_from_file(ctx, params, kind, path, out);
  } else {
    return vtg__fail(ctx, VTG_E_UNKNOWN_KEY,
                     "%s: unknown profile '%s' (known: S1002, 60E1, CHN60, RUIC519A, RUIC519B, RUIC519H, RUIC519I, "
                     "SUIC519A)", fn, name);
  }
  int rc = build(ctx, params, kind, y, z, n, out);
  vtg__free(y);
  vtg__free(z);
  return rc;
nomem:
  vtg__free(y);
  vtg__free(z);
  return vtg__fail(ctx, VTG_E_NOMEM, "%s: out of memory", fn);
}

int vtg_profile_create(vtg_context *ctx, const vtg_params *params, int kind, const char *spec, vtg_profile **out)
{
  const char *fn = "vtg_profile_create";
  VTG__REQUIRE_CTX(ctx);
  if (!out) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL 'out'", fn);
  *out = NULL;
  if (!spec || !*spec) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL or empty profile specification", fn);
  if (kind != VTG_PROFILE_WHEEL && kind != VTG_PROFILE_RAIL)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: unknown profile kind %d (0 wheel, 1 rail)", fn, kind);
  int named = strcmp(spec, "S1002") == 0 ? VTG_PROFILE_WHEEL
              : (strcmp(spec, "60E1") == 0 || strcmp(spec, "CHN60") == 0) ? VTG_PROFILE_RAIL
                                                                            : vtg__data_profile_kind(spec);
  if (named < 0) return vtg_profile_create_from_file(ctx, params, kind, spec, out);
  if (named != kind)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: '%s' is a %s profile, a %s profile is needed", fn, spec,
                     named == VTG_PROFILE_WHEEL ? "wheel" : "rail", kind == VTG_PROFILE_WHEEL ? "wheel" : "rail");
  return vtg_profile_create_named(ctx, params, spec, out);
}
