/* What a moving wheel sees of the slab track, against what a model fitted to the track at rest would give
 * (docs/performance.md, "Tried: what a moving wheel sees, against a model fitted at rest").
 *
 * A harmonic point load F e^{i w t} moves with the speed V along the left rail of the coupled run's default case
 * track (vtg_vehicle_default_case: shear branches dropped, its window, the window following the load). The rail's
 * response under the load, u(t), is computed in the time domain (two runs side by side, cos and sin, velocity
 * Verlet with a predicted velocity for the pad damping, dt about 5e-6 s; a smooth ramp over 0.02 s, then at least
 * 0.12 s of settling) and demodulated: u(t) e^{-i w t} / F is periodic with the slab passing period
 * T = slab pitch / V, so
 *
 *     u(t) / F = e^{i w t} sum_n U_n e^{i n 2 pi t / T}
 *
 * with U_0 the moving load's mean receptance and U_n (n != 0) its sidebands (n = 10, 20, ...: the fastener
 * passing). U_n is taken over one slab period after the other until two in a row differ by less than 2e-4 (--tol)
 * (over all harmonics) or 6 s are run; the last difference is printed as "transient" (the split pinned-pinned
 * resonances decay in about a second: there the settled value is within about 1 %).
 *
 * Against it, two models built from the receptance at rest H(x, w) (vtg_track_receptance at 32 points per bay
 * over one slab): any model with the poles of the track at rest and position-dependent weights reproduces H(x, w)
 * for a load at rest at x. With the weights on the output side (the frozen receptance) the moving load gives
 * U_n = the n-th Fourier coefficient of H(x(t), w) over the slab; with the weights on the input side it gives the
 * n-th coefficient of H(x, w + n 2 pi / T). Both give the same U_0: the receptance at rest averaged over the slab.
 * Printed per frequency: |U_0| / |mean H| - 1 and the phase difference, the sideband share, the error of each
 * model over every harmonic |n| <= NH, and the transient residue.
 *
 * usage: moving_receptance [SPEED_KMH [vertical|lateral_head|torsion|all [FREQS_HZ [DT_S [KEY=VALUE ...]
 *                          [--out=FILE] [--input-side] [--settle=S] [--tol=X]]]]]
 *   SPEED_KMH 300 by default; 0 holds the load over the fastener at x = 0 (check against vtg_track_receptance);
 *   FREQS_HZ a comma list (default 50, 100, 200, 400, 700, 1000, 1500, 2000, 2500, 3000, 4000, 5000);
 *   DT_S the largest step (5e-6 s; the step divides the slab passing period); KEY=VALUE registry assignments on
 *   top of the default case (a reduced or converged track); --out=FILE writes the moving load's U_n, one line
 *   "direction f_Hz n re im" each (direction 0 vertical, 2 torsion, 3 lateral at the head), and skips the
 *   models at rest (compare two tracks in motion: bench/track/moving_compare.py).
 *   --settle=S the least settling before the first period is taken (0.12 s); --tol=X the agreement of two
 *   periods in a row that ends the run (2e-4);
 *   --input-side also evaluates the model with the weights on the input side (the receptances at rest at the
 *   2 NH + 1 shifted frequencies: about 20 s more per frequency).
 * Takes 2-4 s per frequency and direction at 300 km/h with --out (up to 40 s at the split resonances), a few
 * seconds more without. */
#define _GNU_SOURCE
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtgear/vtgear.h"

#define NH 30        /* harmonics of the slab passing compared: |n| <= NH (n = 10, 20, 30 the fastener passing) */
#define PER_BAY 32   /* points per fastener bay of the receptance at rest */
#define MAXF 512

typedef double complex cplx;

typedef struct {
  vtg_context *ctx;
  vtg_params *p;
  double spacing, pitch, h; /* fastener spacing, slab pitch, head to shear centre (m) */
  int per_slab;             /* fasteners per slab */
  FILE *out;                /* --out: the moving load's U_n, no models at rest */
  double settle;            /* s of settling after the start (--settle) */
  double tol;               /* two periods in a row agree to this (--tol) */
} setup;

static int fail(setup *s, const char *what)
{
  fprintf(stderr, "moving_receptance: %s: %s\n", what, vtg_context_last_message(s->ctx));
  return 1;
}

static int make_setup(setup *s)
{
  double nf = 0;
  int rc = vtg_context_create(&s->ctx);
  if (!rc) rc = vtg_params_create(s->ctx, &s->p);
  if (!rc) rc = vtg_vehicle_default_case(s->p);
  if (!rc) rc = vtg_params_get(s->p, "track.slab.fasteners", &nf);
  if (!rc) rc = vtg_params_get(s->p, "track.fastener.spacing", &s->spacing);
  if (!rc) rc = vtg_params_get(s->p, "track.rail.head_to_shear_centre", &s->h);
  s->per_slab = (int)nf;
  s->pitch = nf * s->spacing;
  return rc;
}

/* the load of direction d (0 vertical, 3 lateral at the head, 2 torsion) and the matching displacement */
static void load_of(const setup *s, int d, double F, double *fy, double *fz, double *mx)
{
  *fy = d == VTG_TRACK_LATERAL_HEAD ? F : 0.0;
  *fz = d == VTG_TRACK_VERTICAL ? F : 0.0;
  *mx = d == VTG_TRACK_TORSION ? F : d == VTG_TRACK_LATERAL_HEAD ? -s->h * F : 0.0;
}

static double response_of(const setup *s, int d, const double *ev)
{
  if (d == VTG_TRACK_VERTICAL) return ev[VTG_TRACK_EVAL_Z];
  if (d == VTG_TRACK_TORSION) return ev[VTG_TRACK_EVAL_PHI];
  return ev[VTG_TRACK_EVAL_Y] - s->h * ev[VTG_TRACK_EVAL_PHI];
}

/* One velocity-Verlet run of the track under the load g(t) cos(w t + phase) at x = V t (a predicted velocity for
 * the pad damping; after a window shift the old acceleration, in the old window's modes, is not used). */
typedef struct {
  vtg_track *t;
  size_t n;
  double *q, *qd, *a, *v;
} run;

static int run_open(setup *s, run *r)
{
  if (vtg_track_create(s->ctx, s->p, &r->t)) return fail(s, "vtg_track_create");
  r->n = vtg_track_dof_count(r->t);
  r->q = calloc(r->n, sizeof(double)), r->qd = calloc(r->n, sizeof(double));
  r->a = calloc(r->n, sizeof(double)), r->v = calloc(r->n, sizeof(double));
  return !r->q || !r->qd || !r->a || !r->v;
}

static void run_close(run *r)
{
  free(r->q), free(r->qd), free(r->a), free(r->v);
  vtg_track_destroy(r->t);
}

/* step k (time k dt): advance to it, then the accelerations there; *u the response under the load */
static int run_step(setup *s, run *r, int d, size_t k, double dt, double V, double load, double *u)
{
  const size_t n = r->n;
  double time = k * dt, x = V * time, ev[VTG_TRACK_EVAL_COUNT], fy, fz, mx;
  int shifted = 0, rc = 0;
  if (k > 0) {
    for (size_t i = 0; i < n; ++i) r->qd[i] += 0.5 * dt * r->a[i], r->q[i] += dt * r->qd[i];
    rc = vtg_track_follow(r->t, x, x, r->q, r->qd, n, &shifted);
    for (size_t i = 0; i < n; ++i) r->v[i] = r->qd[i] + (shifted ? 0.0 : 0.5 * dt * r->a[i]);
  }
  load_of(s, d, load, &fy, &fz, &mx);
  if (!rc) rc = vtg_track_forces(r->t, time, r->q, r->v, n, r->a);
  if (!rc) rc = vtg_track_point_load(r->t, 0, x, fy, fz, mx, r->a, n);
  if (!rc && k > 0)
    for (size_t i = 0; i < n; ++i) r->qd[i] += 0.5 * dt * r->a[i];
  if (!rc) rc = vtg_track_rail_eval(r->t, r->q, r->qd, n, 0, x, ev);
  *u = response_of(s, d, ev);
  return rc;
}

/* The harmonics U_n (|n| <= NH) of u(t) e^{-i w t} / F under F e^{i w t} moving at V (the cos and the sin run side
 * by side), over whole periods of nT steps: after the settling, period after period until two in a row differ by
 * less than tol (relative, over all harmonics) or tmax is reached; *resid the last difference. */
static int harmonics(setup *s, int d, double V, double w, double dt, size_t nT, cplx *U, double *resid)
{
  const double ramp = 0.02, tol = s->tol, tmax = 6.0;
  run runs[2] = {{0}, {0}};
  cplx *E = malloc(nT * sizeof *E), acc[2 * NH + 1], prev[2 * NH + 1];
  int rc = !E || run_open(s, &runs[0]) || run_open(s, &runs[1]);
  for (size_t j = 0; !rc && j < nT; ++j) E[j] = cexp(-I * 2.0 * M_PI * (double)j / (double)nT);
  size_t nset = (size_t)ceil(s->settle / (nT * dt)) * nT, k = 0;
  int have_prev = 0;
  *resid = INFINITY;
  for (int p = 0; p < 2 * NH + 1; ++p) acc[p] = 0;
  for (; !rc; ++k) {
    double time = k * dt, g = time < ramp ? 0.5 - 0.5 * cos(M_PI * time / ramp) : 1.0, uc, us;
    rc = run_step(s, &runs[0], d, k, dt, V, g * cos(w * time), &uc);
    if (!rc) rc = run_step(s, &runs[1], d, k, dt, V, g * sin(w * time), &us);
    if (!rc && !(isfinite(uc) && isfinite(us))) {
      fprintf(stderr, "moving_receptance: non-finite response at t = %g s\n", time);
      rc = 1;
    }
    if (rc || k < nset) continue;
    size_t j = (k - nset) % nT;
    cplx z = (uc + I * us) * cexp(-I * w * time);
    for (int n = -NH; n <= NH; ++n) acc[n + NH] += z * E[((size_t)(n + (long)nT) % nT) * j % nT];
    if (j + 1 < nT) continue;
    for (int n = -NH; n <= NH; ++n) U[n + NH] = acc[n + NH] / (double)nT, acc[n + NH] = 0;
    if (have_prev) {
      double e = 0, r = 0;
      for (int n = 0; n < 2 * NH + 1; ++n) e += pow(cabs(U[n] - prev[n]), 2), r += pow(cabs(U[n]), 2);
      *resid = sqrt(e / r);
      if (*resid < tol || time + nT * dt > tmax) break;
    }
    memcpy(prev, U, sizeof prev);
    have_prev = 1;
  }
  if (rc && vtg_context_last_message(s->ctx)[0]) fail(s, "simulation");
  if (!rc && !(*resid < tol))
    fprintf(stderr, "moving_receptance: %.1f Hz not settled to %g in %g s (last two periods differ by %.1e)\n",
            w / (2.0 * M_PI), tol, tmax, *resid);
  run_close(&runs[0]), run_close(&runs[1]);
  free(E);
  return rc ? 1 : 0;
}

/* the receptance at rest at the np points x, directions d, frequency f (Hz), window as the simulation starts */
static int at_rest(setup *s, int d, size_t np, const double *x, double f, cplx *H)
{
  vtg_track *t = NULL;
  if (vtg_track_create(s->ctx, s->p, &t)) return fail(s, "vtg_track_create");
  int rc = 0;
  for (size_t p0 = 0; !rc && p0 < np; p0 += 16) {
    size_t m = np - p0 < 16 ? np - p0 : 16;
    int dirs[16];
    double re[16], im[16];
    for (size_t i = 0; i < m; ++i) dirs[i] = d;
    rc = vtg_track_receptance(t, m, x + p0, dirs, 1, &f, re, im);
    for (size_t i = 0; !rc && i < m; ++i) H[p0 + i] = re[i] + I * im[i];
  }
  vtg_track_destroy(t);
  return rc ? fail(s, "vtg_track_receptance") : 0;
}

/* the n-th Fourier coefficient of samples z_0..z_{N-1} over one period */
static cplx coefficient(const cplx *z, size_t N, int n)
{
  cplx c = 0;
  for (size_t j = 0; j < N; ++j) c += z[j] * cexp(-I * 2.0 * M_PI * n * (double)j / (double)N);
  return c / (double)N;
}

static double norm_diff(const cplx *a, const cplx *b, int nh)
{
  double e = 0, r = 0;
  for (int n = -nh; n <= nh; ++n) e += pow(cabs(a[n + NH] - b[n + NH]), 2), r += pow(cabs(a[n + NH]), 2);
  return sqrt(e / r);
}

static int one_frequency(setup *s, int d, double V, double f, double dt_max, int input_side)
{
  const double w = 2.0 * M_PI * f;
  const int G = PER_BAY * s->per_slab;
  double T = V > 0 ? s->pitch / V : 0.05;
  size_t nT = (size_t)ceil(T / dt_max);
  double dt = T / nT;
  double *xs = malloc((size_t)G * sizeof *xs), resid;
  cplx *H = malloc((size_t)G * sizeof *H), *hx = malloc((size_t)G * sizeof *hx);
  cplx U[2 * NH + 1], Uo[2 * NH + 1], Ui[2 * NH + 1];
  int rc = !H || !hx || !xs;
  if (!rc) rc = harmonics(s, d, V, w, dt, nT, U, &resid);
  if (rc) goto done;
  if (s->out) {
    for (int n = -NH; n <= NH; ++n)
      fprintf(s->out, "%d %.6f %d %.10e %.10e\n", d, f, n, creal(U[n + NH]), cimag(U[n + NH]));
    printf("%8.1f Hz %10.4e  transient %.1e\n", f, cabs(U[NH]), resid);
    goto done;
  }
  if (V == 0) {
    double x0 = 0.0;
    cplx H0;
    if ((rc = at_rest(s, d, 1, &x0, f, &H0))) goto done;
    printf("%8.1f Hz  moving-point run at rest / vtg_track_receptance - 1: %9.2e (|H| %.4e m/N), phase %+8.2e rad, "
           "between periods %.1e\n",
           f, cabs(U[NH]) / cabs(H0) - 1, cabs(H0), carg(U[NH] / H0), resid);
    goto done;
  }
  for (int g = 0; g < G; ++g) xs[g] = s->pitch * g / G;
  if ((rc = at_rest(s, d, (size_t)G, xs, f, H))) goto done;
  for (int n = -NH; n <= NH; ++n) Uo[n + NH] = coefficient(H, (size_t)G, n);
  double e_in = NAN;
  if (input_side) {
    for (int n = -NH; n <= NH && !rc; ++n) {
      double fn = f + n * V / s->pitch;
      if (fn < 0) {
        Ui[n + NH] = NAN;
        rc = 1;
        break;
      }
      rc = at_rest(s, d, (size_t)G, xs, fn, hx);
      if (!rc) Ui[n + NH] = coefficient(hx, (size_t)G, n);
    }
    if (rc) goto done;
    e_in = norm_diff(U, Ui, NH);
  }
  double side = 0;
  for (int n = -NH; n <= NH; ++n)
    if (n) side += pow(cabs(U[n + NH]), 2);
  printf("%8.1f Hz %10.4e %10.4e %+8.2f %% %+7.3f %7.2f %% %7.2f %% %8.2f %% %7.2f %% %9.1e\n", f, cabs(U[NH]),
         cabs(Uo[NH]), 100 * (cabs(U[NH]) / cabs(Uo[NH]) - 1), carg(U[NH] / Uo[NH]), 100 * sqrt(side) / cabs(U[NH]),
         100 * cabs(U[NH] - Uo[NH]) / cabs(U[NH]), 100 * norm_diff(U, Uo, NH), 100 * e_in, resid);
done:
  free(H), free(hx), free(xs);
  return rc;
}

/* the whole of text as a number in [lo, hi] (a trailing character, NaN or a value out of range: 0) */
static int number_in(const char *text, double lo, double hi, double *v)
{
  char *e;
  *v = strtod(text, &e);
  return e != text && !*e && *v >= lo && *v <= hi;
}

int main(int argc, char **argv)
{
  double kmh = 300.0, freq[MAXF];
  const char *dname = argc > 2 ? argv[2] : "all";
  int nfreq = 0, dirs[3], nd = 0;
  if (argc > 1 && !number_in(argv[1], 0, 500, &kmh)) {
    fprintf(stderr, "moving_receptance: speed '%s' km/h (a number in 0..500)\n", argv[1]);
    return 2;
  }
  if (!strcmp(dname, "vertical") || !strcmp(dname, "all")) dirs[nd++] = VTG_TRACK_VERTICAL;
  if (!strcmp(dname, "lateral_head") || !strcmp(dname, "all")) dirs[nd++] = VTG_TRACK_LATERAL_HEAD;
  if (!strcmp(dname, "torsion") || !strcmp(dname, "all")) dirs[nd++] = VTG_TRACK_TORSION;
  if (!nd) {
    fprintf(stderr, "moving_receptance: direction '%s' (vertical, lateral_head, torsion or all)\n", dname);
    return 2;
  }
  if (argc > 3) {
    char *e = argv[3];
    while (*e && nfreq < MAXF) {
      freq[nfreq] = strtod(e, &e);
      if (!(freq[nfreq] > 0 && freq[nfreq] <= 6000) || (*e && *e != ',')) {
        fprintf(stderr, "moving_receptance: frequencies '%s' (a comma list of Hz in (0, 6000])\n", argv[3]);
        return 2;
      }
      ++nfreq;
      if (*e == ',') ++e;
    }
    if (*e) {
      fprintf(stderr, "moving_receptance: more than %d frequencies in '%s'\n", MAXF, argv[3]);
      return 2;
    }
    if (!nfreq) {
      fprintf(stderr, "moving_receptance: no frequency in '%s'\n", argv[3]);
      return 2;
    }
  } else {
    const double def[] = {50, 100, 200, 400, 700, 1000, 1500, 2000, 2500, 3000, 4000, 5000};
    nfreq = (int)(sizeof def / sizeof def[0]);
    memcpy(freq, def, sizeof def);
  }
  double dt_max = 5e-6;
  if (argc > 4 && !number_in(argv[4], 1e-7, 2e-5, &dt_max)) {
    fprintf(stderr, "moving_receptance: step '%s' s (a number in 1e-7..2e-5)\n", argv[4]);
    return 2;
  }
  setup s = {0};
  s.settle = 0.12;
  s.tol = 2e-4;
  int input_side = 0;
  if (make_setup(&s)) return fail(&s, "parameters");
  for (int a = 5; a < argc; ++a) {
    if (!strcmp(argv[a], "--input-side")) {
      input_side = 1;
    } else if (!strncmp(argv[a], "--settle=", 9)) {
      if (!number_in(argv[a] + 9, 0.05, 10, &s.settle)) {
        fprintf(stderr, "moving_receptance: --settle '%s' s (0.05..10)\n", argv[a] + 9);
        return 2;
      }
    } else if (!strncmp(argv[a], "--tol=", 6)) {
      if (!number_in(argv[a] + 6, 1e-6, 0.1, &s.tol)) {
        fprintf(stderr, "moving_receptance: --tol '%s' (1e-6..0.1)\n", argv[a] + 6);
        return 2;
      }
    } else if (!strncmp(argv[a], "--out=", 6)) {
      if (!(s.out = fopen(argv[a] + 6, "w"))) {
        fprintf(stderr, "moving_receptance: cannot write '%s'\n", argv[a] + 6);
        return 1;
      }
    } else if (!strchr(argv[a], '=') || argv[a][0] == '-') {
      fprintf(stderr, "moving_receptance: unexpected argument '%s' (KEY=VALUE, --out=FILE, --input-side, "
                      "--settle=S, --tol=X)\n",
              argv[a]);
      return 2;
    } else if (vtg_params_assign(s.p, argv[a])) {
      return fail(&s, argv[a]);
    }
  }
  const double V = kmh / 3.6;
  static const char *names[] = {"vertical", "lateral", "torsion", "lateral_head"};
  for (int i = 0; i < nd; ++i) {
    printf("\n%s, %.0f km/h (slab passing %.2f Hz, fastener passing %.1f Hz)\n", names[dirs[i]], kmh,
           V / s.pitch, V / s.spacing);
    if (V > 0)
      printf("%11s %10s %10s %9s %7s %8s %8s %9s %8s %9s\n", "f", "|U0| m/N", "|mean H|", "|U0|/|H|-1", "phase",
             "sidebands", "U0 err", "frozen", "input", "transient");
    for (int k = 0; k < nfreq; ++k)
      if (one_frequency(&s, dirs[i], V, freq[k], dt_max, input_side)) return 1;
  }
  vtg_params_destroy(s.p);
  vtg_context_destroy(s.ctx);
  if (s.out && fclose(s.out)) {
    fprintf(stderr, "moving_receptance: writing --out failed\n");
    return 1;
  }
  return 0;
}
