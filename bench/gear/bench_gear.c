#define _POSIX_C_SOURCE 199309L
/* Gear subsystem timings (printed, never asserted): building the pair (geometry + potential-energy
 * stiffness table), one mesh-force evaluation, one rig step, and the slice-count convergence of the
 * mean stiffness. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "vtgear/vtgear.h"

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  if (vtg_context_create(&ctx) || vtg_params_create(ctx, &p)) return 1;
  /* pair creation */
  int reps = 20;
  double t0 = now();
  for (int i = 0; i < reps; ++i) {
    vtg_gear_pair *g = NULL;
    if (vtg_gear_pair_create(ctx, p, &g)) return 1;
    vtg_gear_pair_destroy(g);
  }
  printf("pair create (120 slices, 360 samples, 401-point single-pair grid): %.2f ms\n", (now() - t0) / reps * 1e3);
  /* slice convergence */
  printf("%8s %16s %16s %16s %12s\n", "slices", "k_mean N/m", "k_min N/m", "k_max N/m", "create ms");
  const int sl[] = {1, 5, 10, 20, 60, 120, 480};
  for (size_t i = 0; i < sizeof sl / sizeof sl[0]; ++i) {
    vtg_params_set(p, "gear.mesh_stiffness.slices", sl[i]);
    vtg_gear_pair *g = NULL;
    t0 = now();
    if (vtg_gear_pair_create(ctx, p, &g)) return 1;
    double dt = now() - t0, k, kmin, kmax;
    vtg_gear_pair_get(g, "mesh_stiffness_mean", &k);
    vtg_gear_pair_get(g, "mesh_stiffness_min", &kmin);
    vtg_gear_pair_get(g, "mesh_stiffness_max", &kmax);
    printf("%8d %16.6e %16.6e %16.6e %12.2f\n", sl[i], k, kmin, kmax, dt * 1e3);
    vtg_gear_pair_destroy(g);
  }
  vtg_params_set(p, "gear.mesh_stiffness.slices", 120);
  /* mesh evaluation */
  vtg_gear_mesh *m = NULL;
  vtg_params_set(p, "gear.pinion.eccentricity", 1e-4);
  if (vtg_gear_mesh_create(ctx, p, &m)) return 1;
  double q[VTG_GEAR_NQ] = {0}, qd[VTG_GEAR_NQ] = {0}, gf[VTG_GEAR_NQ], out[VTG_GEAR_NOUT], acc = 0;
  long n = 2000000;
  t0 = now();
  for (long i = 0; i < n; ++i) {
    q[VTG_GEAR_Q_PINION_ROT] = 1e-4 * i;
    q[VTG_GEAR_Q_WHEEL_ROT] = 1e-4 * i * 35.0 / 85.0 - 1e-5;
    vtg_gear_mesh_evaluate(m, q, qd, gf, out);
    acc += out[VTG_GEAR_OUT_DMF];
  }
  printf("mesh evaluate: %.1f ns per call (checksum %.3g)\n", (now() - t0) / n * 1e9, acc);
  vtg_gear_mesh_destroy(m);
  /* rig */
  vtg_gear_rig *rig = NULL;
  vtg_params_set(p, "gear.rig.settle", 1.0);
  vtg_params_set(p, "gear.rig.duration", 1.0);
  if (vtg_gear_rig_create(ctx, p, &rig)) return 1;
  size_t rows;
  vtg_gear_rig_rows(rig, &rows);
  double *d = malloc(rows * VTG_GEAR_RIG_NCHAN * sizeof *d);
  t0 = now();
  if (vtg_gear_rig_run(rig, d, rows * VTG_GEAR_RIG_NCHAN)) return 1;
  double el = now() - t0;
  printf("rig: 2 s simulated (200000 steps of 1e-5 s, gear.rig.integrator default RK4, 6 DOF system) in %.3f s: %.2f us per step\n", el,
         el / 2e5 * 1e6);
  free(d);
  vtg_gear_rig_destroy(rig);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return 0;
}
