/* Modal data files of the wheelset: import of a user's FE modes and export of ours (format in
 * docs/wheelset.md). Line based; '#' starts a comment; numbers in SI units. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/atomic_file.h"
#include "core/internal.h"
#include "wheelset/modes_io.h"
#include "wheelset/wheelset_impl.h"

#define LINE_MAX_LEN 65536
#define TOK_MAX 4096

typedef struct {
  vtg_context *ctx;
  FILE *f;
  const char *path;
  int line;
  char buf[LINE_MAX_LEN];
  char *tok[TOK_MAX];
  int ntok;
} reader;

/* next non-empty, non-comment line split into tokens; 0 at end of file, 1 with a line, <0 on error */
static int next_line(reader *r)
{
  while (fgets(r->buf, sizeof r->buf, r->f)) {
    ++r->line;
    size_t len = strlen(r->buf);
    if (len == sizeof r->buf - 1 && r->buf[len - 1] != '\n')
      return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: line longer than %d characters", r->path, r->line, LINE_MAX_LEN - 2);
    char *hash = strchr(r->buf, '#');
    if (hash) *hash = '\0';
    r->ntok = 0;
    char *p = r->buf;
    while (*p) {
      while (*p && isspace((unsigned char)*p)) *p++ = '\0';
      if (!*p) break;
      if (r->ntok == TOK_MAX) return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: too many items", r->path, r->line);
      r->tok[r->ntok++] = p;
      while (*p && !isspace((unsigned char)*p)) ++p;
    }
    if (r->ntok > 0) return 1;
  }
  if (ferror(r->f)) return vtg__fail(r->ctx, VTG_E_IO, "%s: read error after line %d", r->path, r->line);
  return 0;
}

static int expect_line(reader *r, const char *what)
{
  int rc = next_line(r);
  if (rc < 0) return rc;
  if (rc == 0) return vtg__fail(r->ctx, VTG_E_PARSE, "%s: unexpected end of file, expected %s", r->path, what);
  return VTG_OK;
}

static int num(reader *r, int i, const char *what, double *v)
{
  if (i >= r->ntok) return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: missing %s", r->path, r->line, what);
  char *end = NULL;
  errno = 0;
  *v = strtod(r->tok[i], &end);
  if (end == r->tok[i] || *end != '\0')
    return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: %s '%s' is not a number", r->path, r->line, what, r->tok[i]);
  if (!isfinite(*v))
    return vtg__fail(r->ctx, VTG_E_NONFINITE, "%s:%d: %s is not finite (%s)", r->path, r->line, what, r->tok[i]);
  return VTG_OK;
}

static int keyword(reader *r, const char *kw, int ntok)
{
  if (strcmp(r->tok[0], kw) != 0)
    return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: expected '%s', found '%s'", r->path, r->line, kw, r->tok[0]);
  if (ntok >= 0 && r->ntok != ntok)
    return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: '%s' takes %d values, found %d", r->path, r->line, kw, ntok - 1,
                     r->ntok - 1);
  return VTG_OK;
}

static int point_index(const char *name)
{
  for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p)
    if (strcmp(name, vtg_wheelset_point_name(p)) == 0) return p;
  return -1;
}

static int read_matrix(reader *r, size_t rows, size_t cols, double *dst, const char *what)
{
  for (size_t i = 0; i < rows; ++i) {
    int rc = expect_line(r, what);
    if (rc) return rc;
    if ((size_t)r->ntok != cols)
      return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: %s row %zu needs %zu numbers, found %d", r->path, r->line, what, i + 1,
                       cols, r->ntok);
    for (size_t j = 0; j < cols; ++j)
      if ((rc = num(r, (int)j, what, &dst[i * cols + j]))) return rc;
  }
  return VTG_OK;
}

/* What the file holds, before it becomes a wheelset (modal coordinates still scaled by the file's modal mass). */
typedef struct {
  double mass, I[3], pos[VTG_WHEELSET_NPOINTS][3];
  size_t nf;                         /* modes in the file */
  double *fr, *mm, *sh;              /* nf: frequency, modal mass; [mode][point][6] shapes */
  char (*types)[VTG__WS_TYPE_MAX];   /* nf */
  double *Gf, *Kf, *cfile;           /* optional sections, NULL when absent */
} parsed;

static void parsed_free(parsed *d)
{
  vtg__free(d->fr);
  vtg__free(d->mm);
  vtg__free(d->sh);
  vtg__free(d->types);
  vtg__free(d->Gf);
  vtg__free(d->Kf);
  vtg__free(d->cfile);
}

/* header, mass, inertia and the five interface points */
static int parse_header(reader *r, parsed *d)
{
  vtg_context *ctx = r->ctx;
  int rc;
  int seen[VTG_WHEELSET_NPOINTS] = {0};
  if ((rc = expect_line(r, "the header 'vtgear-wheelset-modes 1'"))) return rc;
  if (strcmp(r->tok[0], "vtgear-wheelset-modes") != 0 || r->ntok != 2 || strcmp(r->tok[1], "1") != 0)
    return vtg__fail(ctx, VTG_E_PARSE, "%s:%d: not a wheelset modes file (expected 'vtgear-wheelset-modes 1')", r->path,
                     r->line);
  if ((rc = expect_line(r, "'mass'")) || (rc = keyword(r, "mass", 2)) || (rc = num(r, 1, "mass", &d->mass))) return rc;
  if (!(d->mass > 0)) return vtg__fail(ctx, VTG_E_RANGE, "%s:%d: mass must be > 0 (got %g)", r->path, r->line, d->mass);
  if ((rc = expect_line(r, "'inertia'")) || (rc = keyword(r, "inertia", 4))) return rc;
  for (int i = 0; i < 3; ++i) {
    if ((rc = num(r, 1 + i, "inertia", &d->I[i]))) return rc;
    if (!(d->I[i] > 0))
      return vtg__fail(ctx, VTG_E_RANGE, "%s:%d: inertia %d must be > 0 (got %g)", r->path, r->line, i + 1, d->I[i]);
  }
  for (int k = 0; k < VTG_WHEELSET_NPOINTS; ++k) {
    if ((rc = expect_line(r, "'point'")) || (rc = keyword(r, "point", 5))) return rc;
    int p = point_index(r->tok[1]);
    if (p < 0 || seen[p])
      return vtg__fail(ctx, VTG_E_PARSE, "%s:%d: %s point name '%s'", r->path, r->line, p < 0 ? "unknown" : "repeated",
                       r->tok[1]);
    seen[p] = 1;
    for (int c = 0; c < 3; ++c)
      if ((rc = num(r, 2 + c, "point coordinate", &d->pos[p][c]))) return rc;
  }
  return VTG_OK;
}

/* the line 'mode k f m type' and the five 'shape' lines of mode k (0-based) */
static int parse_mode(reader *r, parsed *d, size_t k)
{
  vtg_context *ctx = r->ctx;
  int rc;
  double idx;
  if ((rc = expect_line(r, "'mode'")) || (rc = keyword(r, "mode", 5)) || (rc = num(r, 1, "mode number", &idx))) return rc;
  if (idx != (double)(k + 1))
    return vtg__fail(ctx, VTG_E_PARSE, "%s:%d: expected mode %zu, found %s", r->path, r->line, k + 1, r->tok[1]);
  double *fr = d->fr, *mm = d->mm;
  if ((rc = num(r, 2, "frequency", &fr[k])) || (rc = num(r, 3, "modal mass", &mm[k]))) return rc;
  if (!(fr[k] > 0) || !(mm[k] > 0))
    return vtg__fail(ctx, VTG_E_RANGE, "%s:%d: mode %zu needs frequency > 0 and modal mass > 0 (got %g Hz, %g)", r->path,
                     r->line, k + 1, fr[k], mm[k]);
  if (k > 0 && fr[k] < fr[k - 1] * (1 - 1e-9)) /* pairs may differ in the last digits */
    return vtg__fail(ctx, VTG_E_RANGE, "%s:%d: mode %zu frequency %g Hz below the previous mode's %g Hz", r->path, r->line,
                     k + 1, fr[k], fr[k - 1]);
  snprintf(d->types[k], sizeof d->types[k], "%s", r->tok[4]);
  int got[VTG_WHEELSET_NPOINTS] = {0};
  for (int s = 0; s < VTG_WHEELSET_NPOINTS; ++s) {
    if ((rc = expect_line(r, "'shape'")) || (rc = keyword(r, "shape", 8))) return rc;
    int p = point_index(r->tok[1]);
    if (p < 0 || got[p])
      return vtg__fail(ctx, VTG_E_PARSE, "%s:%d: %s point name '%s' in the shapes of mode %zu", r->path, r->line,
                       p < 0 ? "unknown" : "repeated", r->tok[1], k + 1);
    got[p] = 1;
    for (int c = 0; c < 6; ++c)
      if ((rc = num(r, 2 + c, "shape component", &d->sh[(k * VTG_WHEELSET_NPOINTS + (size_t)p) * 6 + (size_t)c])))
        return rc;
  }
  return VTG_OK;
}

/* 'modes N' and the N modes */
static int parse_modes(reader *r, parsed *d)
{
  vtg_context *ctx = r->ctx;
  int rc;
  double dn;
  if ((rc = expect_line(r, "'modes'")) || (rc = keyword(r, "modes", 2)) || (rc = num(r, 1, "mode count", &dn)))
    return rc;
  if (!(dn >= 0 && dn == floor(dn) && dn <= 10000))
    return vtg__fail(ctx, VTG_E_RANGE, "%s:%d: mode count must be an integer 0..10000 (got %g)", r->path, r->line, dn);
  const size_t nf = (size_t)dn, n1 = nf ? nf : 1;
  d->nf = nf;
  d->fr = vtg__calloc(ctx, n1, sizeof(double));
  d->mm = vtg__calloc(ctx, n1, sizeof(double));
  d->sh = vtg__calloc(ctx, n1 * VTG_WHEELSET_NPOINTS * 6, sizeof(double));
  d->types = vtg__calloc(ctx, n1, sizeof *d->types);
  if (!d->fr || !d->mm || !d->sh || !d->types) return VTG_E_NOMEM;
  for (size_t k = 0; k < nf; ++k)
    if ((rc = parse_mode(r, d, k))) return rc;
  return VTG_OK;
}

/* One optional section 'name size' of rows x cols numbers into a new array *dst (given once, size = expect);
 * the error reads "<name> <size_rule> <expect><tail>". */
static int parse_section(reader *r, const char *name, const char *size_what, const char *size_rule, size_t expect,
                         const char *tail, size_t rows, size_t cols, double **dst)
{
  double d;
  int rc;
  if ((rc = keyword(r, name, 2)) || (rc = num(r, 1, size_what, &d))) return rc;
  if (d != (double)expect || *dst)
    return vtg__fail(r->ctx, VTG_E_PARSE, "%s:%d: %s %s %zu%s", r->path, r->line, name, size_rule, expect, tail);
  if (!(*dst = vtg__calloc(r->ctx, rows * cols > 0 ? rows * cols : 1, sizeof(double)))) return VTG_E_NOMEM;
  return read_matrix(r, rows, cols, *dst, name);
}

/* the optional sections up to 'end' */
static int parse_sections(reader *r, parsed *d)
{
  const size_t nf = d->nf, nfull = 6 + nf;
  for (;;) {
    int rc = expect_line(r, "'end'");
    if (rc) return rc;
    const char *s = r->tok[0];
    if (strcmp(s, "end") == 0) return VTG_OK;
    if (strcmp(s, "gyroscopic") == 0)
      rc = parse_section(r, s, "gyroscopic size", "size must be 6 + modes =", nfull, " (given once)", nfull, nfull,
                         &d->Gf);
    else if (strcmp(s, "centrifugal_stiffness") == 0)
      rc = parse_section(r, s, "matrix size", "size must equal the mode count", nf, "", nf, nf, &d->Kf);
    else if (strcmp(s, "centrifugal_force") == 0)
      rc = parse_section(r, s, "vector size", "size must equal the mode count", nf, "", 1, nf, &d->cfile);
    else
      rc = vtg__fail(r->ctx, VTG_E_PARSE,
                     "%s:%d: unknown section '%s' (gyroscopic, centrifugal_stiffness, centrifugal_force, end)", r->path,
                     r->line, s);
    if (rc) return rc;
  }
}

/* The wheelset of the parsed file with its first nm modes, coordinates scaled to unit modal mass:
 * q_file = q_unit / s, s = sqrt(modal mass). */
static int build(vtg_context *ctx, const parsed *d, size_t nm, int rigid, vtg_wheelset **out)
{
  vtg_wheelset *ws = NULL;
  int rc = vtg__ws_alloc(ctx, nm, d->Kf != NULL, d->cfile != NULL, &ws);
  if (rc) return rc;
  const double *mm = d->mm;
  const size_t nf = d->nf, nfull = 6 + nf;
  ws->rigid = rigid;
  ws->mass_model[0] = d->mass;
  for (int i = 0; i < 3; ++i) ws->mass_model[1 + i] = d->I[i];
  ws->mass_model[4] = NAN;
  memcpy(ws->pos, d->pos, sizeof d->pos);
  size_t n = ws->n;
  for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p) {
    const double *r0 = d->pos[p];
    for (int j = 0; j < 6; ++j) {
      /* rigid columns: translations, rotations about the centre of mass (omega x r) */
      double u[3] = {0, 0, 0}, th[3] = {0, 0, 0};
      if (j < 3) u[j] = 1;
      else {
        th[j - 3] = 1;
        u[0] = th[1] * r0[2] - th[2] * r0[1];
        u[1] = th[2] * r0[0] - th[0] * r0[2];
        u[2] = th[0] * r0[1] - th[1] * r0[0];
      }
      for (int c = 0; c < 3; ++c) {
        VTG__WS_P(ws, p, c, j) = u[c];
        VTG__WS_P(ws, p, 3 + c, j) = th[c];
      }
    }
    for (size_t k = 0; k < nm; ++k)
      for (int c = 0; c < 6; ++c)
        VTG__WS_P(ws, p, c, 6 + k) = d->sh[(k * VTG_WHEELSET_NPOINTS + (size_t)p) * 6 + (size_t)c] / sqrt(mm[k]);
  }
  for (size_t k = 0; k < nm; ++k) {
    ws->freq[k] = d->fr[k];
    snprintf(ws->type[k], sizeof ws->type[k], "%s", d->types[k]);
    snprintf(ws->desc[k], sizeof ws->desc[k], "imported mode %zu (%s)", k + 1, d->types[k]);
  }
  if (d->Gf)
    for (size_t a = 0; a < n; ++a)
      for (size_t b = 0; b < n; ++b) {
        double sa = a < 6 ? 1 : sqrt(mm[a - 6]), sb = b < 6 ? 1 : sqrt(mm[b - 6]);
        ws->G[a * n + b] = d->Gf[a * nfull + b] / (sa * sb);
      }
  if (d->Kf)
    for (size_t a = 0; a < nm; ++a)
      for (size_t b = 0; b < nm; ++b) ws->Kc[a * nm + b] = d->Kf[a * nf + b] / sqrt(mm[a] * mm[b]);
  if (d->cfile)
    for (size_t a = 0; a < nm; ++a) ws->cf[a] = d->cfile[a] / sqrt(mm[a]);
  *out = ws;
  return VTG_OK;
}

static int parse(reader *r, size_t nkeep, int rigid, vtg_wheelset **out)
{
  parsed d;
  memset(&d, 0, sizeof d);
  int rc = parse_header(r, &d);
  if (!rc) rc = parse_modes(r, &d);
  size_t nm = rigid ? 0 : (nkeep < d.nf ? nkeep : d.nf);
  /* as for the built-in model, a pair (same frequency and type) is never split: keep its second mode too */
  while (!rc && nm > 0 && nm < d.nf && fabs(d.fr[nm] - d.fr[nm - 1]) <= 1e-6 * d.fr[nm - 1] &&
         strcmp(d.types[nm], d.types[nm - 1]) == 0)
    ++nm;
  if (!rc) rc = parse_sections(r, &d);
  if (!rc) rc = build(r->ctx, &d, nm, rigid, out);
  parsed_free(&d);
  return rc;
}

int vtg__ws_read_file(vtg_context *ctx, const char *path, size_t nkeep, int rigid, vtg_wheelset **out)
{
  reader *r = vtg__calloc(ctx, 1, sizeof *r);
  if (!r) return VTG_E_NOMEM;
  r->ctx = ctx;
  r->path = path;
  r->f = fopen(path, "r");
  if (!r->f) {
    int e = errno;
    vtg__free(r);
    return vtg__fail(ctx, VTG_E_IO, "vtg_wheelset_create_from_file: cannot open '%s' (%s)", path, strerror(e));
  }
  int rc = parse(r, nkeep, rigid, out);
  fclose(r->f);
  vtg__free(r);
  return rc;
}

int vtg_wheelset_save_modes(const vtg_wheelset *ws, const char *path)
{
  static const char *fn = "vtg_wheelset_save_modes";
  if (!ws || !path) return vtg__fail(ws ? ws->ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL argument", fn);
  vtg__afile out;
  int err = vtg__afile_open(&out, path, "w");
  if (err) return vtg__fail(ws->ctx, VTG_E_IO, "%s: cannot write '%s' (%s)", fn, path, strerror(err));
  FILE *f = out.f;
  size_t n = ws->n, nm = ws->nm;
  fprintf(f, "# wheelset modes written by libvtgear %s (format: docs/wheelset.md)\n", vtg_version_string());
  fprintf(f, "vtgear-wheelset-modes 1\n");
  fprintf(f, "mass %.17g\n", ws->mass_used[0]);
  fprintf(f, "inertia %.17g %.17g %.17g\n", ws->mass_used[1], ws->mass_used[2], ws->mass_used[3]);
  for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p)
    fprintf(f, "point %s %.17g %.17g %.17g\n", vtg_wheelset_point_name(p), ws->pos[p][0], ws->pos[p][1], ws->pos[p][2]);
  fprintf(f, "modes %zu\n", nm);
  for (size_t k = 0; k < nm; ++k) {
    fprintf(f, "mode %zu %.17g 1 %s\n", k + 1, ws->freq[k], ws->type[k]);
    for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p) {
      fprintf(f, "shape %s", vtg_wheelset_point_name(p));
      for (int c = 0; c < 6; ++c) fprintf(f, " %.17g", VTG__WS_P(ws, p, c, 6 + k));
      fprintf(f, "\n");
    }
  }
  fprintf(f, "gyroscopic %zu\n", n);
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = 0; b < n; ++b) fprintf(f, "%s%.17g", b ? " " : "", ws->G[a * n + b]);
    fprintf(f, "\n");
  }
  if (ws->Kc && nm) {
    fprintf(f, "centrifugal_stiffness %zu\n", nm);
    for (size_t a = 0; a < nm; ++a) {
      for (size_t b = 0; b < nm; ++b) fprintf(f, "%s%.17g", b ? " " : "", ws->Kc[a * nm + b]);
      fprintf(f, "\n");
    }
  }
  if (ws->cf && nm) {
    fprintf(f, "centrifugal_force %zu\n", nm);
    for (size_t a = 0; a < nm; ++a) fprintf(f, "%s%.17g", a ? " " : "", ws->cf[a]);
    fprintf(f, "\n");
  }
  fprintf(f, "end\n");
  err = vtg__afile_commit(&out);
  if (err) return vtg__fail(ws->ctx, VTG_E_IO, "%s: write error on '%s' (%s)", fn, path, strerror(err));
  return VTG_OK;
}
