/* The creep-damping step on the slab track (docs/timestep.md §8): CPU time of run creation and of the integration,
 * the step and the real-time factor of the embedded default case (vtg_vehicle_default_case) at SPEED_KMH, with
 * the linearly-implicit creep update (contact.creep.implicit = on, solver.dt as given, 1e-5 s) and without it
 * (off, vehicle.run.dt_policy = creep_limit: the step the creep damping allows, found by the probe at creation).
 *
 * usage: bench_creep_step [SPEED_KMH [DURATION_S [on|off|both [key=value ...]]]]   (defaults 100 0.2 both)
 *
 * 0.1 s settling + DURATION_S recorded. Prints figures only; no timed assertion (docs/performance.md). Set
 * OPENBLAS_NUM_THREADS=1 for one core. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "vtgear/vtgear.h"

static double cpu_now(void) { return (double)clock() / CLOCKS_PER_SEC; }

static int one(double kmh, double duration, int implicit, int nset, char **set)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  int rc = 1;
  if (vtg_context_create(&ctx) || vtg_params_create(ctx, &p) || vtg_vehicle_default_case(p) ||
      vtg_params_assign(p, "vehicle.run.settle=0.1"))
    goto out;
  if (vtg_params_set(p, "vehicle.run.speed", kmh / 3.6) || vtg_params_set(p, "vehicle.run.duration", duration) ||
      vtg_params_set_text(p, "contact.creep.implicit", implicit ? "on" : "off") ||
      vtg_params_set_text(p, "vehicle.run.dt_policy", implicit ? "fixed" : "creep_limit"))
    goto out;
  for (int i = 0; i < nset; ++i)
    if (vtg_params_assign(p, set[i])) goto out;
  double c0 = cpu_now();
  if (vtg_vehicle_run_create(ctx, p, &run)) goto out;
  double c1 = cpu_now();
  if (vtg_vehicle_run_execute(run, NULL, NULL)) goto out;
  double c2 = cpu_now(), dt = 0, sim = 0.1 + duration;
  vtg_vehicle_run_summary(run, "dt_s", &dt);
  printf("%5.0f km/h, creep implicit %-3s: dt %.4g s, create %.2f s CPU, %.2f s simulated in %.2f s CPU: "
         "%.1f us CPU per step, real-time factor %.4f (CPU)\n",
         kmh, implicit ? "on" : "off", dt, c1 - c0, sim, c2 - c1, 1e6 * (c2 - c1) * dt / sim, sim / (c2 - c1));
  rc = 0;
out:
  if (rc) fprintf(stderr, "bench_creep_step: %s\n", vtg_context_last_message(ctx));
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc;
}

int main(int argc, char **argv)
{
  double kmh = argc > 1 ? atof(argv[1]) : 100.0, duration = argc > 2 ? atof(argv[2]) : 0.2;
  const char *which = argc > 3 ? argv[3] : "both";
  if (!(kmh > 0) || !(duration > 0)) {
    fprintf(stderr, "usage: bench_creep_step [SPEED_KMH [DURATION_S [on|off|both [key=value ...]]]]\n");
    return 2;
  }
  int on = !strcmp(which, "on") || !strcmp(which, "both"), off = !strcmp(which, "off") || !strcmp(which, "both");
  if (!on && !off) {
    fprintf(stderr, "bench_creep_step: third argument '%s' is not on, off or both\n", which);
    return 2;
  }
  int nset = argc > 4 ? argc - 4 : 0;
  return (off ? one(kmh, duration, 0, nset, argv + 4) : 0) | (on ? one(kmh, duration, 1, nset, argv + 4) : 0);
}
