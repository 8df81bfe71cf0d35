/* CPU time per step of each component of the coupled run (docs/performance.md, "Per component"): the embedded
 * default case of `vtgear run` (bench_case.h), 0.1 s settling + DURATION s, run twice: once plain (the reference
 * time per step) and once with the system's profile on (src/solver/profile.h: two CLOCK_MONOTONIC readings per
 * timed call). Prints, in µs per step, each component's evaluate, implicit and commit calls, the elements that are
 * not components, the linear part with 1/M and the finite check, and the rest of the step (Zhai's predictor, the
 * window shifts, the recording), which is the profiled step's time minus what was timed.
 *
 *   bench_components [DURATION [SPEED_KMH [slab|rigid [flexible|rigid [KEY=VALUE ...]]]]]
 *
 * Defaults 0.3 s, 300 km/h, slab, flexible. Figures only, no timed assertion. OPENBLAS_NUM_THREADS=1 for one
 * core. */
#include <stdlib.h>
#include <string.h>

#include "bench_case.h"
#include "solver/profile.h"
#include "vehicle/vehicle_internal.h"

#define MAX_ROWS 64

/* one run of case c, profiled or not: seconds of the integration, the steps, and (profiled) the rows */
static int run_once(const bench_case *c, int profiled, double *secs, double *steps, vtg__profile_row *rows,
                    size_t *nrows, double *rhs)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  int rc = 1;
  if (vtg_context_create(&ctx) || vtg_params_create(ctx, &p)) goto out;
  if (make_run(ctx, p, c, 0, &run)) goto out;
  vtg_system *sys = vtg__vehicle_run_system(run);
  if (profiled && vtg__system_profile_enable(sys, 1)) goto out;
  double dt = 0.0, t0 = vtg__profile_now(); /* the profile's clock */
  if (vtg_vehicle_run_execute(run, NULL, NULL)) goto out;
  *secs = vtg__profile_now() - t0;
  vtg_vehicle_run_summary(run, "dt_s", &dt);
  *steps = (0.1 + c->duration) / dt;
  if (profiled) *nrows = vtg__system_profile_rows(sys, rows, MAX_ROWS, rhs);
  rc = 0;
out:
  if (rc) fprintf(stderr, "bench_components: %s\n", vtg_context_last_message(ctx));
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc;
}

int main(int argc, char **argv)
{
  double duration = 0.3, speed = 300.0;
  const char *track = argc > 3 ? argv[3] : "slab", *wsm = argc > 4 ? argv[4] : "flexible";
  if ((argc > 1 && !positive_number(argv[1], &duration)) || (argc > 2 && !positive_number(argv[2], &speed))) {
    fprintf(stderr, "bench_components: DURATION '%s' and SPEED_KMH '%s' must be positive numbers\n",
            argc > 1 ? argv[1] : "", argc > 2 ? argv[2] : "");
    return 2;
  }
  if ((strcmp(track, "slab") && strcmp(track, "rigid")) || (strcmp(wsm, "flexible") && strcmp(wsm, "rigid"))) {
    fprintf(stderr, "bench_components: track '%s' (slab|rigid) or wheelset model '%s' (flexible|rigid) unknown\n",
            track, wsm);
    return 2;
  }
  bench_case c = {track, wsm, speed, duration, argc > 5 ? argc - 5 : 0, argv + 5};
  vtg__profile_row rows[MAX_ROWS];
  size_t n = 0;
  double plain = 0, prof = 0, steps = 0, rhs = 0;
  if (run_once(&c, 0, &plain, &steps, NULL, NULL, NULL) || run_once(&c, 1, &prof, &steps, rows, &n, &rhs)) return 1;
  if (n > MAX_ROWS) n = MAX_ROWS;
  const double us = 1e6 / steps;
  printf("%s track, %s wheelsets, %.0f km/h, %.0f steps: %.2f us per step plain, %.2f profiled (wall time)\n", track,
         wsm, speed, steps, plain * us, prof * us);
  printf("%-48s %10s %10s %10s %8s\n", "component", "evaluate", "implicit", "commit", "share");
  double timed = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double s = rows[i].eval_s + rows[i].implicit_s + rows[i].commit_s;
    timed += rows[i].implicit_s + rows[i].commit_s;
    printf("%-48s %10.2f %10.2f %10.2f %7.1f%%\n", rows[i].name, rows[i].eval_s * us, rows[i].implicit_s * us,
           rows[i].commit_s * us, 100.0 * s / prof);
  }
  const double rest = prof - rhs - timed;
  printf("%-48s %10.2f %10s %10s %7.1f%%\n", "the rest: predictor, window shifts, recording", rest * us, "", "",
         100.0 * rest / prof);
  return 0;
}
