/* The motor car (rigid wheelsets) running on a rigid ideal tangent track through the contact subsystem's
 * wheel-rail element (src/contact/coupling_eval.c). White-box.
 *
 * References: Newton (the settled car carries its weight on the eight wheels, every acceleration small
 * at rest), and the requirement (docs/vehicle.md §6.0) of stable running (no hunting) at 350 km/h on tangent track: a
 * lateral disturbance of the wheelsets must decay. The decay is a property of the sourced parameter set
 * and the contact model, not tuned. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "harness.h"
#include "vtgear/vtgear.h"
#include "vehicle/vehicle_internal.h"
#include "model_fixture.h"

static double get(const vtg_params *p, const char *key)
{
  double v = NAN;
  vtg_params_get(p, key, &v);
  return v;
}

static int build(vtg_context *ctx, const vtg_params *p, double speed, model *m)
{
  return fixture_build(ctx, p, speed, FIXTURE_RIGID_TRACK, 0, m);
}

/* every body's z at the static contact approach (suspension deflections stay zero) */
static void rest_state(const model *m, double *q)
{
  size_t n = vtg_system_dof_count(m->sys);
  for (size_t i = 0; i < n; ++i) {
    const char *name = vtg_system_dof_name(m->sys, i);
    size_t len = strlen(name);
    q[i] = (len > 2 && strcmp(name + len - 2, ".z") == 0) ? m->z_static : 0.0;
  }
}


/* Settle the car from the rest state (no traction, smooth track) for `settle` s and average the eight vertical wheel
 * forces over the next `avg` s: mean[j][side] (side 0 left = gear side). Returns 0 on success. */
static int settled_wheel_loads(vtg_context *ctx, const vtg_params *p, model *m, double settle, double avg,
                               double mean[4][2])
{
  double q[128];
  rest_state(m, q);
  vtg_system_set_state(m->sys, 0.0, q, NULL);
  vtg_integrator *it = NULL;
  if (vtg_integrator_create(ctx, p, m->sys, &it)) return -1;
  size_t ch[8];
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      char nm[64];
      snprintf(nm, sizeof nm, "wheel_rail%d.%s.fz", j + 1, s == 0 ? "left" : "right");
      if (vtg_system_find_channel(m->sys, nm, &ch[2 * j + s])) return -1;
    }
  const double dt = vtg_integrator_dt(it);
  const size_t ns = (size_t)(settle / dt + 0.5), na = (size_t)(avg / dt + 0.5);
  memset(mean, 0, 8 * sizeof(double));
  int rc = 0;
  for (size_t k = 0; k < ns + na && !rc; ++k) {
    if ((rc = vtg_integrator_step(it))) break;
    if (k >= ns) {
      double v[8];
      vtg_system_sample(m->sys, 8, ch, v);
      for (int i = 0; i < 8; ++i) mean[i / 2][i % 2] += v[i] / na;
    }
  }
  vtg_integrator_destroy(it);
  return rc;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  vtg_params *p = NULL;
  vtg_params_create(ctx, &p);
  vtg_params_set(p, "solver.dt", 5e-5);
  const double g = get(p, "core.gravity"), V = 350.0 / 3.6;
  model m;
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "car on rigid track at 350 km/h");
  if (!m.sys) return vtg_test_done();
  size_t n = vtg_system_dof_count(m.sys);
  double q[128], qdd[128];
  rest_state(&m, q);
  printf("  static contact approach %.1f um\n", -1e6 * m.z_static);
  CHECK(m.z_static < 0 && m.z_static > -2e-4, "static approach between 0 and 200 um (%.1f um)",
        -1e6 * m.z_static);
  { /* the coupling's static loads, from the built system, against the car's closed-form statics (statics.c): the
     * axle loads agree to rounding; the left/right split to 1.4e-4, because the closed form puts the wheel loads at
     * the nominal semi-span wheelset.contact.semi_span and the system at the contact points of the profiles */
    double zero[128] = {0}, loads[8];
    CHECK_STATUS(vtg_wheel_rail_coupling_static_loads(m.wr, m.sys, zero, n, loads), VTG_OK, ctx,
                 "static wheel loads from the built system");
    for (int j = 0; j < 4; ++j) {
      CHECK_REL(loads[2 * j], m.car.statics.wheel_left, 2e-3, "static load of a left wheel = the car's statics");
      CHECK_REL(loads[2 * j + 1], m.car.statics.wheel_right, 2e-3, "static load of a right wheel = the car's statics");
    }
    const double axle = m.car.statics.wheel_left + m.car.statics.wheel_right;
    CHECK_REL(loads[0] + loads[1], axle, 1e-9, "axle load from the system = the car's statics");
    printf("  wheelset 1 from the system: %.1f / %.1f N, closed form %.1f / %.1f N\n", loads[0], loads[1],
           m.car.statics.wheel_left, m.car.statics.wheel_right);
  }
  vtg_system_set_state(m.sys, 0.0, q, NULL);
  CHECK_STATUS(vtg_system_evaluate(m.sys, qdd), VTG_OK, ctx, "evaluate at rest");
  double wsum = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      char ch[64];
      size_t idx;
      double v = NAN;
      snprintf(ch, sizeof ch, "wheel_rail%d.%s.fz", j + 1, s == 0 ? "left" : "right");
      if (vtg_system_find_channel(m.sys, ch, &idx) == VTG_OK) vtg_system_sample(m.sys, 1, &idx, &v);
      wsum += v;
    }
  double weight = g * (get(p, "vehicle.carbody.mass") + 2 * get(p, "vehicle.bogie.mass") +
                       4 * (get(p, "vehicle.motor.mass") + get(p, "vehicle.gearbox.mass") + 19.7 + 1627.0));
  CHECK_REL(wsum, weight, 1e-9, "settled: the eight wheel forces carry the weight");
  double worst = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const char *name = vtg_system_dof_name(m.sys, i);
    if (strstr(name, ".z")) worst = vtg_max(worst, fabs(qdd[i]));
  }
  CHECK(worst < 1e-3, "vertical accelerations at rest below 1e-3 m/s^2 (max %.2e)", worst);

  /* ---- running stability at 350 km/h: 3 mm lateral offset of every wheelset, 8 s. Stable = the lateral
   * amplitude of wheelset 1 keeps falling: its maximum over 6-8 s is below 75 % of that over 2-4 s and
   * below 20 % of the initial 3 mm. */
  size_t iy;
  vtg_system_find_dof(m.sys, "wheelset1.y", &iy);
  for (int j = 0; j < 4; ++j) q[m.car.wheelset[j] + 1] = 0.003;
  vtg_system_set_state(m.sys, 0.0, q, NULL);
  vtg_integrator *it = NULL;
  CHECK_STATUS(vtg_integrator_create(ctx, p, m.sys, &it), VTG_OK, ctx, "Zhai integrator, dt 5e-5 s");
  const double dt = 5e-5, T = 8.0;
  double amp[4] = {0, 0, 0, 0}, qq[128];
  int ok = 1;
  clock_t c0 = clock();
  for (size_t k = 1; it && k <= (size_t)(T / dt + 0.5); ++k) {
    if (vtg_integrator_step(it)) {
      printf("  step %zu failed: %s\n", k, vtg_context_last_message(ctx));
      ok = 0;
      break;
    }
    double t = k * dt;
    vtg_system_get_state(m.sys, NULL, qq, NULL);
    int w = (int)(t / 2.0);
    if (w > 3) w = 3;
    if (fabs(qq[iy]) > amp[w]) amp[w] = fabs(qq[iy]);
  }
  double wall = (double)(clock() - c0) / CLOCKS_PER_SEC;
  printf("  350 km/h: max |y| of wheelset 1 over 0-2, 2-4, 4-6, 6-8 s: %.3f %.3f %.3f %.3f mm (%.1f s CPU for %.0f s)\n",
         1e3 * amp[0], 1e3 * amp[1], 1e3 * amp[2], 1e3 * amp[3], wall, T);
  CHECK(ok, "8 s at 350 km/h without a failed step");
  CHECK(ok && amp[3] < 0.75 * amp[1] && amp[3] < 0.2 * 0.003,
        "stable running at 350 km/h: the lateral disturbance decays (%.3f mm at 6-8 s, %.3f mm at 2-4 s)",
        1e3 * amp[3], 1e3 * amp[1]);
  vtg_integrator_destroy(it);

  /* ---- static wheel loads of the settled car against the lever balance of its masses (docs/vehicle.md §6.0). Per axle (the
   * car is fore-aft symmetric, the car body and frames are laterally symmetric): N_L + N_R = W/4 and
   * (N_L - N_R) b = g (m_m y_m + (m_gh + m_p) y_g + m_w y_w): motor at y_m, gearbox housing and pinion at the
   * gear plane y_g, the wheelset's CG (gear wheel included) at y_w, contact points at +-b with b the taping-line
   * semi-span plus the contact point's offset s on the wheel profile (the contact subsystem's rigid contact of
   * the centred wheelset; S1002 on CHN60 1:40 touches 11.6 mm to the field side). 3 s settling at 350 km/h on
   * the smooth rigid track, loads averaged over 1 s. */
  {
    const vtg__vehicle_static_inputs *in = &FIXTURE_INPUTS;
    double b = NAN, rig[VTG_RIGID_N];
    {
      vtg_profile *wp = NULL, *rp = NULL;
      vtg_contact_geometry *cg = NULL;
      if (!vtg_profile_create(ctx, p, VTG_PROFILE_WHEEL, "S1002", &wp) &&
          !vtg_profile_create(ctx, p, VTG_PROFILE_RAIL, "CHN60", &rp) &&
          !vtg_contact_geometry_create(ctx, p, wp, rp, &cg) && !vtg_contact_geometry_rigid(cg, 0.0, 0.0, rig))
        b = in->contact_semi_span + rig[VTG_RIGID_WHEEL_S_LEFT];
      vtg_contact_geometry_destroy(cg);
      vtg_profile_destroy(wp);
      vtg_profile_destroy(rp);
    }
    printf("  contact points at +-%.5f m (taping lines +-%.4f m, contact %.2f mm to the field side)\n", b,
           in->contact_semi_span, 1e3 * (b - in->contact_semi_span));
    const double mm = get(p, "vehicle.motor.mass"), ym = get(p, "vehicle.motor.y"), mgh = get(p, "vehicle.gearbox.mass");
    const double W = g * (get(p, "vehicle.carbody.mass") + 2 * get(p, "vehicle.bogie.mass") +
                          4 * (mm + mgh + in->pinion_mass + in->wheelset_mass));
    const double M = g * (mm * ym + (mgh + in->pinion_mass) * in->gear_y + in->wheelset_mass * in->wheelset_cg_y);
    const double NL = 0.5 * (W / 4 + M / b), NR = 0.5 * (W / 4 - M / b);
    double mean[4][2], wmax = 0.0;
    model ms;
    int rc = fixture_build(ctx, p, V, FIXTURE_RIGID_TRACK, 0, &ms);
    if (!rc) rc = settled_wheel_loads(ctx, p, &ms, 3.0, 1.0, mean);
    CHECK(rc == 0, "settled run for the static wheel loads");
    for (int j = 0; j < 4 && !rc; ++j) {
      double e = vtg_max(fabs(mean[j][0] / NL - 1), fabs(mean[j][1] / NR - 1));
      wmax = vtg_max(wmax, e);
      printf("  wheelset %d: left %.1f N, right %.1f N (lever balance %.1f / %.1f N; half the axle load %.1f N)\n",
             j + 1, mean[j][0], mean[j][1], NL, NR, W / 8);
    }
    CHECK(!rc && b > 0 && wmax < 2e-5, "settled wheel loads = lever balance of the masses (worst %.2e; the split is %+.2f %% "
          "of half the axle load)", wmax, 100 * (NL - NR) / (W / 4));
    fixture_destroy(&ms);
    /* the same car with a symmetric drive (motor, gearbox and gear wheel on the centre line): the check of docs/vehicle.md §6.0 */
    vtg__vehicle_static_inputs sym = *in;
    sym.gear_y = 0.0;
    sym.wheelset_cg_y = 0.0;
    vtg_params *ps = NULL;
    vtg_params_copy(p, &ps);
    vtg_params_set(ps, "vehicle.motor.y", 0.0);
    rc = fixture_build_with(ctx, ps, V, FIXTURE_RIGID_TRACK, 0, &sym, &ms);
    if (!rc) rc = settled_wheel_loads(ctx, ps, &ms, 3.0, 1.0, mean);
    worst = 0.0;
    for (int j = 0; j < 4 && !rc; ++j)
      for (int s = 0; s < 2; ++s)
        worst = vtg_max(worst, fabs(mean[j][s] / (W / 8) - 1));
    printf("  symmetric drive: wheelset 1 left %.1f N, right %.1f N against %.1f N\n", mean[0][0], mean[0][1], W / 8);
    /* achieved 9.8e-7, as the asymmetric case's 2.7e-6 against the lever balance: bound 1e-5 */
    CHECK(!rc && worst < 1e-5, "symmetric drive: every wheel load = axle load / 2 within 1e-5 (worst %.2e)", worst);
    fixture_destroy(&ms);
    vtg_params_destroy(ps);
  }

  /* ---- error paths */
  vtg_system_builder *bb = NULL;
  vtg_system_builder_create(ctx, p, &bb);
  vtg_wheel_rail_coupling *wr = NULL;
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, bb, &m.car, 0, -1.0, 0.46, 0.0, &wr), VTG_E_RANGE, ctx,
               "negative speed");
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, bb, &m.car, 0, V, NAN, 0.0, &wr), VTG_E_NONFINITE, ctx,
               "NaN wheel radius");
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, NULL, &m.car, 0, V, 0.46, 0.0, &wr), VTG_E_INVALID_ARG, ctx,
               "NULL builder");
  vtg_params *q2 = NULL;
  vtg_params_copy(p, &q2);
  vtg_params_set_text(q2, "contact.wheel.profile", "NOPROFILE");
  CHECK(vtg__vehicle_add_coupling(ctx, q2, bb, &m.car, 0, V, 0.46, 0.0, &wr) != VTG_OK && wr == NULL,
        "unknown wheel profile rejected (%s)", vtg_context_last_message(ctx));
  vtg_params_destroy(q2);
  vtg_system_builder_destroy(bb);
  vtg_wheel_rail_coupling_destroy(NULL);

  fixture_destroy(&m);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
