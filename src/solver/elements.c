/* Force elements between markers (spring-damper, Maxwell damper, piecewise-linear damper and spring,
 * bump stop), torsional spring-damper, the public callback element and private components: their
 * registration in the builder and their evaluation inside a step. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"
#include "solver/profile.h"
#include "solver/system_impl.h"

static const char *dir_name[3] = {"x", "y", "z"};

/* ---- registration ---- */

static int push_element(vtg_system_builder *b, const vtg__element *e, size_t *index)
{
  vtg__model *m = &b->m;
  size_t cap = m->cap_el;
  if (vtg__model_grow(m->ctx, (void **)&m->el, &cap, m->n_el + 1, sizeof(vtg__element))) return VTG_E_NOMEM;
  m->cap_el = cap;
  m->el[m->n_el] = *e;
  if (index) *index = m->n_el;
  m->n_el++;
  m->n_out += e->n_out;
  return VTG_OK;
}

/* Reserve n internal states with initial values s0 (NULL = zeros); returns the first index. */
static int push_states(vtg_system_builder *b, size_t n, const double *s0, size_t *first)
{
  vtg__model *m = &b->m;
  *first = m->n_states;
  if (n == 0) return VTG_OK;
  size_t cap = m->cap_s0;
  if (vtg__model_grow(m->ctx, (void **)&m->s0, &cap, m->n_states + n, sizeof(double))) return VTG_E_NOMEM;
  m->cap_s0 = cap;
  for (size_t i = 0; i < n; ++i) m->s0[m->n_states + i] = s0 ? s0[i] : 0.0;
  m->n_states += n;
  return VTG_OK;
}

/* Common part of the marker elements: name, markers, direction. */
static int marker_element(vtg_system_builder *b, const char *fn, const char *name, const char *ma, const char *mb,
                          int kind, int dir, vtg__element *e)
{
  int rc = vtg__builder_check(b, fn, name, "element");
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = vtg__check_ptr(ctx, ma, fn, "marker_a"))) return rc;
  memset(e, 0, sizeof(*e));
  e->kind = kind;
  e->ma = vtg__model_find_marker(&b->m, ma);
  if (e->ma == VTG__NONE) return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: element '%s': no marker '%s'", fn, name, ma);
  e->mb = VTG__NONE;
  if (mb) {
    e->mb = vtg__model_find_marker(&b->m, mb);
    if (e->mb == VTG__NONE)
      return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: element '%s': no marker '%s'", fn, name, mb);
    if (e->mb == e->ma)
      return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': marker_a and marker_b are both '%s'", fn, name, ma);
  }
  if (dir < 0 || dir > 2)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': direction %d is not VTG_DIR_X/Y/Z (0..2)", fn, name, dir);
  e->dir = dir;
  e->dof_a = e->dof_b = VTG__NONE;
  e->name = vtg__strdup(ctx, name);
  if (!e->name) return VTG_E_NOMEM;
  return VTG_OK;
}

static int check_nonneg(vtg_context *ctx, const char *fn, const char *name, const char *what, double v)
{
  if (!isfinite(v)) return vtg__fail(ctx, VTG_E_NONFINITE, "%s: element '%s': %s is not finite", fn, name, what);
  if (v < 0.0) return vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': %s = %g must be >= 0", fn, name, what, v);
  return VTG_OK;
}

static int check_pos(vtg_context *ctx, const char *fn, const char *name, const char *what, double v)
{
  if (!isfinite(v)) return vtg__fail(ctx, VTG_E_NONFINITE, "%s: element '%s': %s is not finite", fn, name, what);
  if (v <= 0.0) return vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': %s = %g must be > 0", fn, name, what, v);
  return VTG_OK;
}

int vtg_system_builder_add_spring_damper(vtg_system_builder *b, const char *name, const char *marker_a,
                                         const char *marker_b, const double *k, const double *c, const double *f0)
{
  static const char *fn = "vtg_system_builder_add_spring_damper";
  vtg__element e;
  int rc = marker_element(b, fn, name, marker_a, marker_b, VTG__EL_SPRING_DAMPER, 0, &e);
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = vtg__check_ptr(ctx, k, fn, "k")) || (rc = vtg__check_ptr(ctx, c, fn, "c"))) goto fail;
  for (int d = 0; d < 3; ++d) {
    char what[8];
    snprintf(what, sizeof what, "k[%d]", d);
    if ((rc = check_nonneg(ctx, fn, name, what, k[d]))) goto fail;
    snprintf(what, sizeof what, "c[%d]", d);
    if ((rc = check_nonneg(ctx, fn, name, what, c[d]))) goto fail;
    if (f0 && !isfinite(f0[d])) {
      rc = vtg__fail(ctx, VTG_E_NONFINITE, "%s: element '%s': f0[%d] is not finite", fn, name, d);
      goto fail;
    }
    e.k[d] = k[d];
    e.c[d] = c[d];
    e.f0[d] = f0 ? f0[d] : 0.0;
  }
  e.n_out = 3;
  if ((rc = push_element(b, &e, NULL))) goto fail;
  return VTG_OK;
fail:
  vtg__free(e.name);
  return rc;
}

int vtg_system_builder_add_maxwell_damper(vtg_system_builder *b, const char *name, const char *marker_a,
                                          const char *marker_b, int direction, double c, double k_series)
{
  static const char *fn = "vtg_system_builder_add_maxwell_damper";
  vtg__element e;
  int rc = marker_element(b, fn, name, marker_a, marker_b, VTG__EL_MAXWELL, direction, &e);
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = check_pos(ctx, fn, name, "c", c)) || (rc = check_pos(ctx, fn, name, "k_series", k_series))) goto fail;
  e.cd = c;
  e.ks = k_series;
  e.n_out = 2;
  e.n_states = 1;
  e.rate_max = k_series / c;
  if ((rc = push_states(b, 1, NULL, &e.state0))) goto fail;
  if ((rc = push_element(b, &e, NULL))) {
    b->m.n_states--;
    goto fail;
  }
  return VTG_OK;
fail:
  vtg__free(e.name);
  return rc;
}

static int pwl_element(vtg_system_builder *b, const char *fn, int kind, const char *name, const char *ma,
                       const char *mb, int direction, size_t n, const double *x, const double *f)
{
  vtg__element e;
  int rc = marker_element(b, fn, name, ma, mb, kind, direction, &e);
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = vtg__check_ptr(ctx, x, fn, kind == VTG__EL_PWL_SPRING ? "d" : "v")) ||
      (rc = vtg__check_ptr(ctx, f, fn, "f")))
    goto fail;
  if (n < 2) {
    rc = vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': table of %zu points, needs >= 2", fn, name, n);
    goto fail;
  }
  if ((rc = vtg__check_finite_array(ctx, x, n, fn, kind == VTG__EL_PWL_SPRING ? "d" : "v")) ||
      (rc = vtg__check_finite_array(ctx, f, n, fn, "f")))
    goto fail;
  for (size_t i = 1; i < n; ++i)
    if (!(x[i] > x[i - 1])) {
      rc = vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': table abscissae not strictly increasing at %zu (%g <= %g)",
                     fn, name, i, x[i], x[i - 1]);
      goto fail;
    }
  e.tx = vtg__calloc(ctx, n, sizeof(double));
  e.tf = vtg__calloc(ctx, n, sizeof(double));
  if (!e.tx || !e.tf) {
    rc = VTG_E_NOMEM;
    goto fail;
  }
  memcpy(e.tx, x, n * sizeof(double));
  memcpy(e.tf, f, n * sizeof(double));
  e.n_tab = n;
  e.n_out = 1;
  if ((rc = push_element(b, &e, NULL))) goto fail;
  return VTG_OK;
fail:
  vtg__free(e.tx);
  vtg__free(e.tf);
  vtg__free(e.name);
  return rc;
}

int vtg_system_builder_add_pwl_damper(vtg_system_builder *b, const char *name, const char *marker_a,
                                      const char *marker_b, int direction, size_t n, const double *v, const double *f)
{
  return pwl_element(b, "vtg_system_builder_add_pwl_damper", VTG__EL_PWL_DAMPER, name, marker_a, marker_b,
                     direction, n, v, f);
}

int vtg_system_builder_add_pwl_spring(vtg_system_builder *b, const char *name, const char *marker_a,
                                      const char *marker_b, int direction, size_t n, const double *d, const double *f)
{
  return pwl_element(b, "vtg_system_builder_add_pwl_spring", VTG__EL_PWL_SPRING, name, marker_a, marker_b,
                     direction, n, d, f);
}

int vtg_system_builder_add_maxwell_pwl_damper(vtg_system_builder *b, const char *name, const char *marker_a,
                                              const char *marker_b, int direction, size_t n, const double *v,
                                              const double *f, double k_series)
{
  static const char *fn = "vtg_system_builder_add_maxwell_pwl_damper";
  int rc = pwl_element(b, fn, VTG__EL_MAXWELL_PWL, name, marker_a, marker_b, direction, n, v, f);
  if (rc) return rc;
  /* the element was appended by pwl_element: finish it (validate, add the state) or take it back */
  vtg__model *m = &b->m;
  vtg__element *e = &m->el[m->n_el - 1];
  vtg_context *ctx = m->ctx;
  double smin = INFINITY;
  for (size_t i = 1; i < n && !rc; ++i) {
    double sl = (f[i] - f[i - 1]) / (v[i] - v[i - 1]);
    if (!(sl > 0.0))
      rc = vtg__fail(ctx, VTG_E_RANGE, "%s: element '%s': the force must increase with the velocity (segment %zu)", fn,
                     name, i);
    if (sl < smin) smin = sl;
  }
  if (!rc) rc = check_pos(ctx, fn, name, "k_series", k_series);
  if (!rc) rc = push_states(b, 1, NULL, &e->state0);
  if (rc) {
    m->n_el--;
    m->n_out -= e->n_out;
    vtg__free(e->tx);
    vtg__free(e->tf);
    vtg__free(e->name);
    return rc;
  }
  e->ks = k_series;
  e->n_states = 1;
  e->n_out = 2;
  m->n_out += 1;
  e->rate_max = k_series / smin; /* d(edot)/de = -ks / f'(v) */
  return VTG_OK;
}

int vtg_system_builder_add_bump_stop(vtg_system_builder *b, const char *name, const char *marker_a,
                                     const char *marker_b, int direction, double gap, double k)
{
  static const char *fn = "vtg_system_builder_add_bump_stop";
  vtg__element e;
  int rc = marker_element(b, fn, name, marker_a, marker_b, VTG__EL_BUMP_STOP, direction, &e);
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = check_nonneg(ctx, fn, name, "gap", gap)) || (rc = check_pos(ctx, fn, name, "k", k))) goto fail;
  e.gap = gap;
  e.k[0] = k;
  e.n_out = 1;
  if ((rc = push_element(b, &e, NULL))) goto fail;
  return VTG_OK;
fail:
  vtg__free(e.name);
  return rc;
}

int vtg_system_builder_add_torsion(vtg_system_builder *b, const char *name, const char *dof_a, const char *dof_b,
                                   double k, double c, double m0)
{
  static const char *fn = "vtg_system_builder_add_torsion";
  int rc = vtg__builder_check(b, fn, name, "element");
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if ((rc = vtg__check_ptr(ctx, dof_a, fn, "dof_a"))) return rc;
  vtg__element e;
  memset(&e, 0, sizeof e);
  e.kind = VTG__EL_TORSION;
  e.ma = e.mb = VTG__NONE;
  e.dof_a = vtg__model_find_dof(&b->m, dof_a);
  if (e.dof_a == VTG__NONE) return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: element '%s': no DOF '%s'", fn, name, dof_a);
  e.dof_b = VTG__NONE;
  if (dof_b) {
    e.dof_b = vtg__model_find_dof(&b->m, dof_b);
    if (e.dof_b == VTG__NONE)
      return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: element '%s': no DOF '%s'", fn, name, dof_b);
    if (e.dof_b == e.dof_a)
      return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': dof_a and dof_b are both '%s'", fn, name, dof_a);
  }
  if ((rc = check_nonneg(ctx, fn, name, "k", k)) || (rc = check_nonneg(ctx, fn, name, "c", c))) return rc;
  if (!isfinite(m0)) return vtg__fail(ctx, VTG_E_NONFINITE, "%s: element '%s': m0 is not finite", fn, name);
  e.k[0] = k;
  e.c[0] = c;
  e.f0[0] = m0;
  e.n_out = 1;
  e.name = vtg__strdup(ctx, name);
  if (!e.name) return VTG_E_NOMEM;
  if ((rc = push_element(b, &e, NULL))) {
    vtg__free(e.name);
    return rc;
  }
  return VTG_OK;
}

/* Copy n output names/units into the element (names must be unique over the builder's outputs). */
static int copy_outputs(vtg_system_builder *b, const char *fn, vtg__element *e, size_t n, const char *const *names,
                        const char *const *units)
{
  vtg_context *ctx = b->m.ctx;
  e->n_out = n;
  if (n == 0) return VTG_OK;
  if (!names) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': %zu outputs but no names", fn, e->name, n);
  e->out_names = vtg__calloc(ctx, n, sizeof(char *));
  e->out_units = vtg__calloc(ctx, n, sizeof(char *));
  if (!e->out_names || !e->out_units) return VTG_E_NOMEM;
  for (size_t i = 0; i < n; ++i) {
    if (!names[i] || !names[i][0])
      return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': output name %zu is NULL or empty", fn, e->name, i);
    for (size_t j = 0; j < i; ++j)
      if (strcmp(names[j], names[i]) == 0)
        return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': output '%s' named twice", fn, e->name, names[i]);
    for (size_t el = 0; el < b->m.n_el; ++el)
      for (size_t j = 0; j < b->m.el[el].n_out && b->m.el[el].out_names; ++j)
        if (strcmp(b->m.el[el].out_names[j], names[i]) == 0)
          return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': output '%s' already declared by '%s'", fn,
                           e->name, names[i], b->m.el[el].name);
    e->out_names[i] = vtg__strdup(ctx, names[i]);
    e->out_units[i] = vtg__strdup(ctx, units && units[i] ? units[i] : "");
    if (!e->out_names[i] || !e->out_units[i]) return VTG_E_NOMEM;
  }
  return VTG_OK;
}

static void free_outputs(vtg__element *e)
{
  for (size_t i = 0; i < e->n_out; ++i) {
    if (e->out_names) vtg__free(e->out_names[i]);
    if (e->out_units) vtg__free(e->out_units[i]);
  }
  vtg__free(e->out_names);
  vtg__free(e->out_units);
}

int vtg_system_builder_add_callback(vtg_system_builder *b, const char *name, size_t n_dofs, const size_t *dofs,
                                    size_t n_out, const char *const *out_names, const char *const *out_units,
                                    vtg_element_fn fnp, void *user)
{
  static const char *fn = "vtg_system_builder_add_callback";
  int rc = vtg__builder_check(b, fn, name, "element");
  if (rc) return rc;
  vtg_context *ctx = b->m.ctx;
  if (!fnp) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: element '%s': callback fn is NULL", fn, name);
  if (n_dofs == 0) return vtg__fail(ctx, VTG_E_DIM, "%s: element '%s': n_dofs = 0", fn, name);
  if ((rc = vtg__check_ptr(ctx, dofs, fn, "dofs"))) return rc;
  for (size_t i = 0; i < n_dofs; ++i)
    if (dofs[i] >= b->m.n_dof)
      return vtg__fail(ctx, VTG_E_DIM, "%s: element '%s': dofs[%zu] = %zu outside the %zu DOFs", fn, name, i, dofs[i],
                       b->m.n_dof);
  vtg__element e;
  memset(&e, 0, sizeof e);
  e.kind = VTG__EL_CALLBACK;
  e.ma = e.mb = e.dof_a = e.dof_b = VTG__NONE;
  e.fn = fnp;
  e.user = user;
  e.n_dofs = n_dofs;
  e.name = vtg__strdup(ctx, name);
  e.dofs = vtg__calloc(ctx, n_dofs, sizeof(size_t));
  e.wq = vtg__calloc(ctx, n_dofs, sizeof(double));
  e.wqd = vtg__calloc(ctx, n_dofs, sizeof(double));
  e.wf = vtg__calloc(ctx, n_dofs, sizeof(double));
  if (!e.name || !e.dofs || !e.wq || !e.wqd || !e.wf) {
    rc = VTG_E_NOMEM;
    goto fail;
  }
  memcpy(e.dofs, dofs, n_dofs * sizeof(size_t));
  if ((rc = copy_outputs(b, fn, &e, n_out, out_names, out_units))) goto fail;
  if ((rc = push_element(b, &e, NULL))) goto fail;
  return VTG_OK;
fail:
  free_outputs(&e);
  vtg__free(e.name);
  vtg__free(e.dofs);
  vtg__free(e.wq);
  vtg__free(e.wqd);
  vtg__free(e.wf);
  return rc;
}

int vtg__builder_add_component(vtg_system_builder *b, const vtg_component_desc *d, size_t *index)
{
  static const char *fn = "vtg__builder_add_component";
  /* ownership of d->self passes to us at once: destroy it on every failure */
  if (!d) return vtg__fail(b ? b->m.ctx : NULL, VTG_E_INVALID_ARG, "%s: desc is NULL", fn);
  int rc = VTG_OK;
  vtg__element e;
  memset(&e, 0, sizeof e);
  if (!d->ops || !d->ops->eval) {
    rc = vtg__fail(b ? b->m.ctx : NULL, VTG_E_INVALID_ARG, "%s: component '%s': ops or ops->eval is NULL", fn,
                   d->name ? d->name : "(null)");
    goto fail_self;
  }
  if ((rc = vtg__builder_check(b, fn, d->name, "element"))) goto fail_self;
  vtg_context *ctx = b->m.ctx;
  if (!(d->state_rate_max >= 0.0) || !isfinite(d->state_rate_max)) {
    rc = vtg__fail(ctx, VTG_E_RANGE, "%s: component '%s': state_rate_max = %g must be finite and >= 0", fn, d->name,
                   d->state_rate_max);
    goto fail_self;
  }
  if (d->n_states && d->s0 && (rc = vtg__check_finite_array(ctx, d->s0, d->n_states, fn, "s0"))) goto fail_self;
  e.kind = VTG__EL_COMPONENT;
  e.ma = e.mb = e.dof_a = e.dof_b = VTG__NONE;
  e.name = vtg__strdup(ctx, d->name);
  if (!e.name) {
    rc = VTG_E_NOMEM;
    goto fail_self;
  }
  if ((rc = copy_outputs(b, fn, &e, d->n_outputs, d->output_names, d->output_units))) goto fail;
  e.n_states = d->n_states;
  e.rate_max = d->state_rate_max;
  if ((rc = push_states(b, d->n_states, d->s0, &e.state0))) goto fail;
  e.ops = d->ops;
  e.self = d->self;
  if ((rc = push_element(b, &e, index))) {
    b->m.n_states -= d->n_states;
    e.ops = NULL;
    goto fail;
  }
  return VTG_OK;
fail:
  free_outputs(&e);
  vtg__free(e.name);
fail_self:
  if (d->ops && d->ops->destroy) d->ops->destroy(d->self);
  return rc;
}

/* ---- evaluation ---- */

static void marker_kin(const vtg__marker *mk, const double *q, const double *qd, double u[3], double ud[3])
{
  u[0] = u[1] = u[2] = ud[0] = ud[1] = ud[2] = 0.0;
  for (size_t m = 0; m < mk->n; ++m) {
    const double *g = mk->g + 3 * m;
    double x = q[mk->dof[m]], v = qd[mk->dof[m]];
    u[0] += g[0] * x;
    u[1] += g[1] * x;
    u[2] += g[2] * x;
    ud[0] += g[0] * v;
    ud[1] += g[1] * v;
    ud[2] += g[2] * v;
  }
}

/* Generalized forces of a point force F acting at the marker: G^T F. */
static void marker_load(const vtg__marker *mk, const double F[3], double sign, double *f)
{
  for (size_t m = 0; m < mk->n; ++m) {
    const double *g = mk->g + 3 * m;
    f[mk->dof[m]] += sign * (g[0] * F[0] + g[1] * F[1] + g[2] * F[2]);
  }
}

static void rel_kin(const vtg__model *m, const vtg__element *e, const double *q, const double *qd, double d[3],
                    double v[3])
{
  marker_kin(&m->markers[e->ma], q, qd, d, v);
  if (e->mb != VTG__NONE) {
    double ub[3], vb[3];
    marker_kin(&m->markers[e->mb], q, qd, ub, vb);
    for (int i = 0; i < 3; ++i) {
      d[i] -= ub[i];
      v[i] -= vb[i];
    }
  }
}

/* one direction of a marker's displacement (or velocity, with x = qd) */
static double marker_kin1(const vtg__marker *mk, const double *x, int dir)
{
  double u = 0.0;
  const double *g = mk->g + dir;
  for (size_t m = 0; m < mk->n; ++m) u += g[3 * m] * x[mk->dof[m]];
  return u;
}

static double rel_kin1(const vtg__model *m, const vtg__element *e, const double *x)
{
  double u = marker_kin1(&m->markers[e->ma], x, e->dir);
  if (e->mb != VTG__NONE) u -= marker_kin1(&m->markers[e->mb], x, e->dir);
  return u;
}

/* a force F along e->dir acting on marker a (and -F on b) */
static void apply_pair1(const vtg__model *m, const vtg__element *e, double F, double *f)
{
  const vtg__marker *mk = &m->markers[e->ma];
  const double *g = mk->g + e->dir;
  for (size_t k = 0; k < mk->n; ++k) f[mk->dof[k]] += g[3 * k] * F;
  if (e->mb != VTG__NONE) {
    mk = &m->markers[e->mb];
    g = mk->g + e->dir;
    for (size_t k = 0; k < mk->n; ++k) f[mk->dof[k]] -= g[3 * k] * F;
  }
}

static void apply_pair(const vtg__model *m, const vtg__element *e, const double F[3], double *f)
{
  marker_load(&m->markers[e->ma], F, 1.0, f);
  if (e->mb != VTG__NONE) marker_load(&m->markers[e->mb], F, -1.0, f);
}

/* Piecewise-linear interpolation with linear extrapolation by the end segments. */
static double pwl(const double *x, const double *y, size_t n, double xv)
{
  size_t lo = 0, hi = n - 1;
  if (xv <= x[0]) {
    hi = 1;
  } else if (xv >= x[n - 1]) {
    lo = n - 2;
  } else {
    while (hi - lo > 1) { /* bisection: x[lo] <= xv < x[hi] */
      size_t mid = (lo + hi) / 2;
      if (x[mid] <= xv) lo = mid; else hi = mid;
    }
  }
  if (hi != lo + 1) hi = lo + 1;
  return y[lo] + (y[hi] - y[lo]) * (xv - x[lo]) / (x[hi] - x[lo]);
}

/* the loop of vtg__elements_eval below */
static int elements_loop(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                         double *sdot, const char *func);

int vtg__elements_eval(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                       double *sdot, const char *func)
{
  if (!sys->prof_on) return elements_loop(sys, t, q, qd, s, f, sdot, func);
  const double t0 = vtg__profile_now();
  int rc = elements_loop(sys, t, q, qd, s, f, sdot, func);
  sys->prof[3 * sys->m.n_el + 1] += vtg__profile_now() - t0;
  return rc;
}

static int elements_loop(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                         double *sdot, const char *func)
{
  const vtg__model *m = &sys->m;
  double *out = sys->out;
  for (size_t i = 0; i < m->n_el; ++i) {
    vtg__element *e = &m->el[i];
    double d[3], v[3], F[3] = {0, 0, 0};
    double *o = out + e->out0;
    switch (e->kind) {
    case VTG__EL_SPRING_DAMPER:
      rel_kin(m, e, q, qd, d, v);
      for (int k = 0; k < 3; ++k) F[k] = e->f0[k] - e->k[k] * d[k] - e->c[k] * v[k];
      apply_pair(m, e, F, f);
      o[0] = F[0];
      o[1] = F[1];
      o[2] = F[2];
      break;
    case VTG__EL_MAXWELL: {
      /* series spring ks and damper c: F = ks (d - e) = c de/dt (Maxwell element) */
      double x = rel_kin1(m, e, q), stroke = s[e->state0];
      double fs = e->ks * (x - stroke);
      sdot[e->state0] = fs / e->cd;
      apply_pair1(m, e, -fs, f);
      o[0] = -fs;
      o[1] = x - stroke;
      break;
    }
    case VTG__EL_MAXWELL_PWL: {
      /* series spring ks and a nonlinear damper f(v): F = ks (d - e), de/dt = f^-1(F) */
      double x = rel_kin1(m, e, q), stroke = s[e->state0];
      double fs = e->ks * (x - stroke);
      sdot[e->state0] = pwl(e->tf, e->tx, e->n_tab, fs);
      apply_pair1(m, e, -fs, f);
      o[0] = -fs;
      o[1] = x - stroke;
      break;
    }
    case VTG__EL_PWL_DAMPER: {
      double fa = -pwl(e->tx, e->tf, e->n_tab, rel_kin1(m, e, qd));
      apply_pair1(m, e, fa, f);
      o[0] = fa;
      break;
    }
    case VTG__EL_PWL_SPRING: {
      double fa = -pwl(e->tx, e->tf, e->n_tab, rel_kin1(m, e, q));
      apply_pair1(m, e, fa, f);
      o[0] = fa;
      break;
    }
    case VTG__EL_BUMP_STOP: {
      double x = rel_kin1(m, e, q), fb = 0.0;
      if (x > e->gap) fb = e->k[0] * (x - e->gap);
      else if (x < -e->gap) fb = e->k[0] * (x + e->gap);
      apply_pair1(m, e, -fb, f);
      o[0] = -fb;
      break;
    }
    case VTG__EL_TORSION: {
      double th = q[e->dof_a], om = qd[e->dof_a];
      if (e->dof_b != VTG__NONE) {
        th -= q[e->dof_b];
        om -= qd[e->dof_b];
      }
      double mom = e->f0[0] - e->k[0] * th - e->c[0] * om;
      f[e->dof_a] += mom;
      if (e->dof_b != VTG__NONE) f[e->dof_b] -= mom;
      o[0] = mom;
      break;
    }
    case VTG__EL_CALLBACK: {
      for (size_t k = 0; k < e->n_dofs; ++k) {
        e->wq[k] = q[e->dofs[k]];
        e->wqd[k] = qd[e->dofs[k]];
        e->wf[k] = 0.0;
      }
      if (m->ctx) m->ctx->last_error = VTG_OK; /* so that a failure the callback records is told from a stale one */
      int rc = e->fn(e->user, t, e->n_dofs, e->wq, e->wqd, e->wf, e->n_out, e->n_out ? o : NULL);
      if (rc != 0) { /* time and element here, the cause the callback recorded on the context (if any) after it */
        char cause[VTG_MESSAGE_MAX / 2] = "";
        if (m->ctx && m->ctx->last_error != VTG_OK) snprintf(cause, sizeof cause, ": %.250s", m->ctx->message);
        return vtg__fail(m->ctx, VTG_E_NUMERIC, "%s: callback element '%s' returned %d at t = %.9g s%s", func, e->name,
                         rc, t, cause);
      }
      for (size_t k = 0; k < e->n_dofs; ++k) f[e->dofs[k]] += e->wf[k];
      break;
    }
    case VTG__EL_COMPONENT: {
      vtg_component_eval ev;
      ev.t = t;
      ev.n_dof = m->n_dof;
      ev.q = q;
      ev.qd = qd;
      ev.s = e->n_states ? s + e->state0 : NULL;
      ev.f = f;
      ev.sdot = e->n_states ? sdot + e->state0 : NULL;
      ev.out = e->n_out ? o : NULL;
      /* a component records its own message; if it returns a failure without one, name it here */
      int before = m->ctx->last_error;
      m->ctx->last_error = VTG_OK;
      const double t0 = sys->prof_on ? vtg__profile_now() : 0.0;
      int rc = e->ops->eval(e->self, m->ctx, &ev);
      if (sys->prof_on) sys->prof[3 * i] += vtg__profile_now() - t0;
      if (rc != VTG_OK) {
        if (m->ctx->last_error == VTG_OK)
          vtg__fail(m->ctx, rc, "%s: component '%s' failed (status %d) at t = %.9g s", func, e->name, rc, t);
        return rc;
      }
      m->ctx->last_error = before;
      break;
    }
    default:
      break;
    }
  }
  return VTG_OK;
}

int vtg__system_commit(vtg_system *sys, const char *func)
{
  const vtg__model *m = &sys->m;
  for (size_t i = 0; i < m->n_el; ++i) {
    vtg__element *e = &m->el[i];
    if (e->kind != VTG__EL_COMPONENT || !e->ops->commit) continue;
    vtg_component_eval ev;
    memset(&ev, 0, sizeof ev);
    ev.t = sys->t;
    ev.n_dof = m->n_dof;
    ev.q = sys->q;
    ev.qd = sys->qd;
    ev.s = e->n_states ? sys->s + e->state0 : NULL;
    ev.out = e->n_out ? sys->out + e->out0 : NULL;
    int before = m->ctx->last_error;
    m->ctx->last_error = VTG_OK;
    const double t0 = sys->prof_on ? vtg__profile_now() : 0.0;
    int rc = e->ops->commit(e->self, m->ctx, &ev);
    if (sys->prof_on) sys->prof[3 * i + 2] += vtg__profile_now() - t0;
    if (rc != VTG_OK) {
      if (m->ctx->last_error == VTG_OK)
        vtg__fail(m->ctx, rc, "%s: component '%s' commit failed (status %d) at t = %.9g s", func, e->name, rc, sys->t);
      return rc;
    }
    m->ctx->last_error = before;
  }
  return VTG_OK;
}

double vtg__elements_energy(const vtg_system *sys, const double *q)
{
  const vtg__model *m = &sys->m;
  double zero[3] = {0, 0, 0}, v[3], d[3], en = 0.0;
  (void)zero;
  for (size_t i = 0; i < m->n_el; ++i) {
    const vtg__element *e = &m->el[i];
    switch (e->kind) {
    case VTG__EL_SPRING_DAMPER:
      rel_kin(m, e, q, q, d, v);
      for (int k = 0; k < 3; ++k) en += 0.5 * e->k[k] * d[k] * d[k] - e->f0[k] * d[k];
      break;
    case VTG__EL_MAXWELL:
    case VTG__EL_MAXWELL_PWL: {
      rel_kin(m, e, q, q, d, v);
      double x = d[e->dir] - sys->s[e->state0];
      en += 0.5 * e->ks * x * x;
      break;
    }
    case VTG__EL_BUMP_STOP: {
      rel_kin(m, e, q, q, d, v);
      double x = fabs(d[e->dir]) - e->gap;
      if (x > 0) en += 0.5 * e->k[0] * x * x;
      break;
    }
    case VTG__EL_TORSION: {
      double th = q[e->dof_a] - (e->dof_b != VTG__NONE ? q[e->dof_b] : 0.0);
      en += 0.5 * e->k[0] * th * th - e->f0[0] * th;
      break;
    }
    default:
      break;
    }
  }
  return en;
}

/* K += k g g^T, C += c g g^T with g = row `dir` of (marker a map - marker b map). */
static int add_marker_term(const vtg__model *m, const vtg__element *e, int dir, double k, double c,
                           int (*add)(void *, size_t, const size_t *, const double *, double, double), void *user)
{
  if (k == 0.0 && c == 0.0) return VTG_OK;
  const vtg__marker *ma = &m->markers[e->ma];
  const vtg__marker *mb = e->mb != VTG__NONE ? &m->markers[e->mb] : NULL;
  size_t na = ma->n, nb = mb ? mb->n : 0, len = 0;
  size_t *idx = vtg__calloc(m->ctx, na + nb + 1, sizeof(size_t));
  double *g = vtg__calloc(m->ctx, na + nb + 1, sizeof(double));
  int rc = VTG_OK;
  if (!idx || !g) rc = VTG_E_NOMEM;
  for (size_t r = 0; r < na + nb && !rc; ++r) {
    double gr = r < na ? ma->g[3 * r + dir] : -mb->g[3 * (r - na) + dir];
    if (gr == 0.0) continue;
    idx[len] = r < na ? ma->dof[r] : mb->dof[r - na];
    g[len++] = gr;
  }
  if (!rc && len) rc = add(user, len, idx, g, k, c);
  vtg__free(idx);
  vtg__free(g);
  return rc;
}

static double max_slope(const double *x, const double *y, size_t n)
{
  double s = 0.0;
  for (size_t i = 1; i < n; ++i) {
    double sl = fabs((y[i] - y[i - 1]) / (x[i] - x[i - 1]));
    if (sl > s) s = sl;
  }
  return s;
}

int vtg__elements_reference(const vtg__model *m,
                            int (*add)(void *, size_t, const size_t *, const double *, double, double), void *user)
{
  int rc = VTG_OK;
  for (size_t i = 0; i < m->n_el && !rc; ++i) {
    const vtg__element *e = &m->el[i];
    switch (e->kind) {
    case VTG__EL_SPRING_DAMPER:
      for (int d = 0; d < 3 && !rc; ++d) rc = add_marker_term(m, e, d, e->k[d], e->c[d], add, user);
      break;
    case VTG__EL_MAXWELL: /* at high frequency the series spring acts alone */
    case VTG__EL_MAXWELL_PWL:
      rc = add_marker_term(m, e, e->dir, e->ks, 0.0, add, user);
      break;
    case VTG__EL_PWL_DAMPER:
      rc = add_marker_term(m, e, e->dir, 0.0, max_slope(e->tx, e->tf, e->n_tab), add, user);
      break;
    case VTG__EL_PWL_SPRING:
      rc = add_marker_term(m, e, e->dir, max_slope(e->tx, e->tf, e->n_tab), 0.0, add, user);
      break;
    case VTG__EL_BUMP_STOP:
      rc = add_marker_term(m, e, e->dir, e->k[0], 0.0, add, user);
      break;
    case VTG__EL_TORSION: {
      size_t idx[2] = {e->dof_a, e->dof_b};
      double g[2] = {1.0, -1.0};
      rc = add(user, e->dof_b != VTG__NONE ? 2 : 1, idx, g, e->k[0], e->c[0]);
      break;
    }
    default:
      break;
    }
  }
  return rc;
}

const char *vtg__element_kind_name(int kind)
{
  switch (kind) {
  case VTG__EL_SPRING_DAMPER: return "spring_damper";
  case VTG__EL_MAXWELL: return "maxwell";
  case VTG__EL_PWL_DAMPER: return "pwl_damper";
  case VTG__EL_PWL_SPRING: return "pwl_spring";
  case VTG__EL_BUMP_STOP: return "bump_stop";
  case VTG__EL_TORSION: return "torsion";
  case VTG__EL_CALLBACK: return "callback";
  case VTG__EL_MAXWELL_PWL: return "maxwell_pwl";
  default: return "component";
  }
}

const char *vtg__dir_name(int d) { return d >= 0 && d < 3 ? dir_name[d] : "?"; }
