/* The linearly-implicit creep update on the slab track (contact.creep.implicit, src/contact/creep_implicit.c,
 * docs/timestep.md §8). At 100 km/h the creep damping limits Zhai's explicit update to dt <= 3.9e-6 s; at
 * dt = 1e-5 s (rigid wheelsets, the default irregular track, 0.02 s settling + 0.03 s recorded at every step):
 * 1. explicit (off, the check relaxed to a warning): the lateral wheel-rail force carries the step-by-step
 *    oscillation (period-2 part > 300 N RMS);
 * 2. implicit (on, the default): it does not (< 5 N), the run is accepted without the creep-limit probe, and every
 *    summary figure is within 1 % of the explicit run at dt = 1.25e-6 s (under 0.5 x its limit). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "creep_chatter.h"
#include "harness.h"
#include "vtgear/vtgear.h"

static const char *const FIG[] = {"bogie_lat_acc_rms_g", "bogie_vert_acc_rms_g", "gearbox_lat_acc_rms_g",
                                  "gearbox_vert_acc_rms_g", "dmf_rms_N", "lcf_left_rms_N", "lcf_right_rms_N",
                                  "lcf_left_max_N", "lcf_right_max_N", "pinion_ang_acc_rms_rad_s2",
                                  "gear_ang_acc_rms_rad_s2"};
enum { NFIG = sizeof FIG / sizeof FIG[0] };

/* run at dt; fig[] the summary figures; returns the period-2 part of the left lateral wheel force (N RMS), NAN on
 * failure */
static double run_case(vtg_context *ctx, const char *implicit, double dt, double fig[NFIG])
{
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  double out = NAN;
  vtg_params_create(ctx, &p);
  if (vtg_vehicle_default_case(p)) goto done;
  vtg_params_set_text(p, "wheelset.model", "rigid");
  vtg_params_set_text(p, "contact.creep.implicit", implicit);
  vtg_params_set_text(p, "solver.stability_check", "warn");
  vtg_params_set(p, "vehicle.run.speed", 100.0 / 3.6);
  vtg_params_set(p, "solver.dt", dt);
  vtg_params_set(p, "vehicle.run.settle", 0.02);
  vtg_params_set(p, "vehicle.run.duration", 0.03);
  vtg_params_set(p, "vehicle.run.sample_rate", dt < 5e-6 ? 1e5 : 1.0 / dt);
  if (vtg_vehicle_run_create(ctx, p, &run) || vtg_vehicle_run_execute(run, NULL, NULL)) goto done;
  for (int k = 0; k < NFIG; ++k)
    if (vtg_vehicle_run_summary(run, FIG[k], &fig[k])) goto done;
  out = vtg_test_creep_chatter(run);
done:
  if (!isfinite(out)) fprintf(stderr, "run failed: %s\n", vtg_context_last_message(ctx));
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  return out;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  double fe[NFIG], fi[NFIG], fr[NFIG];
  const double explicit_chatter = run_case(ctx, "off", 1e-5, fe);
  CHECK(explicit_chatter > 300.0, "explicit, dt 1e-5 s at 100 km/h: period-2 part %.4g N RMS (> 300 N)", explicit_chatter);
  const double implicit_chatter = run_case(ctx, "on", 1e-5, fi);
  CHECK(implicit_chatter < 5.0, "implicit, dt 1e-5 s: period-2 part %.4g N RMS (< 5 N)", implicit_chatter);
  const double ref_chatter = run_case(ctx, "off", 1.25e-6, fr);
  CHECK(isfinite(ref_chatter), "explicit reference at dt 1.25e-6 s runs");
  for (int k = 0; k < NFIG; ++k) {
    CHECK_REL(fi[k], fr[k], 0.01, FIG[k]);
    printf("%-28s ref %12.6g  implicit %+.3f %%  explicit 1e-5 s %+.1f %%\n", FIG[k], fr[k], 100.0 * (fi[k] / fr[k] - 1.0),
           100.0 * (fe[k] / fr[k] - 1.0));
  }
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
