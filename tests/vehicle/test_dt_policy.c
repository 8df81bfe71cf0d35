/* vehicle.run.dt_policy (src/contact/creep_step.c, run.c, docs/timestep.md): at 100 km/h the creep-damping step
 * limit of the slab track (3.9e-6 s with every torsion mode) is below the default dt of 1e-5 s. These checks are
 * of the explicit creep forces (contact.creep.implicit = off; with it on there is no creep limit: test_creep_implicit).
 * 1. fixed: the run is refused (VTG_E_UNSTABLE) and the message names the limit.
 * 2. creep_limit: the same case is accepted; its step (summary dt_s) is at most dt_margin x that limit, a whole
 *    number of steps per sample period, and the recorded rows are 1 / vehicle.run.sample_rate apart.
 * 3. creep_limit keeps a solver.dt that is already below margin x the limit, and on the rigid track (no creep
 *    limit there) keeps solver.dt. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "vtgear/vtgear.h"

static vtg_params *case_100(vtg_context *ctx, const char *policy, double dt)
{
  vtg_params *p = NULL;
  vtg_params_create(ctx, &p);
  vtg_vehicle_default_case(p);
  vtg_params_set_text(p, "contact.creep.implicit", "off");
  vtg_params_set(p, "vehicle.run.speed", 100.0 / 3.6);
  vtg_params_set(p, "solver.dt", dt);
  vtg_params_set(p, "vehicle.run.settle", 0.0);
  vtg_params_set(p, "vehicle.run.duration", 1e-3);
  vtg_params_set_text(p, "vehicle.run.dt_policy", policy);
  return p;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  vtg_vehicle_run *run = NULL;

  /* 1. fixed: refused, the limit named */
  vtg_params *p = case_100(ctx, "fixed", 1e-5);
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_E_UNSTABLE, ctx, "100 km/h, dt 1e-5 s, fixed: refused");
  const char *msg = vtg_context_last_message(ctx), *at = msg ? strstr(msg, "dt <= ") : NULL;
  double lim = 0.0;
  CHECK(msg && at && sscanf(at, "dt <= %lf", &lim) == 1, "message names the limit: %s", msg ? msg : "(none)");
  CHECK(lim > 1e-6 && lim < 1e-5, "limit %.4g s at 100 km/h (below 1e-5 s)", lim);
  vtg_vehicle_run_destroy(run);
  run = NULL;
  vtg_params_destroy(p);

  /* 2. creep_limit: accepted below the limit, the sampling kept */
  double margin = 0.0, rate = 0.0, dt = 0.0;
  p = case_100(ctx, "creep_limit", 1e-5);
  vtg_params_get(p, "vehicle.run.dt_margin", &margin);
  vtg_params_get(p, "vehicle.run.sample_rate", &rate);
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_OK, ctx, "100 km/h, dt 1e-5 s, creep_limit: accepted");
  if (run) {
    vtg_vehicle_run_summary(run, "dt_s", &dt);
    CHECK(dt > 0.0 && dt < lim, "dt_s = %.4g s below the limit %.4g s", dt, lim);
    CHECK(dt <= margin * lim * (1.0 + 1e-3), "dt_s = %.4g s <= margin %.2f x limit = %.4g s", dt, margin, margin * lim);
    const double steps = 1.0 / (rate * dt);
    CHECK(fabs(steps - floor(steps + 0.5)) < 1e-9 * steps, "a whole number of steps per sample (%.12g)", steps);
    CHECK(dt > 0.5 * margin * lim, "dt_s = %.4g s not needlessly small (> half of margin x limit)", dt);
    CHECK_STATUS(vtg_vehicle_run_execute(run, NULL, NULL), VTG_OK, ctx, "the run executes");
    size_t rows = vtg_vehicle_run_rows(run), nc = vtg_vehicle_run_channel_count(run);
    double *data = calloc(rows * nc + 1, sizeof *data);
    CHECK(rows >= 10 && data && vtg_vehicle_run_channels(run, data, rows * nc) == VTG_OK, "%zu rows recorded", rows);
    if (rows >= 10 && data) {
      const double step = (data[(rows - 1) * nc] - data[0]) / (double)(rows - 1);
      CHECK_REL(step, 1.0 / rate, 1e-9, "rows 1 / sample_rate apart");
    }
    free(data);
  }
  vtg_vehicle_run_destroy(run);
  run = NULL;
  vtg_params_destroy(p);

  /* 3. a step already below margin x limit stays; the rigid track keeps solver.dt */
  const double small = 0.5 * margin * lim;
  p = case_100(ctx, "creep_limit", small);
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_OK, ctx, "creep_limit, solver.dt = half of margin x limit");
  if (run) vtg_vehicle_run_summary(run, "dt_s", &dt);
  CHECK(run && dt == small, "dt_s = %.6g s = solver.dt kept", dt);
  vtg_vehicle_run_destroy(run);
  run = NULL;
  vtg_params_set_text(p, "vehicle.run.track", "rigid");
  vtg_params_set(p, "solver.dt", 1e-5);
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_OK, ctx, "creep_limit on the rigid track");
  if (run) vtg_vehicle_run_summary(run, "dt_s", &dt);
  CHECK(run && dt == 1e-5, "rigid track: dt_s = %.6g s = solver.dt", dt);
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
