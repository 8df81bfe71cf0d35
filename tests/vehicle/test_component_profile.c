/* The system's profile per component (src/solver/profile.h, bench/vehicle/bench_components), white-box, on a short
 * coupled run (default case on the rigid track with rigid wheelsets, 0.01 s settling + 0.01 s): timing changes no
 * result (every summary figure bit-identical with and without it), every component and the two groups have a
 * row with a name, every time is finite and not negative, the rows add up to no more than the timed calls, and
 * enabling again starts from zero. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"
#include "solver/profile.h"
#include "vehicle/vehicle_internal.h"
#include "vtgear/vtgear.h"

#define MAX_ROWS 64

static const char *const KEYS[] = {"bogie_lat_acc_rms_g", "gearbox_vert_acc_rms_g", "dmf_rms_N", "lcf_left_max_N",
                                   "pinion_ang_acc_rms_rad_s2"};
#define NKEYS (sizeof KEYS / sizeof KEYS[0])

static vtg_vehicle_run *make(vtg_context *ctx, vtg_params *p)
{
  vtg_vehicle_run *run = NULL;
  CHECK_STATUS(vtg_vehicle_default_case(p), VTG_OK, ctx, "default case");
  const char *set[] = {"vehicle.run.track=rigid", "wheelset.model=rigid", "vehicle.run.settle=0.01",
                       "vehicle.run.duration=0.01"};
  for (size_t i = 0; i < sizeof set / sizeof set[0]; ++i) CHECK_STATUS(vtg_params_assign(p, set[i]), VTG_OK, ctx, set[i]);
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_OK, ctx, "run create");
  return run;
}

static void summary(vtg_vehicle_run *run, double v[NKEYS])
{
  for (size_t k = 0; k < NKEYS; ++k) vtg_vehicle_run_summary(run, KEYS[k], &v[k]);
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL, *p2 = NULL;
  vtg_context_create(&ctx);
  vtg_params_create(ctx, &p);
  vtg_params_create(ctx, &p2);
  vtg_vehicle_run *plain = make(ctx, p), *prof = make(ctx, p2);
  if (!plain || !prof) return vtg_test_done();
  vtg_system *sys = vtg__vehicle_run_system(prof);
  vtg__profile_row rows[MAX_ROWS];
  double rhs = -1.0;
  CHECK(vtg__system_profile_rows(sys, rows, MAX_ROWS, &rhs) == 0 && rhs == 0.0, "no rows before the first enable");
  CHECK_STATUS(vtg__system_profile_enable(sys, 1), VTG_OK, ctx, "enable");
  CHECK_STATUS(vtg_vehicle_run_execute(plain, NULL, NULL), VTG_OK, ctx, "plain run");
  CHECK_STATUS(vtg_vehicle_run_execute(prof, NULL, NULL), VTG_OK, ctx, "profiled run");
  double a[NKEYS], b[NKEYS];
  summary(plain, a);
  summary(prof, b);
  for (size_t k = 0; k < NKEYS; ++k) CHECK(a[k] == b[k], "%s bit-identical with the profile on (%.17g, %.17g)", KEYS[k], a[k], b[k]);

  size_t n = vtg__system_profile_rows(sys, rows, MAX_ROWS, &rhs);
  CHECK(n >= 6 && n <= MAX_ROWS, "the four gear meshes and the two groups have rows (%zu)", n);
  if (n > MAX_ROWS) n = MAX_ROWS;
  double sum = 0.0, extra = 0.0;
  int named = 1, finite = 1, meshes = 0;
  for (size_t i = 0; i < n; ++i) {
    named &= rows[i].name[0] != '\0';
    finite &= isfinite(rows[i].eval_s) && isfinite(rows[i].implicit_s) && isfinite(rows[i].commit_s) &&
              rows[i].eval_s >= 0.0 && rows[i].implicit_s >= 0.0 && rows[i].commit_s >= 0.0;
    meshes += strstr(rows[i].name, ".mesh") != NULL;
    sum += rows[i].eval_s;
    extra += rows[i].implicit_s + rows[i].commit_s;
  }
  CHECK(named, "every row has a name");
  CHECK(finite, "every time is finite and not negative");
  CHECK(meshes == 4, "one row per gear mesh (%d)", meshes);
  CHECK(rhs > 0.0 && fabs(sum - rhs) <= 1e-9 * rhs + 1e-12,
        "the evaluate column adds up to the right-hand side's time (%.6g against %.6g s)", sum, rhs);
  CHECK(extra > 0.0, "the commits are timed (%.3g s)", extra);
  CHECK_STATUS(vtg__system_profile_enable(sys, 0), VTG_OK, ctx, "disable");
  CHECK_STATUS(vtg__system_profile_enable(sys, 1), VTG_OK, ctx, "enable again");
  vtg__system_profile_rows(sys, rows, MAX_ROWS, &rhs);
  CHECK(rhs == 0.0 && rows[0].eval_s == 0.0, "enabling again starts from zero");
  CHECK(vtg__system_profile_enable(NULL, 1) == VTG_E_INVALID_ARG, "NULL system refused");

  vtg_vehicle_run_destroy(plain);
  vtg_vehicle_run_destroy(prof);
  vtg_params_destroy(p);
  vtg_params_destroy(p2);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
