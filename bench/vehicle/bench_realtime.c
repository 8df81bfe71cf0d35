/* Real-time factor of the coupled run (docs/performance.md): the embedded default case of `vtgear run`
 * (vtg_vehicle_default_case: 300 km/h, 100 um pinion eccentricity, slab track with TB/T 3352 irregularity and
 * Sato roughness, the rails' bending branches only, dt 1.25e-5 s, flexible wheelsets), 0.1 s settling +
 * DURATION s recorded.
 *
 *   bench_realtime [DURATION [slab|rigid|both [SPEEDS [flexible|rigid|both [KEY=VALUE ...]]]]]
 *
 * DURATION in s (default 0.5), the track (default both), SPEEDS a comma list in km/h (default 300), the
 * wheelset model (default flexible) and any registry assignments (e.g. track.rail.modes_torsion=400). A speed
 * whose creep-damping step limit is below the fixed dt (docs/timestep.md) runs with vehicle.run.dt_policy =
 * creep_limit; the dt used is printed. One line per case: wall time, CPU time of the integration, CPU per
 * step, both factors. Prints figures only; no timed assertion. Set OPENBLAS_NUM_THREADS=1 for one core. For a
 * profile of the integration alone, record with `perf record -k CLOCK_MONOTONIC` and pass the printed window
 * to `perf report --time START,END`. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "vtgear/vtgear.h"

#include "bench_case.h"

static int one(const bench_case *c)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  int rc = 1, policy = 0;
  if (vtg_context_create(&ctx) || vtg_params_create(ctx, &p)) goto out;
  if (make_run(ctx, p, c, 0, &run)) {
    /* the fixed dt above this speed's creep-damping limit: the run's own choice of a stable step */
    vtg_params_destroy(p);
    p = NULL;
    policy = 1;
    if (vtg_params_create(ctx, &p) || make_run(ctx, p, c, 1, &run)) goto out;
  }
  struct timespec m0, m1;
  clock_gettime(CLOCK_MONOTONIC, &m0);
  clock_t c0 = clock(); /* CPU time of the integration: steadier than wall time on a shared machine */
  if (vtg_vehicle_run_execute(run, NULL, NULL)) goto out;
  double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC, wall = 0, rtf = 0, dt = 0;
  clock_gettime(CLOCK_MONOTONIC, &m1);
  vtg_vehicle_run_summary(run, "wall_time_s", &wall);
  vtg_vehicle_run_summary(run, "realtime_factor", &rtf);
  vtg_vehicle_run_summary(run, "dt_s", &dt);
  double sim = 0.1 + c->duration;
  printf("%-5s track, %-8s wheelsets, %3.0f km/h, dt %.3g s%s: %.2f s simulated in %.2f s wall, %.2f s CPU "
         "(%.1f us CPU per step): real-time factor %.4f wall, %.4f CPU\n",
         c->track, c->wheelset, c->speed_kmh, dt, policy ? " (creep_limit)" : "", sim, wall, cpu, 1e6 * cpu * dt / sim,
         rtf, sim / cpu);
  printf("      integration window (CLOCK_MONOTONIC, for perf report --time): %ld.%06ld,%ld.%06ld\n",
         (long)m0.tv_sec, m0.tv_nsec / 1000, (long)m1.tv_sec, m1.tv_nsec / 1000);
  fflush(stdout);
  rc = 0;
out:
  if (rc) fprintf(stderr, "bench_realtime: %s\n", vtg_context_last_message(ctx));
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc;
}

static int pick(const char *arg, const char *a, const char *b, int *first, int *second)
{
  int both = strcmp(arg, "both") == 0;
  *first = both || strcmp(arg, a) == 0;
  *second = both || strcmp(arg, b) == 0;
  return *first || *second;
}

int main(int argc, char **argv)
{
  double duration = 0.5;
  if (argc > 1 && !positive_number(argv[1], &duration)) {
    fprintf(stderr, "bench_realtime: DURATION '%s' s is not a positive number\n", argv[1]);
    return 2;
  }
  const char *which = argc > 2 ? argv[2] : "both", *speeds = argc > 3 ? argv[3] : "300";
  const char *wsm = argc > 4 ? argv[4] : "flexible";
  int slab, rigid, flex, rws;
  if (!pick(which, "slab", "rigid", &slab, &rigid)) {
    fprintf(stderr, "bench_realtime: track '%s' is not slab, rigid or both\n", which);
    return 2;
  }
  if (!pick(wsm, "flexible", "rigid", &flex, &rws)) {
    fprintf(stderr, "bench_realtime: wheelset model '%s' is not flexible, rigid or both\n", wsm);
    return 2;
  }
  bench_case c = {NULL, NULL, 0, duration, argc > 5 ? argc - 5 : 0, argv + 5};
  int rc = 0;
  char buf[256];
  snprintf(buf, sizeof buf, "%s", speeds);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    if (!positive_number(tok, &c.speed_kmh)) {
      fprintf(stderr, "bench_realtime: speed '%s' km/h is not a positive number\n", tok);
      return 2;
    }
    for (int w = 0; w < 2; ++w) {
      if (!(w == 0 ? flex : rws)) continue;
      c.wheelset = w == 0 ? "flexible" : "rigid";
      if (slab) c.track = "slab", rc |= one(&c);
      if (rigid) c.track = "rigid", rc |= one(&c);
    }
  }
  return rc;
}
