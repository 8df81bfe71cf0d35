/* Fixed-step integrators: Zhai's explicit two-step method, Newmark-beta with an iteration on the
 * nonlinear forces, classical RK4. docs/solver.md. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_poly.h>

#include "core/clones.h"
#include "core/internal.h"
#include "params/param_def.h"
#include "solver/anderson.h"
#include "solver/newmark_matrix.h"
#include "solver/system_impl.h"
#include "vtgear/integrator.h"
#include "vtgear/output.h"

struct vtg_integrator {
  vtg_context *ctx;
  vtg_system *sys;
  int kind;
  double dt, psi, phi, gamma, beta, tol;
  size_t max_iter;
  int ready;        /* sys->qdd, sys->sdot hold the rhs of the current state */
  int have_hist;    /* Zhai: a_prev, sd_prev valid; Newmark: a_prev valid */
  uint64_t version; /* sys->state_version when ready was set */
  double t0;        /* time at the last restart */
  size_t k;         /* steps since the last restart */
  size_t steps, last_iter, max_iter_seen;
  size_t n, ns;
  double *qn, *vn, *an, *sn, *sdn; /* new state */
  double *a_prev, *sd_prev;        /* Zhai history; Newmark: the previous step's acceleration (predictor) */
  vtg__nm_matrix *nm;              /* Newmark effective matrix, LU factors of its blocks */
  vtg__anderson *aa;               /* Newmark: Anderson acceleration of the iteration */
  size_t stalled;                  /* Newmark steps accepted at the force evaluation's resolution */
  double *qp, *vp, *r, *sdk, *kdiag, *cdiag;
  double *kq[4], *kv[4], *ks[4];   /* RK4 stages */
};

/* ---- Zhai's stability limit ---- */

/* Spectral radius of Zhai's amplification matrix for the undamped SDOF x'' = -w^2 x at W = w dt.
 * State (x_n, v_n dt, a_{n-1} dt^2) (Zhai 1996, eqs. for X_{n+1}, V_{n+1}; docs/solver.md, Integrators). */
static double zhai_rho(double W, double psi, double phi)
{
  double W2 = W * W;
  double A[3][3] = {{1.0 - (0.5 + psi) * W2, 1.0, -psi}, {-(1.0 + phi) * W2, 1.0, -phi}, {-W2, 0.0, 0.0}};
  double tr = A[0][0] + A[1][1] + A[2][2];
  double m2 = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) + (A[0][0] * A[2][2] - A[0][2] * A[2][0]) +
              (A[1][1] * A[2][2] - A[1][2] * A[2][1]);
  double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
               A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  gsl_complex z[3];
  gsl_poly_complex_solve_cubic(-tr, m2, -det, &z[0], &z[1], &z[2]);
  double r = 0.0;
  for (int i = 0; i < 3; ++i) {
    double a = gsl_complex_abs(z[i]);
    if (a > r) r = a;
  }
  return r;
}

double vtg_integrator_zhai_limit(double psi, double phi)
{
  if (!(psi >= 0.0 && psi <= 1.0 && phi >= 0.0 && phi <= 1.0)) return NAN;
  const double thr = 1.0 + 1e-6;
  double lo = 0.0, hi = -1.0;
  for (double W = 1e-3; W <= 20.0; W += 1e-3) {
    if (zhai_rho(W, psi, phi) > thr) {
      hi = W;
      break;
    }
    lo = W;
  }
  if (hi < 0.0) return 20.0;
  for (int i = 0; i < 60; ++i) {
    double mid = 0.5 * (lo + hi);
    if (zhai_rho(mid, psi, phi) > thr) hi = mid; else lo = mid;
  }
  return lo;
}

/* ---- create / destroy ---- */

void vtg_integrator_destroy(vtg_integrator *it)
{
  if (!it) return;
  double **bufs[] = {&it->qn, &it->vn, &it->an, &it->sn, &it->sdn, &it->a_prev, &it->sd_prev,
                     &it->qp, &it->vp, &it->r, &it->sdk, &it->kdiag, &it->cdiag};
  for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; ++i) vtg__free(*bufs[i]);
  for (int s = 0; s < 4; ++s) {
    vtg__free(it->kq[s]);
    vtg__free(it->kv[s]);
    vtg__free(it->ks[s]);
  }
  vtg__nm_matrix_destroy(it->nm);
  vtg__anderson_destroy(it->aa);
  vtg__free(it);
}

static int stability_check(vtg_integrator *it, int mode)
{
  static const char *fn = "vtg_integrator_create";
  double w_est = 0.0, w_bound, rate;
  vtg__system_frequency_bound(it->sys, &w_bound, &rate);
  double lim = vtg_integrator_zhai_limit(it->psi, it->phi);
  double rate_lim = 2.0 / (1.0 + 2.0 * it->phi); /* two-step state update, real negative eigenvalue */
  int bad_r = rate * it->dt > rate_lim;
  const int bound_ok = w_bound * it->dt <= lim; /* the upper bound proves the step stable: no power iteration */
  if (bound_ok && !bad_r) {
    vtg__log(it->ctx, VTG_LOG_INFO, "%s: Zhai stable step: omega_max <= %.6g rad/s (Gershgorin bound), dt = %.6g s, "
                                    "omega*dt <= %.4g < %.4g",
             fn, w_bound, it->dt, w_bound * it->dt, lim);
    return VTG_OK;
  }
  if (!bound_ok) {
    int rc = vtg_system_frequency_estimate(it->sys, &w_est, &w_bound, &rate);
    if (rc) return rc;
  }
  int bad_w = !bound_ok && w_est * it->dt > lim;
  if (!bad_w && !bad_r) {
    vtg__log(it->ctx, VTG_LOG_INFO, "%s: Zhai stable step: omega_max ~ %.6g rad/s (bound %.6g), dt = %.6g s, "
                                    "omega*dt = %.4g < %.4g",
             fn, w_est, w_bound, it->dt, w_est * it->dt, lim);
    return VTG_OK;
  }
  char msg[400];
  if (bad_w)
    snprintf(msg, sizeof msg,
             "%s: solver.dt = %.6g s exceeds Zhai's stable step %.6g s (estimated omega_max = %.6g rad/s, "
             "omega_max*dt = %.4g > %.4g for psi = %g, phi = %g)",
             fn, it->dt, lim / w_est, w_est, w_est * it->dt, lim, it->psi, it->phi);
  else
    snprintf(msg, sizeof msg,
             "%s: solver.dt = %.6g s exceeds the stable step %.6g s of the internal states (rate %.6g 1/s, "
             "rate*dt = %.4g > %.4g)",
             fn, it->dt, rate_lim / rate, rate, rate * it->dt, rate_lim);
  if (mode == 0) return vtg__fail(it->ctx, VTG_E_UNSTABLE, "%s", msg);
  vtg__log(it->ctx, VTG_LOG_WARNING, "%s", msg);
  return VTG_OK;
}

/* Depth of the Anderson history of the Newmark iteration (anderson.c): the couplings that S lacks (the slab
 * track's wheel-rail contacts, 8 of them) make a few directions of the plain iteration diverge; measured on
 * the default case (docs/solver.md). An algorithmic constant, not a physical parameter. */
#define NM_ANDERSON_DEPTH 8

/* S = M + gamma dt C_ref + beta dt^2 K_ref, factorised once in its connected blocks (newmark_matrix.c) */
static int newmark_matrix(vtg_integrator *it)
{
  static const char *fn = "vtg_integrator_create";
  int rc = vtg__nm_matrix_create(it->sys, it->gamma * it->dt, it->beta * it->dt * it->dt, it->kdiag, it->cdiag, fn,
                                 &it->nm);
  if (!rc) rc = vtg__anderson_create(it->ctx, it->n, NM_ANDERSON_DEPTH, it->sys->m.mass, &it->aa);
  if (rc) return rc;
  size_t nb, nd, big, ns;
  vtg__nm_matrix_shape(it->nm, &nb, &nd, &big, &ns);
  vtg__log(it->ctx, VTG_LOG_INFO, "%s: Newmark effective matrix of %zu DOFs: %zu coupled blocks with %zu DOFs (largest "
                                  "%zu), %zu single DOFs",
           fn, it->n, nb, nd, big, ns);
  return VTG_OK;
}

int vtg_integrator_create(vtg_context *ctx, const vtg_params *params, vtg_system *sys, vtg_integrator **out)
{
  static const char *fn = "vtg_integrator_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, ctx, fn, "ctx");
  if (!rc) rc = vtg__check_ptr(ctx, params, fn, "params");
  if (!rc) rc = vtg__check_ptr(ctx, sys, fn, "sys");
  if (!rc) rc = vtg__check_ptr(ctx, out, fn, "out");
  if (rc) return rc;
  if (sys->m.ctx != ctx)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: ctx is not the context the system was built with", fn);
  vtg__gsl_quiet();
  double kind, dt, psi, phi, gam, beta, tol, maxit, check;
  if ((rc = vtg__param_get(params, "solver.integrator", &kind)) || (rc = vtg__param_get(params, "solver.dt", &dt)) ||
      (rc = vtg__param_get(params, "solver.zhai_psi", &psi)) || (rc = vtg__param_get(params, "solver.zhai_phi", &phi)) ||
      (rc = vtg__param_get(params, "solver.newmark_gamma", &gam)) ||
      (rc = vtg__param_get(params, "solver.newmark_beta", &beta)) ||
      (rc = vtg__param_get(params, "solver.newmark_tol", &tol)) ||
      (rc = vtg__param_get(params, "solver.newmark_max_iter", &maxit)) ||
      (rc = vtg__param_get(params, "solver.stability_check", &check)))
    return rc;
  vtg_integrator *it = vtg__calloc(ctx, 1, sizeof(*it));
  if (!it) return VTG_E_NOMEM;
  it->ctx = ctx;
  it->sys = sys;
  it->kind = (int)kind;
  it->dt = dt;
  it->psi = psi;
  it->phi = phi;
  it->gamma = gam;
  it->beta = beta;
  it->tol = tol;
  it->max_iter = (size_t)maxit;
  it->n = sys->m.n_dof;
  it->ns = sys->m.n_states;
  size_t n = it->n, ns = it->ns + 1;
  it->qn = vtg__calloc(ctx, n, sizeof(double));
  it->vn = vtg__calloc(ctx, n, sizeof(double));
  it->an = vtg__calloc(ctx, n, sizeof(double));
  it->sn = vtg__calloc(ctx, ns, sizeof(double));
  it->sdn = vtg__calloc(ctx, ns, sizeof(double));
  if (!it->qn || !it->vn || !it->an || !it->sn || !it->sdn) rc = VTG_E_NOMEM;
  if (!rc && it->kind == VTG_INTEGRATOR_ZHAI) {
    it->a_prev = vtg__calloc(ctx, n, sizeof(double));
    it->sd_prev = vtg__calloc(ctx, ns, sizeof(double));
    if (!it->a_prev || !it->sd_prev) rc = VTG_E_NOMEM;
    if (!rc && check < 2.0) rc = stability_check(it, (int)check);
  } else if (!rc && it->kind == VTG_INTEGRATOR_NEWMARK) {
    it->qp = vtg__calloc(ctx, n, sizeof(double));
    it->vp = vtg__calloc(ctx, n, sizeof(double));
    it->r = vtg__calloc(ctx, n, sizeof(double));
    it->sdk = vtg__calloc(ctx, ns, sizeof(double));
    it->kdiag = vtg__calloc(ctx, n, sizeof(double));
    it->cdiag = vtg__calloc(ctx, n, sizeof(double));
    it->a_prev = vtg__calloc(ctx, n, sizeof(double));
    if (!it->qp || !it->vp || !it->r || !it->sdk || !it->kdiag || !it->cdiag || !it->a_prev) rc = VTG_E_NOMEM;
    if (!rc) rc = newmark_matrix(it);
  } else if (!rc) {
    for (int s = 0; s < 4 && !rc; ++s) {
      it->kq[s] = vtg__calloc(ctx, n, sizeof(double));
      it->kv[s] = vtg__calloc(ctx, n, sizeof(double));
      it->ks[s] = vtg__calloc(ctx, ns, sizeof(double));
      if (!it->kq[s] || !it->kv[s] || !it->ks[s]) rc = VTG_E_NOMEM;
    }
  }
  if (rc) {
    vtg_integrator_destroy(it);
    return rc;
  }
  *out = it;
  return VTG_OK;
}

int vtg_integrator_kind(const vtg_integrator *it) { return it ? it->kind : -1; }
double vtg_integrator_dt(const vtg_integrator *it) { return it ? it->dt : NAN; }
void vtg_integrator_restart(vtg_integrator *it)
{
  if (it) it->ready = 0;
}
size_t vtg_integrator_last_iterations(const vtg_integrator *it) { return it ? it->last_iter : 0; }
size_t vtg_integrator_max_iterations(const vtg_integrator *it) { return it ? it->max_iter_seen : 0; }
size_t vtg_integrator_step_count(const vtg_integrator *it) { return it ? it->steps : 0; }

/* ---- steps ---- */

/* Make sys->qdd / sys->sdot describe the current state (after creation, restart or set_state). */
static int ensure_ready(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  if (it->ready && it->version == sys->state_version) return VTG_OK;
  int rc = vtg__system_rhs(sys, sys->t, sys->q, sys->qd, sys->s, sys->qdd, sys->sdot, fn);
  if (!rc && it->kind == VTG_INTEGRATOR_ZHAI)
    rc = vtg__system_implicit(sys, sys->t, sys->q, sys->qd, it->dt, sys->qdd, fn);
  if (rc) return rc;
  sys->evaluated = 1;
  it->ready = 1;
  it->have_hist = 0;
  it->version = sys->state_version;
  it->t0 = sys->t;
  it->k = 0;
  return VTG_OK;
}

/* The end of every accepted step: the internal states from sn, sdn, the step count and time, and the
 * components' commit of the accepted state. q, qd, qdd are already the system's. */
static int finish_step(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  const size_t ns = it->ns;
  if (ns) {
    memcpy(sys->s, it->sn, ns * sizeof(double));
    memcpy(sys->sdot, it->sdn, ns * sizeof(double));
  }
  it->k++;
  it->steps++;
  sys->t = it->t0 + (double)it->k * it->dt;
  sys->evaluated = 1;
  return vtg__system_commit(sys, fn);
}

/* Accept the new state held in qn, vn, an, sn, sdn. */
static int accept(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  const size_t n = it->n;
  memcpy(sys->q, it->qn, n * sizeof(double));
  memcpy(sys->qd, it->vn, n * sizeof(double));
  memcpy(sys->qdd, it->an, n * sizeof(double));
  return finish_step(it, fn);
}

/* The predictor of zhai_step below, X_{n+1} and V_{n+1}, element-wise (compiled for AVX2 and baseline x86-64,
 * the same numbers either way: src/core/clones.h, docs/performance.md). */
VTG__CLONES static void zhai_predict(size_t n, const double *restrict q, const double *restrict v,
                                     const double *restrict a, const double *restrict ap, double dt, double ca,
                                     double cp, double da, double dp, double *restrict qn, double *restrict vn)
{
  for (size_t i = 0; i < n; ++i) {
    qn[i] = q[i] + v[i] * dt + (ca * a[i] - cp * ap[i]);
    vn[i] = v[i] + (da * a[i] - dp * ap[i]);
  }
}

/* Zhai W.M., IJNME 39 (1996) 4199-4214 (docs/solver.md, Integrators):
 *   X_{n+1} = X_n + V_n dt + (1/2 + psi) A_n dt^2 - psi A_{n-1} dt^2
 *   V_{n+1} = V_n + (1 + phi) A_n dt - phi A_{n-1} dt
 *   A_{n+1} = M^-1 F(t_{n+1}, X_{n+1}, V_{n+1})
 * self-starting with psi = phi = 0 on the first step. Internal states follow the velocity formula. */
static int zhai_step(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  size_t n = it->n, ns = it->ns, i;
  double dt = it->dt, dt2 = dt * dt;
  double psi = it->have_hist ? it->psi : 0.0, phi = it->have_hist ? it->phi : 0.0;
  const double *q = sys->q, *v = sys->qd, *a = sys->qdd, *ap = it->a_prev;
  if (it->have_hist) {
    /* coefficients hoisted out of the loop (same formulas) */
    const double ca = (0.5 + psi) * dt2, cp = psi * dt2, da = (1.0 + phi) * dt, dp = phi * dt;
    zhai_predict(n, q, v, a, ap, dt, ca, cp, da, dp, it->qn, it->vn);
    for (i = 0; i < ns; ++i) it->sn[i] = sys->s[i] + ((1.0 + phi) * sys->sdot[i] - phi * it->sd_prev[i]) * dt;
  } else {
    for (i = 0; i < n; ++i) {
      it->qn[i] = q[i] + v[i] * dt + 0.5 * a[i] * dt2;
      it->vn[i] = v[i] + a[i] * dt;
    }
    for (i = 0; i < ns; ++i) it->sn[i] = sys->s[i] + sys->sdot[i] * dt;
  }
  double t1 = it->t0 + (double)(it->k + 1) * dt;
  int rc = vtg__system_rhs(sys, t1, it->qn, it->vn, it->sn, it->an, it->sdn, fn);
  /* stiff damping inside components treated linearly-implicitly (docs/timestep.md §8) */
  if (!rc) rc = vtg__system_implicit(sys, t1, it->qn, it->vn, dt, it->an, fn);
  if (rc) return rc;
  if (ns) memcpy(it->sd_prev, sys->sdot, ns * sizeof(double));
  it->have_hist = 1;
  it->last_iter = 1;
  /* accept by exchanging buffers instead of copying n-vectors four times (docs/performance.md): the old
   * acceleration becomes A_{n-1}, the new state the system's. Every buffer has n doubles from vtg__calloc
   * and is freed by whichever object holds it at the end; nothing keeps these pointers across calls. */
  double *old_a = sys->qdd, *tmp = sys->q;
  sys->qdd = it->an;
  it->an = it->a_prev;
  it->a_prev = old_a;
  sys->q = it->qn;
  it->qn = tmp;
  tmp = sys->qd;
  sys->qd = it->vn;
  it->vn = tmp;
  return finish_step(it, fn);
}

/* Newmark-beta in acceleration form with a Newton-like iteration on the nonlinear forces:
 *   q = q_p + beta dt^2 a,  v = v_p + gamma dt a,  R(a) = F(t_{n+1}, q, v, s) - M a
 *   S da = R,  S = M + gamma dt C_ref + beta dt^2 K_ref (constant, factorised once in blocks)
 * and the iterates a + da combined by Anderson acceleration (anderson.c), which converges also where
 * couplings missing from S make a few directions of the plain iteration diverge (the slab track's
 * wheel-rail contacts declare no stiffness: docs/solver.md).
 * Internal states: trapezoidal rule, fixed-point within the same iteration. Converged when
 * |da|_inf <= tol max(|a|_inf, 1e-6 a_scale) and the state update changed by <= tol max(|s|_inf,
 * dt |sdot|_inf). Also accepted (counted in it->stalled) when for two iterations in a row the correction has
 * not fallen below half the smallest one before it, while already below sqrt(tol) of the same scales:
 * the iteration then cycles at the resolution of the force evaluation itself (e.g. a mesh force computed
 * from absolute angles omega t + q, whose last bit moves the acceleration by ~1e-6 rad/s^2 against a
 * tolerance of 1e-8 |a|, docs/solver.md), which no further iteration can improve. */
static int newmark_step(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  const vtg__model *m = &sys->m;
  size_t n = it->n, ns = it->ns, i;
  double dt = it->dt, b = it->beta * dt * dt, g = it->gamma * dt;
  const double *q = sys->q, *v = sys->qd, *a0 = sys->qdd;
  double ascale = 0.0;
  for (i = 0; i < n; ++i) {
    it->qp[i] = q[i] + dt * v[i] + dt * dt * (0.5 - it->beta) * a0[i];
    it->vp[i] = v[i] + dt * (1.0 - it->gamma) * a0[i];
    /* start of the iteration: the acceleration extrapolated linearly from the last two steps (any start
     * converges to the same solution; this one is O(dt^2) from it instead of O(dt)) */
    it->an[i] = it->have_hist ? 2.0 * a0[i] - it->a_prev[i] : a0[i];
    double sc = (fabs(m->load[i]) + fabs(it->kdiag[i] * q[i]) + fabs(it->cdiag[i] * v[i])) / m->mass[i];
    if (sc > ascale) ascale = sc;
  }
  for (i = 0; i < ns; ++i) it->sdk[i] = sys->sdot[i];
  double t1 = it->t0 + (double)(it->k + 1) * dt;
  int rc;
  size_t iter;
  const double tol_stall = sqrt(it->tol);
  vtg__anderson_reset(it->aa);
  double da = 0.0, amax = 0.0, best = INFINITY, best_prev = INFINITY, da_prev = INFINITY;
  for (iter = 1; iter <= it->max_iter; ++iter) {
    for (i = 0; i < n; ++i) {
      it->qn[i] = it->qp[i] + b * it->an[i];
      it->vn[i] = it->vp[i] + g * it->an[i];
    }
    for (i = 0; i < ns; ++i) it->sn[i] = sys->s[i] + 0.5 * dt * (sys->sdot[i] + it->sdk[i]);
    rc = vtg__system_force(sys, t1, it->qn, it->vn, it->sn, it->r, it->sdn, fn);
    if (rc) return rc;
    for (i = 0; i < n; ++i) it->r[i] -= m->mass[i] * it->an[i];
    vtg__nm_matrix_solve(it->nm, it->r);
    da = 0.0;
    amax = 0.0;
    int bad = 0;
    for (i = 0; i < n; ++i) { /* judged at the plain update a + da */
      double a1 = it->an[i] + it->r[i];
      bad |= !isfinite(a1);
      if (fabs(it->r[i]) > da) da = fabs(it->r[i]);
      if (fabs(a1) > amax) amax = fabs(a1);
    }
    double ds = 0.0, smax = 0.0;
    for (i = 0; i < ns; ++i) {
      double d = 0.5 * dt * fabs(it->sdn[i] - it->sdk[i]);
      bad |= !isfinite(it->sdn[i]);
      if (d > ds) ds = d;
      double sa = fabs(it->sn[i]), sr = dt * fabs(it->sdn[i]); /* |s| or its change over the step */
      if (sa > smax) smax = sa;
      if (sr > smax) smax = sr;
      it->sdk[i] = it->sdn[i];
    }
    if (bad) {
      for (i = 0; i < n; ++i)
        if (!isfinite(it->an[i] + it->r[i]))
          return vtg__fail(it->ctx, VTG_E_NONFINITE, "%s: non-finite acceleration of DOF '%s' (index %zu) at t = %.9g s "
                                                     "(Newmark iteration %zu)",
                           fn, m->dof_name[i], i, t1, iter);
      return vtg__fail(it->ctx, VTG_E_NONFINITE, "%s: non-finite internal state rate at t = %.9g s", fn, t1);
    }
    double amax_ref = amax > 1e-6 * ascale ? amax : 1e-6 * ascale;
    int done = da <= it->tol * amax_ref && ds <= it->tol * smax;
    if (!done && iter >= 4 && da >= 0.5 * best && da_prev >= 0.5 * best_prev && da <= tol_stall * amax_ref &&
        ds <= tol_stall * smax) {
      done = 1;
      if (it->stalled++ == 0)
        vtg__log(it->ctx, VTG_LOG_INFO, "%s: Newmark iteration at the resolution of the forces at t = %.9g s: |da| = "
                                        "%.3g after %zu iterations (|a| = %.3g, solver.newmark_tol = %.3g); accepted "
                                        "below sqrt(tol)",
                 fn, t1, da, iter, amax, it->tol);
    }
    if (done) {
      for (i = 0; i < n; ++i) it->an[i] += it->r[i];
      break;
    }
    vtg__anderson_update(it->aa, it->an, it->r); /* a + da, or its Anderson extrapolation once there is history */
    best_prev = best;
    if (da < best) best = da;
    da_prev = da;
  }
  if (iter > it->max_iter)
    return vtg__fail(it->ctx, VTG_E_NUMERIC,
                     "%s: Newmark iteration did not converge at t = %.9g s in %zu iterations (|da| = %.3g, |a| = %.3g, "
                     "solver.newmark_tol = %.3g); reduce solver.dt or declare stiffness hints",
                     fn, t1, it->max_iter, da, amax, it->tol);
  for (i = 0; i < n; ++i) {
    it->qn[i] = it->qp[i] + b * it->an[i];
    it->vn[i] = it->vp[i] + g * it->an[i];
  }
  for (i = 0; i < ns; ++i) it->sn[i] = sys->s[i] + 0.5 * dt * (sys->sdot[i] + it->sdk[i]);
  /* sdn already holds the last rates */
  memcpy(it->a_prev, sys->qdd, n * sizeof(double));
  it->have_hist = 1;
  it->last_iter = iter;
  if (iter > it->max_iter_seen) it->max_iter_seen = iter;
  return accept(it, fn);
}

/* Classical fourth-order Runge-Kutta on y = (q, v, s), y' = (v, M^-1 F, g). */
static int rk4_step(vtg_integrator *it, const char *fn)
{
  vtg_system *sys = it->sys;
  size_t n = it->n, ns = it->ns, i;
  double dt = it->dt, t = it->t0 + (double)it->k * dt;
  const double *q = sys->q, *v = sys->qd, *s = sys->s;
  /* stage 1 from the current evaluation */
  memcpy(it->kq[0], v, n * sizeof(double));
  memcpy(it->kv[0], sys->qdd, n * sizeof(double));
  if (ns) memcpy(it->ks[0], sys->sdot, ns * sizeof(double));
  static const double c[3] = {0.5, 0.5, 1.0};
  for (int st = 1; st < 4; ++st) {
    double h = c[st - 1] * dt;
    for (i = 0; i < n; ++i) {
      it->qn[i] = q[i] + h * it->kq[st - 1][i];
      it->vn[i] = v[i] + h * it->kv[st - 1][i];
    }
    for (i = 0; i < ns; ++i) it->sn[i] = s[i] + h * it->ks[st - 1][i];
    memcpy(it->kq[st], it->vn, n * sizeof(double));
    int rc = vtg__system_rhs(sys, t + h, it->qn, it->vn, it->sn, it->kv[st], it->ks[st], fn);
    if (rc) return rc;
  }
  for (i = 0; i < n; ++i) {
    it->qn[i] = q[i] + dt / 6.0 * (it->kq[0][i] + 2.0 * it->kq[1][i] + 2.0 * it->kq[2][i] + it->kq[3][i]);
    it->vn[i] = v[i] + dt / 6.0 * (it->kv[0][i] + 2.0 * it->kv[1][i] + 2.0 * it->kv[2][i] + it->kv[3][i]);
  }
  for (i = 0; i < ns; ++i)
    it->sn[i] = s[i] + dt / 6.0 * (it->ks[0][i] + 2.0 * it->ks[1][i] + 2.0 * it->ks[2][i] + it->ks[3][i]);
  /* evaluate at the new state so that accelerations and outputs describe it */
  int rc = vtg__system_rhs(sys, t + dt, it->qn, it->vn, it->sn, it->an, it->sdn, fn);
  if (rc) return rc;
  it->last_iter = 1;
  return accept(it, fn);
}

static int do_step(vtg_integrator *it, const char *fn)
{
  int rc = ensure_ready(it, fn);
  if (rc) return rc;
  switch (it->kind) {
  case VTG_INTEGRATOR_ZHAI: rc = zhai_step(it, fn); break;
  case VTG_INTEGRATOR_NEWMARK: rc = newmark_step(it, fn); break;
  default: rc = rk4_step(it, fn); break;
  }
  if (rc == VTG_OK) it->version = it->sys->state_version;
  else it->ready = 0; /* the trial evaluation overwrote outputs; re-evaluate on the next call */
  return rc;
}

int vtg_integrator_step(vtg_integrator *it)
{
  if (!it) return vtg__fail(NULL, VTG_E_INVALID_ARG, "vtg_integrator_step: integrator is NULL");
  return do_step(it, "vtg_integrator_step");
}

int vtg_integrator_advance(vtg_integrator *it, size_t n_steps, size_t decimation, size_t n_channels,
                           const size_t *channels, double *buf, size_t buf_rows, size_t *rows_written)
{
  static const char *fn = "vtg_integrator_advance";
  if (rows_written) *rows_written = 0;
  if (!it) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: integrator is NULL", fn);
  vtg_context *ctx = it->ctx;
  if (decimation == 0) return vtg__fail(ctx, VTG_E_RANGE, "%s: decimation = 0 (must be >= 1)", fn);
  size_t rows = n_channels ? n_steps / decimation : 0;
  if (n_channels) {
    int rc = vtg__check_ptr(ctx, channels, fn, "channels");
    if (!rc) rc = vtg__check_ptr(ctx, buf, fn, "buf");
    if (rc) return rc;
    size_t nch = vtg_system_channel_count(it->sys);
    for (size_t c = 0; c < n_channels; ++c)
      if (channels[c] >= nch)
        return vtg__fail(ctx, VTG_E_DIM, "%s: channels[%zu] = %zu, the system has %zu channels", fn, c, channels[c], nch);
    if (rows > buf_rows)
      return vtg__fail(ctx, VTG_E_DIM, "%s: %zu steps with decimation %zu give %zu rows, buffer holds %zu", fn, n_steps,
                       decimation, rows, buf_rows);
  }
  size_t r = 0;
  for (size_t s = 0; s < n_steps; ++s) {
    int rc = do_step(it, fn);
    if (rc) {
      if (rows_written) *rows_written = r;
      return rc;
    }
    if (n_channels && (s + 1) % decimation == 0) {
      vtg_system_sample(it->sys, n_channels, channels, buf + r * n_channels);
      ++r;
    }
  }
  if (rows_written) *rows_written = r;
  return VTG_OK;
}
