/* Building the system (DOF layout, sparse linear parts, workspaces, channels), its queries, the
 * right-hand side evaluation, energies and the highest-frequency estimate. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

#include "core/clones.h"
#include "core/internal.h"
#include "solver/profile.h"
#include "solver/system_impl.h"

const char *vtg__element_kind_name(int kind);
const char *vtg__dir_name(int d);

/* ---- sparse assembly ---- */

typedef struct trip_list {
  vtg_context *ctx;
  vtg__triplet *t;
  size_t n, cap;
} trip_list;

static int trip_add(void *user, size_t i, size_t j, double k, double c)
{
  trip_list *l = user;
  if (vtg__model_grow(l->ctx, (void **)&l->t, &l->cap, l->n + 1, sizeof(vtg__triplet))) return VTG_E_NOMEM;
  l->t[l->n++] = (vtg__triplet){i, j, k, c};
  return VTG_OK;
}

static int trip_cmp(const void *a, const void *b)
{
  const vtg__triplet *x = a, *y = b;
  if (x->i != y->i) return x->i < y->i ? -1 : 1;
  if (x->j != y->j) return x->j < y->j ? -1 : 1;
  return 0;
}

/* Sort, merge duplicates and store as CSR (the triplet array is reordered). */
static int csr_from_triplets(vtg_context *ctx, size_t n, vtg__triplet *t, size_t nt, vtg__csr *a)
{
  memset(a, 0, sizeof(*a));
  a->n = n;
  if (nt) qsort(t, nt, sizeof(*t), trip_cmp);
  size_t nnz = 0;
  for (size_t r = 0; r < nt; ++r)
    if (r == 0 || t[r].i != t[r - 1].i || t[r].j != t[r - 1].j) ++nnz;
  a->rowptr = vtg__calloc(ctx, n + 1, sizeof(size_t));
  a->col = vtg__calloc(ctx, nnz ? nnz : 1, sizeof(size_t));
  a->k = vtg__calloc(ctx, nnz ? nnz : 1, sizeof(double));
  a->c = vtg__calloc(ctx, nnz ? nnz : 1, sizeof(double));
  if (!a->rowptr || !a->col || !a->k || !a->c) return VTG_E_NOMEM;
  size_t p = VTG__NONE;
  for (size_t r = 0; r < nt; ++r) {
    if (r == 0 || t[r].i != t[r - 1].i || t[r].j != t[r - 1].j) {
      ++p;
      a->col[p] = t[r].j;
      a->rowptr[t[r].i + 1]++;
    }
    a->k[p] += t[r].k;
    a->c[p] += t[r].c;
  }
  for (size_t i = 0; i < n; ++i) a->rowptr[i + 1] += a->rowptr[i];
  a->nnz = nnz;
  return VTG_OK;
}

static void csr_free(vtg__csr *a)
{
  vtg__free(a->rowptr);
  vtg__free(a->col);
  vtg__free(a->k);
  vtg__free(a->c);
  memset(a, 0, sizeof(*a));
}

/* The runs of DOFs for the diagonal pass (struct vtg__dof_run): a DOF is plain when its load and diagonal
 * damping are 0 and its mass 1; runs of plain DOFs shorter than 64 join their neighbours (not worth a loop). */
static int dof_runs(vtg_context *ctx, vtg_system *sys)
{
  size_t n = sys->m.n_dof, nr = 0;
  enum { MIN_PLAIN = 64 };
  sys->runs = vtg__calloc(ctx, n + 1, sizeof *sys->runs);
  if (!sys->runs) return VTG_E_NOMEM;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    int plain = sys->m.load[i] == 0.0 && sys->lin_cd[i] == 0.0 && sys->inv_mass[i] == 1.0;
    while (j < n && (sys->m.load[j] == 0.0 && sys->lin_cd[j] == 0.0 && sys->inv_mass[j] == 1.0) == plain) ++j;
    if (plain && j - i < MIN_PLAIN) plain = 0;
    if (nr && sys->runs[nr - 1].plain == plain)
      sys->runs[nr - 1].hi = j;
    else
      sys->runs[nr++] = (struct vtg__dof_run){i, j, plain};
    i = j;
  }
  sys->n_runs = nr;
  return VTG_OK;
}

/* Hot-path form of K_lin, C_lin (vtg__system_force, docs/performance.md): the diagonal as two dense
 * vectors (the modal blocks of the track are mostly diagonal: one entry per row) and the off-diagonal
 * entries only for the rows that have any, plus 1/mass for the accelerations. */
static int lin_split(vtg_context *ctx, vtg_system *sys)
{
  const vtg__csr *a = &sys->lin;
  size_t n = sys->m.n_dof, rows = 0, off = 0;
  int rc;
  sys->lin_kd = vtg__calloc(ctx, n, sizeof(double));
  sys->lin_cd = vtg__calloc(ctx, n, sizeof(double));
  sys->inv_mass = vtg__calloc(ctx, n, sizeof(double));
  if (!sys->lin_kd || !sys->lin_cd || !sys->inv_mass) return VTG_E_NOMEM;
  for (size_t i = 0; i < n; ++i) {
    size_t here = 0;
    for (size_t p = a->rowptr[i]; p < a->rowptr[i + 1]; ++p)
      if (a->col[p] == i) {
        sys->lin_kd[i] += a->k[p];
        sys->lin_cd[i] += a->c[p];
      } else {
        ++here;
      }
    off += here;
    rows += here > 0;
    sys->inv_mass[i] = 1.0 / sys->m.mass[i];
  }
  if ((rc = dof_runs(ctx, sys))) return rc;
  vtg__csr *o = &sys->lin_off;
  memset(o, 0, sizeof(*o));
  o->n = rows;
  o->nnz = off;
  sys->n_lin_rows = rows;
  sys->lin_rows = vtg__calloc(ctx, rows ? rows : 1, sizeof(size_t));
  o->rowptr = vtg__calloc(ctx, rows + 1, sizeof(size_t));
  o->col = vtg__calloc(ctx, off ? off : 1, sizeof(size_t));
  o->k = vtg__calloc(ctx, off ? off : 1, sizeof(double));
  o->c = vtg__calloc(ctx, off ? off : 1, sizeof(double));
  if (!sys->lin_rows || !o->rowptr || !o->col || !o->k || !o->c) return VTG_E_NOMEM;
  size_t r = 0, q = 0;
  for (size_t i = 0; i < n; ++i) {
    size_t q0 = q;
    for (size_t p = a->rowptr[i]; p < a->rowptr[i + 1]; ++p)
      if (a->col[p] != i) {
        o->col[q] = a->col[p];
        o->k[q] = a->k[p];
        o->c[q] = a->c[p];
        ++q;
      }
    if (q > q0) {
      sys->lin_rows[r] = i;
      o->rowptr[++r] = q;
    }
  }
  return VTG_OK;
}

void vtg__csr_mul_add(const vtg__csr *a, int which, const double *x, double *y, double alpha)
{
  const double *v = which ? a->c : a->k;
  for (size_t i = 0; i < a->n; ++i) {
    double s = 0.0;
    for (size_t p = a->rowptr[i]; p < a->rowptr[i + 1]; ++p) s += v[p] * x[a->col[p]];
    y[i] += alpha * s;
  }
}

/* y += alpha * (dense blocks of K (which 0) or C (1)) x */
static void dense_mul_add(const vtg__model *m, int which, const double *x, double *y, double alpha)
{
  if (m->n_dense == 0) return;
  vtg__blas_serial_begin(); /* one BLAS thread: results independent of OPENBLAS_NUM_THREADS */
  for (size_t b = 0; b < m->n_dense; ++b) {
    const vtg__dense *d = &m->dense[b];
    const double *a = which ? d->c : d->k;
    if (!a) continue;
    cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)d->rows, (int)d->cols, alpha, a, (int)d->cols, x + d->col0, 1, 1.0,
                y + d->row0, 1);
  }
  vtg__blas_serial_end();
}

/* collect one rank-1 term of the reference matrices */
static int r1_add(void *user, size_t n, const size_t *idx, const double *g, double k, double c)
{
  vtg_system *sys = user;
  vtg_context *ctx = sys->m.ctx;
  if (vtg__model_grow(ctx, (void **)&sys->r1, &sys->cap_r1, sys->n_r1 + 1, sizeof(vtg__rank1))) return VTG_E_NOMEM;
  size_t cap = sys->cap_r1_pool;
  if (vtg__model_grow(ctx, (void **)&sys->r1_idx, &cap, sys->n_r1_pool + n, sizeof(size_t))) return VTG_E_NOMEM;
  if (vtg__model_grow(ctx, (void **)&sys->r1_g, &sys->cap_r1_g, sys->n_r1_pool + n, sizeof(double))) return VTG_E_NOMEM;
  sys->cap_r1_pool = cap;
  memcpy(sys->r1_idx + sys->n_r1_pool, idx, n * sizeof(size_t));
  memcpy(sys->r1_g + sys->n_r1_pool, g, n * sizeof(double));
  sys->r1[sys->n_r1++] = (vtg__rank1){sys->n_r1_pool, n, k, c};
  sys->n_r1_pool += n;
  return VTG_OK;
}

/* y += alpha * (sum of rank-1 terms of K (which 0) or C (1)) x */
void vtg__rank1_mul_add(const vtg_system *sys, int which, const double *x, double *y, double alpha)
{
  for (size_t r = 0; r < sys->n_r1; ++r) {
    const vtg__rank1 *t = &sys->r1[r];
    double a = which ? t->c : t->k;
    if (a == 0.0) continue;
    const size_t *idx = sys->r1_idx + t->off;
    const double *g = sys->r1_g + t->off;
    double d = 0.0;
    for (size_t i = 0; i < t->len; ++i) d += g[i] * x[idx[i]];
    d *= alpha * a;
    for (size_t i = 0; i < t->len; ++i) y[idx[i]] += d * g[i];
  }
}

/* ---- channels ---- */

static int add_channel_string(vtg_system *sys, const char *fmt1, const char *fmt2, char **out)
{
  char buf[600];
  snprintf(buf, sizeof buf, "%s%s", fmt1, fmt2);
  *out = vtg__strdup(sys->m.ctx, buf);
  if (!*out) return VTG_E_NOMEM;
  sys->ch_strings[sys->n_ch_strings++] = *out;
  return VTG_OK;
}

static int build_channels(vtg_system *sys)
{
  vtg__model *m = &sys->m;
  vtg_context *ctx = m->ctx;
  size_t n = m->n_dof;
  size_t nch = 3 * n + m->n_out;
  sys->ch = vtg__calloc(ctx, nch ? nch : 1, sizeof(vtg__channel));
  /* strings: 2 per DOF (vel, acc), 1 + 1 unit per DOF for velocity/acceleration units, element names */
  sys->ch_strings = vtg__calloc(ctx, 4 * n + 4 * m->n_out + 1, sizeof(char *));
  if (!sys->ch || !sys->ch_strings) return VTG_E_NOMEM;
  size_t c = 0;
  int rc;
  for (size_t i = 0; i < n; ++i) {
    char *nv, *na, *uv, *ua;
    if ((rc = add_channel_string(sys, m->dof_name[i], ".vel", &nv)) ||
        (rc = add_channel_string(sys, m->dof_name[i], ".acc", &na)) ||
        (rc = add_channel_string(sys, m->dof_unit[i], "/s", &uv)) ||
        (rc = add_channel_string(sys, m->dof_unit[i], "/s^2", &ua)))
      return rc;
    sys->ch[c++] = (vtg__channel){m->dof_name[i], m->dof_unit[i], 0, i};
    sys->ch[c++] = (vtg__channel){nv, uv, 1, i};
    sys->ch[c++] = (vtg__channel){na, ua, 2, i};
  }
  for (size_t e = 0; e < m->n_el; ++e) {
    vtg__element *el = &m->el[e];
    for (size_t k = 0; k < el->n_out; ++k) {
      char *nm = NULL;
      const char *unit = "N";
      if (el->out_names) {
        nm = el->out_names[k];
        unit = el->out_units[k];
      } else {
        const char *suffix = ".force";
        if (el->kind == VTG__EL_SPRING_DAMPER) suffix = k == 0 ? ".fx" : k == 1 ? ".fy" : ".fz";
        else if (el->kind == VTG__EL_TORSION) {
          suffix = ".moment";
          unit = "N m";
        } else if ((el->kind == VTG__EL_MAXWELL || el->kind == VTG__EL_MAXWELL_PWL) && k == 1) {
          suffix = ".deflection";
          unit = "m";
        }
        if ((rc = add_channel_string(sys, el->name, suffix, &nm))) return rc;
      }
      sys->ch[c++] = (vtg__channel){nm, unit, 3, el->out0 + k};
    }
  }
  sys->n_ch = c;
  return VTG_OK;
}

/* ---- sorted name indices ---- */

/* qsort has no user pointer: sort (name, index) pairs, then keep the indices */
typedef struct name_ix {
  const char *name;
  size_t ix;
} name_ix;

static int name_ix_cmp(const void *a, const void *b)
{
  return strcmp(((const name_ix *)a)->name, ((const name_ix *)b)->name);
}

/* sorted[] = indices 0..n-1 ordered by name; fails naming a duplicate (what = "channel"/"DOF") */
static int sort_names(vtg_context *ctx, size_t n, const char *(*name_of)(const vtg_system *, size_t),
                      const vtg_system *sys, size_t **sorted, const char *what)
{
  name_ix *tmp = vtg__calloc(ctx, n ? n : 1, sizeof(name_ix));
  *sorted = vtg__calloc(ctx, n ? n : 1, sizeof(size_t));
  if (!tmp || !*sorted) {
    vtg__free(tmp);
    return VTG_E_NOMEM;
  }
  for (size_t i = 0; i < n; ++i) tmp[i] = (name_ix){name_of(sys, i), i};
  qsort(tmp, n, sizeof(name_ix), name_ix_cmp);
  int rc = VTG_OK;
  for (size_t i = 0; i < n; ++i) {
    (*sorted)[i] = tmp[i].ix;
    if (i && strcmp(tmp[i].name, tmp[i - 1].name) == 0 && !rc)
      rc = vtg__fail(ctx, VTG_E_INVALID_ARG, "vtg_system_build: %s name '%s' is used twice", what, tmp[i].name);
  }
  vtg__free(tmp);
  return rc;
}

static const char *channel_name_of(const vtg_system *sys, size_t i) { return sys->ch[i].name; }
static const char *dof_name_of(const vtg_system *sys, size_t i) { return sys->m.dof_name[i]; }

/* binary search in a sorted index; VTG__NONE when absent */
static size_t find_sorted(const vtg_system *sys, const size_t *sorted, size_t n,
                          const char *(*name_of)(const vtg_system *, size_t), const char *name)
{
  size_t lo = 0, hi = n;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    int c = strcmp(name_of(sys, sorted[mid]), name);
    if (c == 0) return sorted[mid];
    if (c < 0) lo = mid + 1; else hi = mid;
  }
  return VTG__NONE;
}

size_t vtg__system_find_channel_index(const vtg_system *sys, const char *name)
{
  return find_sorted(sys, sys->ch_sorted, sys->n_ch, channel_name_of, name);
}

/* ---- build ---- */

int vtg_system_build(vtg_system_builder *b, vtg_system **out)
{
  static const char *fn = "vtg_system_build";
  if (out) *out = NULL;
  int rc = vtg__builder_check(b, fn, NULL, NULL);
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = vtg__check_ptr(ctx, out, fn, "out"))) return rc;
  if (b->m.n_dof == 0) return vtg__fail(ctx, VTG_E_STATE, "%s: no DOF registered", fn);
  vtg_system *sys = vtg__calloc(ctx, 1, sizeof(*sys));
  if (!sys) return VTG_E_NOMEM;
  sys->m = b->m; /* the system takes everything over */
  memset(&b->m, 0, sizeof(b->m));
  b->m.ctx = ctx;
  b->built = 1;
  vtg__model *m = &sys->m;
  size_t n = m->n_dof, o = 0;
  for (size_t e = 0; e < m->n_el; ++e) {
    m->el[e].out0 = o;
    o += m->el[e].n_out;
  }
  m->n_out = o;
  trip_list tl = {ctx, NULL, 0, 0};
  rc = csr_from_triplets(ctx, n, m->lin, m->n_lin, &sys->lin);
  if (!rc) rc = lin_split(ctx, sys);
  if (!rc) {
    for (size_t i = 0; i < m->n_lin && !rc; ++i) rc = trip_add(&tl, m->lin[i].i, m->lin[i].j, m->lin[i].k, m->lin[i].c);
    for (size_t i = 0; i < m->n_hint && !rc; ++i)
      rc = trip_add(&tl, m->hint[i].i, m->hint[i].j, m->hint[i].k, m->hint[i].c);
    if (!rc) rc = csr_from_triplets(ctx, n, tl.t, tl.n, &sys->ref);
    if (!rc) rc = vtg__elements_reference(m, r1_add, sys);
  }
  vtg__free(tl.t);
  if (!rc) {
    sys->q = vtg__calloc(ctx, n, sizeof(double));
    sys->qd = vtg__calloc(ctx, n, sizeof(double));
    sys->qdd = vtg__calloc(ctx, n, sizeof(double));
    sys->f = vtg__calloc(ctx, n, sizeof(double));
    sys->w1 = vtg__calloc(ctx, n, sizeof(double));
    sys->w2 = vtg__calloc(ctx, n, sizeof(double));
    sys->s = vtg__calloc(ctx, m->n_states + 1, sizeof(double));
    sys->sdot = vtg__calloc(ctx, m->n_states + 1, sizeof(double));
    sys->out = vtg__calloc(ctx, m->n_out + 1, sizeof(double));
    if (!sys->q || !sys->qd || !sys->qdd || !sys->f || !sys->w1 || !sys->w2 || !sys->s || !sys->sdot || !sys->out)
      rc = VTG_E_NOMEM;
  }
  if (!rc && m->n_states) memcpy(sys->s, m->s0, m->n_states * sizeof(double));
  if (!rc) rc = build_channels(sys);
  if (!rc) rc = sort_names(ctx, n, dof_name_of, sys, &sys->dof_sorted, "DOF");
  if (!rc) rc = sort_names(ctx, sys->n_ch, channel_name_of, sys, &sys->ch_sorted, "channel");
  if (rc) {
    vtg_system_destroy(sys);
    return rc;
  }
  *out = sys;
  return VTG_OK;
}

void vtg_system_destroy(vtg_system *sys)
{
  if (!sys) return;
  for (size_t i = 0; i < sys->n_ch_strings; ++i) vtg__free(sys->ch_strings[i]);
  vtg__free(sys->ch_strings);
  vtg__free(sys->ch);
  vtg__free(sys->ch_sorted);
  vtg__free(sys->dof_sorted);
  vtg__free(sys->prof);
  csr_free(&sys->lin);
  csr_free(&sys->lin_off);
  vtg__free(sys->lin_rows);
  vtg__free(sys->lin_kd);
  vtg__free(sys->lin_cd);
  vtg__free(sys->inv_mass);
  vtg__free(sys->runs);
  csr_free(&sys->ref);
  vtg__free(sys->r1);
  vtg__free(sys->r1_idx);
  vtg__free(sys->r1_g);
  vtg__free(sys->q);
  vtg__free(sys->qd);
  vtg__free(sys->qdd);
  vtg__free(sys->f);
  vtg__free(sys->w1);
  vtg__free(sys->w2);
  vtg__free(sys->s);
  vtg__free(sys->sdot);
  vtg__free(sys->out);
  vtg__model_free(&sys->m);
  vtg__free(sys);
}

/* ---- queries ---- */

vtg_context *vtg_system_context(const vtg_system *sys) { return sys ? sys->m.ctx : NULL; }
size_t vtg_system_dof_count(const vtg_system *sys) { return sys ? sys->m.n_dof : 0; }
const char *vtg_system_dof_name(const vtg_system *sys, size_t i)
{
  return sys && i < sys->m.n_dof ? sys->m.dof_name[i] : NULL;
}
const char *vtg_system_dof_unit(const vtg_system *sys, size_t i)
{
  return sys && i < sys->m.n_dof ? sys->m.dof_unit[i] : NULL;
}
double vtg_system_dof_mass(const vtg_system *sys, size_t i) { return sys && i < sys->m.n_dof ? sys->m.mass[i] : NAN; }

int vtg_system_find_dof(const vtg_system *sys, const char *name, size_t *dof)
{
  static const char *fn = "vtg_system_find_dof";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  int rc = vtg__check_ptr(sys->m.ctx, name, fn, "name");
  if (!rc) rc = vtg__check_ptr(sys->m.ctx, dof, fn, "dof");
  if (rc) return rc;
  size_t i = find_sorted(sys, sys->dof_sorted, sys->m.n_dof, dof_name_of, name);
  if (i == VTG__NONE) return vtg__fail(sys->m.ctx, VTG_E_UNKNOWN_KEY, "%s: no DOF named '%s'", fn, name);
  *dof = i;
  return VTG_OK;
}

size_t vtg_system_element_count(const vtg_system *sys) { return sys ? sys->m.n_el : 0; }
const char *vtg_system_element_name(const vtg_system *sys, size_t i)
{
  return sys && i < sys->m.n_el ? sys->m.el[i].name : NULL;
}
const char *vtg_system_element_kind(const vtg_system *sys, size_t i)
{
  if (!sys || i >= sys->m.n_el) return NULL;
  const vtg__element *e = &sys->m.el[i];
  if (e->kind == VTG__EL_COMPONENT) return e->ops->kind ? e->ops->kind : "component";
  return vtg__element_kind_name(e->kind);
}

int vtg_system_find_element(const vtg_system *sys, const char *name, size_t *index)
{
  static const char *fn = "vtg_system_find_element";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  int rc = vtg__check_ptr(sys->m.ctx, name, fn, "name");
  if (!rc) rc = vtg__check_ptr(sys->m.ctx, index, fn, "index");
  if (rc) return rc;
  size_t i = vtg__model_find_element(&sys->m, name);
  if (i == VTG__NONE) return vtg__fail(sys->m.ctx, VTG_E_UNKNOWN_KEY, "%s: no element named '%s'", fn, name);
  *index = i;
  return VTG_OK;
}

void *vtg__system_component(const vtg_system *sys, const char *name)
{
  if (!sys || !name) return NULL;
  size_t i = vtg__model_find_element(&sys->m, name);
  if (i == VTG__NONE || sys->m.el[i].kind != VTG__EL_COMPONENT) return NULL;
  return sys->m.el[i].self;
}

const double *vtg__system_component_states(const vtg_system *sys, const char *name)
{
  if (!sys || !name) return NULL;
  size_t i = vtg__model_find_element(&sys->m, name);
  if (i == VTG__NONE || sys->m.el[i].n_states == 0) return NULL;
  return sys->s + sys->m.el[i].state0;
}

size_t vtg_system_internal_state_count(const vtg_system *sys) { return sys ? sys->m.n_states : 0; }
double vtg_system_time(const vtg_system *sys) { return sys ? sys->t : NAN; }

int vtg_system_set_state(vtg_system *sys, double t, const double *q, const double *qd)
{
  static const char *fn = "vtg_system_set_state";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  vtg_context *ctx = sys->m.ctx;
  size_t n = sys->m.n_dof;
  if (!isfinite(t)) return vtg__fail(ctx, VTG_E_NONFINITE, "%s: t is not finite", fn);
  for (size_t i = 0; i < n; ++i) {
    if (q && !isfinite(q[i]))
      return vtg__fail(ctx, VTG_E_NONFINITE, "%s: q[%zu] (DOF '%s') is not finite", fn, i, sys->m.dof_name[i]);
    if (qd && !isfinite(qd[i]))
      return vtg__fail(ctx, VTG_E_NONFINITE, "%s: qd[%zu] (DOF '%s') is not finite", fn, i, sys->m.dof_name[i]);
  }
  sys->t = t;
  for (size_t i = 0; i < n; ++i) {
    sys->q[i] = q ? q[i] : 0.0;
    sys->qd[i] = qd ? qd[i] : 0.0;
  }
  sys->state_version++;
  sys->evaluated = 0;
  return VTG_OK;
}

int vtg_system_get_state(const vtg_system *sys, double *t, double *q, double *qd)
{
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "vtg_system_get_state: sys is NULL");
  if (t) *t = sys->t;
  if (q) memcpy(q, sys->q, sys->m.n_dof * sizeof(double));
  if (qd) memcpy(qd, sys->qd, sys->m.n_dof * sizeof(double));
  return VTG_OK;
}

int vtg_system_set_internal_state(vtg_system *sys, const double *s)
{
  static const char *fn = "vtg_system_set_internal_state";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  if (sys->m.n_states == 0) return VTG_OK;
  int rc = vtg__check_ptr(sys->m.ctx, s, fn, "s");
  if (!rc) rc = vtg__check_finite_array(sys->m.ctx, s, sys->m.n_states, fn, "s");
  if (rc) return rc;
  memcpy(sys->s, s, sys->m.n_states * sizeof(double));
  sys->state_version++;
  sys->evaluated = 0;
  return VTG_OK;
}

int vtg_system_get_internal_state(const vtg_system *sys, double *s)
{
  static const char *fn = "vtg_system_get_internal_state";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  if (sys->m.n_states == 0) return VTG_OK;
  int rc = vtg__check_ptr(sys->m.ctx, s, fn, "s");
  if (rc) return rc;
  memcpy(s, sys->s, sys->m.n_states * sizeof(double));
  return VTG_OK;
}

/* ---- right-hand side ---- */

/* f = load - kd q - cd qd over the runs of DOFs (element-wise: the same numbers at any vector width) */
VTG__CLONES static void diagonal_pass(const vtg_system *sys, const double *q, const double *qd, double *f)
{
  for (size_t r = 0; r < sys->n_runs; ++r) {
    const double *restrict kd = sys->lin_kd, *restrict cd = sys->lin_cd, *restrict ld = sys->m.load;
    const double *restrict qq = q, *restrict vv = qd;
    double *restrict ff = f;
    const size_t lo = sys->runs[r].lo, hi = sys->runs[r].hi;
    if (sys->runs[r].plain)
      for (size_t i = lo; i < hi; ++i) ff[i] = 0.0 - kd[i] * qq[i];
    else
      for (size_t i = lo; i < hi; ++i) ff[i] = ld[i] - kd[i] * qq[i] - cd[i] * vv[i];
  }
}

/* a *= 1/M over the runs (unit masses on plain runs); nonzero when some entry is not finite: x - x is 0 for
 * finite x, NaN for NaN and +-inf, a branch-free check */
VTG__CLONES static int scale_and_check(const vtg_system *sys, double *a)
{
  const double *restrict im = sys->inv_mass;
  double *restrict aa = a;
  int bad = 0;
  for (size_t r = 0; r < sys->n_runs; ++r) {
    const size_t lo = sys->runs[r].lo, hi = sys->runs[r].hi;
    if (sys->runs[r].plain)
      for (size_t i = lo; i < hi; ++i) bad |= !(aa[i] - aa[i] == 0.0);
    else
      for (size_t i = lo; i < hi; ++i) {
        double v = aa[i] * im[i];
        aa[i] = v;
        bad |= !(v - v == 0.0);
      }
  }
  return bad;
}

int vtg__system_force(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                      double *sdot, const char *func)
{
  const vtg__model *m = &sys->m;
  /* f = load - K_lin q - C_lin qd: the diagonal in one dense pass over each run of DOFs, then the rows with
   * off-diagonal entries; on plain runs ld = cd = 0, and 0 - kd q is the same number (up to the sign of a zero)
   * with two streams less */
  diagonal_pass(sys, q, qd, f);
  const vtg__csr *a = &sys->lin_off;
  for (size_t r = 0; r < sys->n_lin_rows; ++r) {
    double acc = 0.0;
    for (size_t p = a->rowptr[r]; p < a->rowptr[r + 1]; ++p) acc += a->k[p] * q[a->col[p]] + a->c[p] * qd[a->col[p]];
    f[sys->lin_rows[r]] -= acc;
  }
  if (m->n_dense) {
    dense_mul_add(m, 0, q, f, -1.0);
    dense_mul_add(m, 1, qd, f, -1.0);
  }
  return vtg__elements_eval(sys, t, q, qd, s, f, sdot, func);
}

static int nonfinite_report(vtg_system *sys, double t, const double *v, size_t n, const double *sd, size_t ns,
                            const char *func)
{
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(v[i]))
      return vtg__fail(sys->m.ctx, VTG_E_NONFINITE,
                       "%s: non-finite acceleration of DOF '%s' (index %zu) at t = %.9g s; with an explicit method "
                       "this usually means the step is above the stability limit",
                       func, sys->m.dof_name[i], i, t);
  for (size_t i = 0; i < ns; ++i)
    if (!isfinite(sd[i]))
      return vtg__fail(sys->m.ctx, VTG_E_NONFINITE, "%s: non-finite rate of internal state %zu at t = %.9g s", func, i,
                       t);
  return VTG_OK;
}

int vtg__system_rhs(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *qdd,
                    double *sdot, const char *func)
{
  const double t0 = sys->prof_on ? vtg__profile_now() : 0.0;
  int rc = vtg__system_force(sys, t, q, qd, s, qdd, sdot, func);
  if (rc) return rc;
  size_t n = sys->m.n_dof, i;
  int bad = scale_and_check(sys, qdd);
  for (i = 0; i < sys->m.n_states; ++i) bad |= !isfinite(sdot[i]);
  if (sys->prof_on) sys->prof[3 * sys->m.n_el] += vtg__profile_now() - t0;
  if (bad) return nonfinite_report(sys, t, qdd, n, sdot, sys->m.n_states, func);
  return VTG_OK;
}

int vtg_system_evaluate(vtg_system *sys, double *qdd)
{
  static const char *fn = "vtg_system_evaluate";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  int rc = vtg__system_rhs(sys, sys->t, sys->q, sys->qd, sys->s, sys->qdd, sys->sdot, fn);
  if (rc) return rc;
  sys->evaluated = 1;
  if (qdd) memcpy(qdd, sys->qdd, sys->m.n_dof * sizeof(double));
  return VTG_OK;
}

int vtg_system_energy(const vtg_system *sys, double *kinetic, double *potential)
{
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "vtg_system_energy: sys is NULL");
  const vtg__model *m = &sys->m;
  size_t n = m->n_dof;
  double T = 0.0, V = 0.0;
  for (size_t i = 0; i < n; ++i) T += 0.5 * m->mass[i] * sys->qd[i] * sys->qd[i];
  /* 1/2 q^T K q - load . q with K the linear parts (w1 is a workspace; the cast keeps the API const) */
  double *w = ((vtg_system *)sys)->w1;
  memset(w, 0, n * sizeof(double));
  vtg__csr_mul_add(&sys->lin, 0, sys->q, w, 1.0);
  dense_mul_add(m, 0, sys->q, w, 1.0);
  for (size_t i = 0; i < n; ++i) V += 0.5 * sys->q[i] * w[i] - m->load[i] * sys->q[i];
  V += vtg__elements_energy(sys, sys->q);
  if (kinetic) *kinetic = T;
  if (potential) *potential = V;
  return VTG_OK;
}

/* ---- highest frequency ---- */

/* y = M^-1/2 K_ref M^-1/2 x (w2 workspace) */
static void scaled_k(vtg_system *sys, const double *x, double *y)
{
  const vtg__model *m = &sys->m;
  size_t n = m->n_dof;
  double *z = sys->w2;
  for (size_t i = 0; i < n; ++i) {
    z[i] = x[i] / sqrt(m->mass[i]);
    y[i] = 0.0;
  }
  vtg__csr_mul_add(&sys->ref, 0, z, y, 1.0);
  vtg__rank1_mul_add(sys, 0, z, y, 1.0);
  dense_mul_add(m, 0, z, y, 1.0);
  for (size_t i = 0; i < n; ++i) y[i] /= sqrt(m->mass[i]);
}

/* Gershgorin: lambda <= max_i sum_j |A_ij|, A = M^-1/2 K_ref M^-1/2 (dense blocks and rank-one hints included),
 * and the largest relaxation rate of the internal states; computed once (the reference matrices never change) */
static void frequency_bound(vtg_system *sys)
{
  if (sys->bound_cached) return;
  const vtg__model *m = &sys->m;
  size_t n = m->n_dof;
  double *rs = sys->w1;
  for (size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (size_t p = sys->ref.rowptr[i]; p < sys->ref.rowptr[i + 1]; ++p)
      s += fabs(sys->ref.k[p]) / sqrt(m->mass[i] * m->mass[sys->ref.col[p]]);
    rs[i] = s;
  }
  for (size_t b = 0; b < m->n_dense; ++b) {
    const vtg__dense *d = &m->dense[b];
    if (!d->k) continue;
    for (size_t r = 0; r < d->rows; ++r)
      for (size_t c = 0; c < d->cols; ++c)
        rs[d->row0 + r] += fabs(d->k[r * d->cols + c]) / sqrt(m->mass[d->row0 + r] * m->mass[d->col0 + c]);
  }
  for (size_t r = 0; r < sys->n_r1; ++r) {
    const vtg__rank1 *t = &sys->r1[r];
    const size_t *idx = sys->r1_idx + t->off;
    const double *g = sys->r1_g + t->off;
    double sg = 0.0; /* sum_j |g_j| / sqrt(m_j) */
    for (size_t i = 0; i < t->len; ++i) sg += fabs(g[i]) / sqrt(m->mass[idx[i]]);
    for (size_t i = 0; i < t->len; ++i) rs[idx[i]] += fabs(t->k * g[i]) / sqrt(m->mass[idx[i]]) * sg;
  }
  double gmax = 0.0;
  for (size_t i = 0; i < n; ++i)
    if (rs[i] > gmax) gmax = rs[i];
  double rmax = 0.0;
  for (size_t e = 0; e < m->n_el; ++e)
    if (m->el[e].rate_max > rmax) rmax = m->el[e].rate_max;
  sys->freq_bound = sqrt(gmax);
  sys->rate_bound = rmax;
  sys->bound_cached = 1;
}

void vtg__system_frequency_bound(vtg_system *sys, double *omega_bound, double *rate_max)
{
  frequency_bound(sys);
  *omega_bound = sys->freq_bound;
  *rate_max = sys->rate_bound;
}

int vtg_system_frequency_estimate(vtg_system *sys, double *omega_max, double *omega_bound, double *rate_max)
{
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "vtg_system_frequency_estimate: sys is NULL");
  frequency_bound(sys);
  if (sys->freq_cached) {
    if (omega_max) *omega_max = sys->freq_est;
    if (omega_bound) *omega_bound = sys->freq_bound;
    if (rate_max) *rate_max = sys->rate_bound;
    return VTG_OK;
  }
  const vtg__model *m = &sys->m;
  size_t n = m->n_dof;
  /* power iteration with the Rayleigh quotient, deterministic start vector */
  double *x = sys->w1, *y = sys->f;
  uint64_t seed = 0x9E3779B97F4A7C15ull;
  double nx = 0.0;
  for (size_t i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    x[i] = ((double)(seed >> 11) / 9007199254740992.0) - 0.5 + 1e-3;
    nx += x[i] * x[i];
  }
  nx = sqrt(nx);
  for (size_t i = 0; i < n; ++i) x[i] /= nx;
  double lam = 0.0;
  int it, converged = 0;
  for (it = 0; it < 3000; ++it) {
    scaled_k(sys, x, y);
    double xy = 0.0, yy = 0.0;
    for (size_t i = 0; i < n; ++i) {
      xy += x[i] * y[i];
      yy += y[i] * y[i];
    }
    double lam_new = xy;
    if (yy == 0.0) {
      lam = 0.0;
      converged = 1;
      break;
    }
    double ny = sqrt(yy);
    for (size_t i = 0; i < n; ++i) x[i] = y[i] / ny;
    if (it > 5 && fabs(lam_new - lam) <= 1e-12 * fabs(lam_new)) {
      lam = lam_new;
      converged = 1;
      break;
    }
    lam = lam_new;
  }
  if (!converged)
    vtg__log(m->ctx, VTG_LOG_INFO,
             "vtg_system_frequency_estimate: power iteration not converged in %d iterations (close top frequencies): "
             "estimate %.6g rad/s (from below), Gershgorin bound %.6g rad/s",
             it, sqrt(fabs(lam)), sys->freq_bound);
  sys->freq_est = sqrt(fabs(lam));
  sys->freq_cached = 1;
  if (omega_max) *omega_max = sys->freq_est;
  if (omega_bound) *omega_bound = sys->freq_bound;
  if (rate_max) *rate_max = sys->rate_bound;
  return VTG_OK;
}
