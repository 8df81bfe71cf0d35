/* The creep-damping step limit of the slab-track runs (src/contact/creep_step.c, docs/timestep.md).
 * 1. The closed form it rests on: Zhai's velocity update on a mass with a damper to the ground, v' = -(c/m) v,
 *    multiplies the velocity per step by the larger root of z^2 - (1 - (1 + phi) h) z - phi h = 0 (h = c dt/m),
 *    so it decays for h < 2 / (1 + 2 phi) and grows above (public API: one DOF, one linear damper).
 * 2. The coupled run (300 km/h, rigid wheelsets, smooth slab track) refuses a dt above the limit, naming it,
 *    and the limit is the real one: with the check relaxed to a warning, 1.08 x the limit gives the
 *    step-by-step oscillation of the lateral wheel-rail force, 0.95 x the limit does not. Before the check
 *    existed the run accepted every dt up to the track's stiffness limit (4.2e-5 s).
 * Both with the explicit creep forces (contact.creep.implicit = off; the implicit update: test_creep_implicit). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "creep_chatter.h"
#include "harness.h"
#include "vtgear/vtgear.h"

/* per-step factor of |v| of m v' = -c v under Zhai (psi = phi), measured over steps 300..400 */
static double damper_growth(vtg_context *ctx, double h, double phi)
{
  vtg_params *p = NULL;
  vtg_system_builder *b = NULL;
  vtg_system *sys = NULL;
  vtg_integrator *it = NULL;
  const double m = 2.0, c = 1.0e3, dt = h * m / c;
  size_t dof = 0;
  double g = NAN;
  vtg_params_create(ctx, &p);
  vtg_params_set(p, "solver.dt", dt);
  vtg_params_set(p, "solver.zhai_psi", phi);
  vtg_params_set(p, "solver.zhai_phi", phi);
  if (vtg_system_builder_create(ctx, p, &b) || vtg_system_builder_add_dof(b, "x", m, "m", &dof) ||
      vtg_system_builder_add_linear(b, dof, dof, 0.0, c) || vtg_system_build(b, &sys))
    goto done;
  const double q0 = 0.0, v0 = 1.0;
  if (vtg_system_set_state(sys, 0.0, &q0, &v0) || vtg_integrator_create(ctx, p, sys, &it)) goto done;
  double v300 = 0, q;
  for (int k = 1; k <= 400; ++k) {
    if (vtg_integrator_step(it)) goto done;
    if (k == 300) vtg_system_get_state(sys, NULL, &q, &v300);
  }
  double v400 = 0;
  vtg_system_get_state(sys, NULL, &q, &v400);
  g = pow(fabs(v400 / v300), 0.01);
done:
  vtg_integrator_destroy(it);
  vtg_system_destroy(sys);
  vtg_system_builder_destroy(b);
  vtg_params_destroy(p);
  return g;
}

static double root(double h, double phi)
{
  const double bb = 1.0 - (1.0 + phi) * h, d = sqrt(bb * bb + 4.0 * phi * h);
  return vtg_max(fabs(0.5 * (bb + d)), fabs(0.5 * (bb - d)));
}

/* RMS of the second difference / 4 of the left lateral wheel-rail force of wheelset 1 (the period-2 part), N */
static double chatter(vtg_context *ctx, double dt)
{
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  double out = NAN;
  vtg_params_create(ctx, &p);
  if (vtg_vehicle_default_case(p)) goto done;
  vtg_params_set_text(p, "wheelset.model", "rigid");
  vtg_params_set_text(p, "contact.creep.implicit", "off");
  vtg_params_set_text(p, "track.irregularity.spectrum", "none");
  vtg_params_set_text(p, "track.roughness.spectrum", "none");
  vtg_params_set_text(p, "solver.stability_check", "warn");
  vtg_params_set(p, "solver.dt", dt);
  vtg_params_set(p, "vehicle.run.settle", 0.02);
  vtg_params_set(p, "vehicle.run.duration", 0.04);
  vtg_params_set(p, "vehicle.run.sample_rate", 1.0 / dt);
  if (vtg_vehicle_run_create(ctx, p, &run) || vtg_vehicle_run_execute(run, NULL, NULL)) goto done;
  out = vtg_test_creep_chatter(run);
done:
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);
  return out;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);

  /* 1. one mass on a damper: the measured per-step factor is the closed-form root */
  static const double phis[2] = {0.5, 0.3};
  for (int i = 0; i < 2; ++i) {
    const double phi = phis[i], lim = 2.0 / (1.0 + 2.0 * phi);
    for (int s = -1; s <= 1; s += 2) {
      const double h = lim * (1.0 + 0.02 * s), g = damper_growth(ctx, h, phi);
      CHECK_REL(g, root(h, phi), 1e-12, "Zhai phi = psi = 0.3/0.5, c dt / m = 0.98/1.02 x 2/(1 + 2 phi): per-step factor");
      CHECK(s < 0 ? g < 1.0 : g > 1.0, "phi = %g, h = %.4f: %s (factor %.5f)", phi, h, s < 0 ? "decays" : "grows", g);
    }
  }

  /* 2. the coupled run refuses a step above the creep-damping limit and names it */
  vtg_params *p = NULL;
  vtg_vehicle_run *run = NULL;
  vtg_params_create(ctx, &p);
  vtg_vehicle_default_case(p);
  vtg_params_set_text(p, "wheelset.model", "rigid");
  vtg_params_set_text(p, "contact.creep.implicit", "off");
  vtg_params_set_text(p, "track.irregularity.spectrum", "none");
  vtg_params_set(p, "solver.dt", 1.5e-5); /* below the track's stiffness limit 4.2e-5 s */
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_E_UNSTABLE, ctx, "300 km/h, dt 1.5e-5 s refused");
  const char *msg = vtg_context_last_message(ctx), *at = msg ? strstr(msg, "dt <= ") : NULL;
  double lim = 0.0;
  CHECK(msg && strstr(msg, "creep") && at && sscanf(at, "dt <= %lf", &lim) == 1, "message names the creep limit: %s",
        msg ? msg : "(none)");
  CHECK(lim > 5e-6 && lim < 1.5e-5, "limit %.4g s at 300 km/h", lim);
  vtg_vehicle_run_destroy(run);
  run = NULL;
  vtg_params_set_text(p, "solver.stability_check", "off");
  CHECK_STATUS(vtg_vehicle_run_create(ctx, p, &run), VTG_OK, ctx, "solver.stability_check = off skips it");
  vtg_vehicle_run_destroy(run);
  vtg_params_destroy(p);

  /* ... and the limit is where the run's creep forces start to oscillate step by step */
  if (lim > 0.0) {
    const double below = chatter(ctx, 0.95 * lim), above = chatter(ctx, 1.08 * lim);
    CHECK(below < 5.0, "0.95 x limit: period-2 part of the lateral wheel force %.3g N RMS (< 5 N)", below);
    CHECK(above > 300.0, "1.08 x limit: period-2 part %.3g N RMS (> 300 N: the oscillation)", above);
  }
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
