/* The transmission chain as components of a coupled system: built on the solver's builder, run with
 * the solver's RK4 and Zhai integrators, against the rig (the same drive components, built by the rig's own
 * code with its own load, start and sampling: a consistency check of the short form
 * vtg_gear_transmission_add, not an independent model) and the static balance; channel names, counters and
 * error paths. */
#include <math.h>
#include <string.h>
#include "harness.h"
#include "common.h"

typedef struct {
  vtg_system *sys;
  size_t ch_dmf, ch_contact;
} chain_t;

static double T_motor, Om0, wp0;

static int build(vtg_context *ctx, vtg_params *p, chain_t *c)
{
  vtg_system_builder *b = NULL;
  memset(c, 0, sizeof *c);
  int rc = vtg_system_builder_create(ctx, p, &b);
  if (rc) return rc;
  vtg_system_builder_set_gravity(b, 0.0);
  vtg_gear_pair *g = NULL;
  vtg_gear_pair_create(ctx, p, &g);
  double Iw = 132.0 + get(g, "inertia_wheel"), ratio = get(g, "ratio");
  vtg_gear_pair_destroy(g);
  size_t ws;
  vtg_system_builder_add_dof(b, "ws.rot", Iw, "rad", &ws);
  vtg_system_builder_add_marker(b, NULL, "motor.shaft", 0.0, 0.3, 0.0);
  vtg_system_builder_add_marker(b, NULL, "gearbox.seat", 0.38, 0.0, 0.0);
  rc = vtg_gear_transmission_add(b, p, "drive", "motor.shaft", NULL, "gearbox.seat", "ws.rot", NULL, NULL, T_motor);
  if (rc) {
    vtg_system_builder_destroy(b);
    return rc;
  }
  /* resisting torque balancing the motor at the operating speed, slope 1.5e3 N m s/rad (as the rig) */
  double cL = 1.5e3;
  vtg_system_builder_add_torsion(b, "load", "ws.rot", NULL, 0.0, cL, -T_motor * ratio + cL * Om0);
  rc = vtg_system_build(b, &c->sys);
  vtg_system_builder_destroy(b);
  if (rc) return rc;
  vtg_system_find_channel(c->sys, "drive.mesh.dmf_N", &c->ch_dmf);
  vtg_system_find_channel(c->sys, "drive.mesh.contact", &c->ch_contact);
  return VTG_OK;
}

/* static equilibrium start, as the rig */
static void start(vtg_context *ctx, vtg_params *p, chain_t *c)
{
  vtg_gear_pair *g = NULL;
  vtg_gear_pair_create(ctx, p, &g);
  size_t n = vtg_system_dof_count(c->sys), i;
  double *q = calloc(n, sizeof *q), *qd = calloc(n, sizeof *qd);
  double rb1 = get(g, "base_radius_pinion"), F0 = T_motor / rb1, bb = get(g, "base_helix_angle");
  double kb = 5e8 + 5e5, y0 = -F0 * tan(bb) / kb, z0 = F0 / kb, d0 = F0 / get(g, "mesh_stiffness_mean");
  vtg_system_find_dof(c->sys, "drive.pinion.y", &i);
  q[i] = y0;
  vtg_system_find_dof(c->sys, "drive.pinion.z", &i);
  q[i] = z0;
  vtg_system_find_dof(c->sys, "drive.pinion.rot", &i);
  q[i] = (d0 + z0 - tan(bb) * y0) / rb1;
  qd[i] = wp0;
  double th = q[i];
  vtg_system_find_dof(c->sys, "drive.rotor.rot", &i);
  q[i] = th + T_motor / 1e6;
  qd[i] = wp0;
  vtg_system_find_dof(c->sys, "ws.rot", &i);
  qd[i] = Om0;
  vtg_system_set_state(c->sys, 0.0, q, qd);
  free(q);
  free(qd);
  vtg_gear_pair_destroy(g);
}


/* The chain on a flexible wheelset (wheelset subsystem, FE modes) through the mapped interface:
 * gear-seat y, z and rotation rows of vtg_wheelset_point_row over the wheelset's rigid and modal
 * coordinates. An integration check: the system builds and runs on Zhai's method, the mean mesh force
 * carries the motor torque and the gear turns with the wheelset. */
static void flexible(vtg_context *ctx, vtg_params *p)
{
  vtg_wheelset *ws = NULL;
  int rc = vtg_wheelset_create(ctx, p, &ws);
  CHECK_STATUS(rc, VTG_OK, ctx, "flexible wheelset for the mapped chain");
  if (rc) return;
  vtg_system_builder *b = NULL;
  vtg_system_builder_create(ctx, p, &b);
  vtg_system_builder_set_gravity(b, 0.0);
  size_t first = 0, n = vtg_wheelset_dof_count(ws);
  CHECK_STATUS(vtg_wheelset_add_to_system(ws, b, "ws", &first), VTG_OK, ctx, "wheelset added to the builder");
  /* hold the wheelset at its bearings, load it with the resisting torque on the spin */
  double kb[3] = {1e9, 1e9, 1e9}, cb[3] = {1e4, 1e4, 1e4};
  vtg_system_builder_add_spring_damper(b, "ws.box_left", "ws.bearing_left", NULL, kb, cb, NULL);
  vtg_system_builder_add_spring_damper(b, "ws.box_right", "ws.bearing_right", NULL, kb, cb, NULL);
  vtg_system_builder_add_marker(b, NULL, "motor.shaft", 0.0, 0.3, 0.0);
  vtg_system_builder_add_marker(b, NULL, "gearbox.seat", 0.38, 0.0, 0.0);
  size_t *dofs = malloc(n * sizeof *dofs);
  double *map = malloc(3 * n * sizeof *map);
  for (size_t j = 0; j < n; ++j) dofs[j] = first + j;
  vtg_wheelset_point_row(ws, VTG_WHEELSET_GEAR, 1, map, n);
  vtg_wheelset_point_row(ws, VTG_WHEELSET_GEAR, 2, map + n, n);
  vtg_wheelset_point_row(ws, VTG_WHEELSET_GEAR, 4, map + 2 * n, n);
  CHECK_STATUS(vtg_gear_transmission_add_mapped(b, p, "drive", "motor.shaft", NULL, "gearbox.seat", n, dofs, map, T_motor),
               VTG_OK, ctx, "mapped transmission on the flexible wheelset's gear seat");
  size_t bad = 999999;
  CHECK_STATUS(vtg_gear_transmission_add_mapped(b, p, "d2", NULL, NULL, NULL, 1, &bad, map, T_motor), VTG_E_DIM, ctx,
               "mapped: unregistered DOF index");
  CHECK_STATUS(vtg_gear_transmission_add_mapped(b, p, "d3", NULL, NULL, NULL, 0, dofs, map, T_motor), VTG_E_DIM, ctx,
               "mapped: no wheel DOF");
  double cL = 1.5e3;
  vtg_system_builder_add_torsion(b, "load", "ws.beta", NULL, 0.0, cL, -T_motor * 85.0 / 35.0 + cL * Om0);
  vtg_system *sys = NULL;
  CHECK_STATUS(vtg_system_build(b, &sys), VTG_OK, ctx, "system with the flexible wheelset builds");
  vtg_system_builder_destroy(b);
  if (sys) {
    size_t N = vtg_system_dof_count(sys), i;
    double *q = calloc(N, sizeof *q), *qd = calloc(N, sizeof *qd);
    vtg_system_find_dof(sys, "ws.beta", &i);
    qd[i] = Om0;
    vtg_system_find_dof(sys, "drive.pinion.rot", &i);
    qd[i] = wp0;
    q[i] = T_motor / 0.10346 / 1.24e9 / 0.10346;
    double th = q[i];
    vtg_system_find_dof(sys, "drive.rotor.rot", &i);
    qd[i] = wp0;
    q[i] = th + T_motor / 1e6;
    vtg_system_set_state(sys, 0.0, q, qd);
    vtg_params_assign(p, "solver.integrator=zhai");
    vtg_integrator *it = NULL;
    CHECK_STATUS(vtg_integrator_create(ctx, p, sys, &it), VTG_OK, ctx, "Zhai integrator on the flexible system");
    size_t ch[2], rows = 45000, got = 0; /* 0.45 s: the spin transient decays with J / c_L = 0.09 s */
    vtg_system_find_channel(sys, "drive.mesh.dmf_N", &ch[0]);
    vtg_system_find_channel(sys, "ws.gear.speed", &ch[1]);
    double *buf = malloc(2 * rows * sizeof *buf);
    CHECK_STATUS(vtg_integrator_advance(it, rows, 1, 2, ch, buf, rows, &got), VTG_OK, ctx, "advance 0.45 s");
    double mf = 0, ms = 0;
    for (size_t r = rows / 2; r < got; ++r) {
      mf += buf[2 * r] / (rows - rows / 2);
      ms += buf[2 * r + 1] / (rows - rows / 2);
    }
    printf("     flexible wheelset: mean DMF %.1f N (static %.1f N), gear speed %.3f rad/s (%.3f)\n", mf,
           T_motor / 0.1034605, ms, Om0);
    CHECK_REL(mf, T_motor / 0.1034605, 0.01, "mean DMF carries the motor torque through the flexible gear seat");
    CHECK_REL(ms, Om0, 1e-05, "the gear seat turns with the wheelset");
    free(buf);
    vtg_integrator_destroy(it);
    free(q);
    free(qd);
  }
  vtg_system_destroy(sys);
  free(dofs);
  free(map);
  vtg_wheelset_destroy(ws);
}

/* The drive with housing DOFs (vtg_gear_transmission_add_drive, as the car uses it): the pinion coordinates
 * are relative to the housing, so a common vertical translation of pinion, housing and gear seat leaves the
 * DTE as it is (closed form: DTE depends on z_p - z_seat only), and a housing pitch that carries the pinion
 * (z_p = -s l_p beta) gives the DTE of the same absolute pinion displacement without housing motion. */
static double drive_dte(vtg_context *ctx, vtg_params *p, const double *qset, vtg_system **keep)
{
  vtg_system_builder *b = NULL;
  vtg_system_builder_create(ctx, p, &b);
  vtg_system_builder_set_gravity(b, 0.0);
  size_t w[3], h[3];
  const char *wn[3] = {"ws.y", "ws.z", "ws.rot"}, *hn[3] = {"gb.y", "gb.z", "gb.pitch"};
  for (int i = 0; i < 3; ++i) {
    vtg_system_builder_add_dof(b, wn[i], i == 2 ? 130.0 : 1600.0, i == 2 ? "rad" : "m", &w[i]);
    vtg_system_builder_add_dof(b, hn[i], i == 2 ? 20.0 : 400.0, i == 2 ? "rad" : "m", &h[i]);
  }
  double lp = 0, map[12] = {0};
  vtg_params_get(p, "gear.housing.pinion_offset", &lp);
  for (int r = 0; r < 3; ++r) map[r * 3 + r] = 1.0; /* y, z, rotation; roll row 0 */
  vtg_gear_drive_spec s = {0};
  s.prefix = "h";
  s.motor_pitch_dof = VTG_GEAR_NO_DOF;
  memcpy(s.housing_dofs, h, sizeof h);
  s.pinion_offset = lp; /* s l_p with the pinion ahead (s = +1, the default) */
  s.n_wheel_dofs = 3;
  s.wheel_dofs = w;
  s.wheel_map = map;
  s.caller_hints = 0;
  int rc = vtg_gear_transmission_add_drive(b, p, &s);
  vtg_system *sys = NULL;
  if (!rc) rc = vtg_system_build(b, &sys);
  vtg_system_builder_destroy(b);
  if (rc) return NAN;
  size_t n = vtg_system_dof_count(sys), i, ch;
  double *q = calloc(n, sizeof *q), *qd = calloc(n, sizeof *qd), dte = NAN;
  const char *names[4] = {"h.pinion.rot", "h.pinion.z", "gb.z", "gb.pitch"};
  const char *extra[2] = {"ws.z", NULL};
  for (int k = 0; k < 4; ++k)
    if (!vtg_system_find_dof(sys, names[k], &i)) q[i] = qset[k];
  if (!vtg_system_find_dof(sys, extra[0], &i)) q[i] = qset[4];
  vtg_system_set_state(sys, 0.0, q, qd);
  if (!vtg_system_evaluate(sys, NULL) && !vtg_system_find_channel(sys, "h.mesh.dte_m", &ch)) vtg_system_sample(sys, 1, &ch, &dte);
  free(q);
  free(qd);
  if (keep) *keep = sys;
  else vtg_system_destroy(sys);
  return dte;
}

static void housing(vtg_context *ctx, vtg_params *p)
{
  double lp = 0;
  vtg_params_get(p, "gear.housing.pinion_offset", &lp);
  const double th = 2e-4, dz = 3e-4, beta = 1e-3;
  const double base[5] = {th, 0, 0, 0, 0}, lifted[5] = {th, dz, dz, 0, dz};
  const double pitched[5] = {th, -lp * beta, 0, beta, 0}, absolute[5] = {th, -lp * beta, 0, 0, 0};
  vtg_system *sys = NULL;
  const double d0 = drive_dte(ctx, p, base, &sys), d1 = drive_dte(ctx, p, lifted, NULL);
  const double d2 = drive_dte(ctx, p, pitched, NULL), d3 = drive_dte(ctx, p, absolute, NULL);
  printf("     housing drive: DTE %.6e m; lifted %.3e m off; pitched %.6e vs absolute %.6e m\n", d0, d1 - d0, d2, d3);
  CHECK(isfinite(d0) && d0 > 0.0, "drive with housing DOFs builds and meshes (DTE %.3g m)", d0);
  CHECK(fabs(d1 - d0) <= 1e-15, "common lift of pinion, housing and gear seat leaves the DTE (%.2g m off)", d1 - d0);
  CHECK(fabs(d2 - d3) <= 1e-15 && fabs(d3 - d0) > 1e-7,
        "housing pitch carrying the pinion = the same absolute pinion z without housing motion (%.2g m off)", d2 - d3);
  size_t e;
  CHECK(sys && vtg_system_find_element(sys, "h.mesh", &e) == VTG_OK && vtg_system_find_element(sys, "h.motor", &e) != VTG_OK,
        "no motor component unless spec.motor is set");
  vtg_system_destroy(sys);
  /* argument errors */
  vtg_system_builder *b = NULL;
  vtg_system_builder_create(ctx, p, &b);
  size_t w;
  vtg_system_builder_add_dof(b, "w", 100, "rad", &w);
  const double map[4] = {0, 0, 1, 0};
  vtg_gear_drive_spec s = {0};
  s.prefix = "x";
  s.motor_pitch_dof = VTG_GEAR_NO_DOF;
  s.housing_dofs[0] = s.housing_dofs[1] = s.housing_dofs[2] = VTG_GEAR_NO_DOF;
  s.wheel_dofs = &w;
  s.wheel_map = map;
  CHECK_STATUS(vtg_gear_transmission_add_drive(b, p, NULL), VTG_E_INVALID_ARG, ctx, "NULL spec");
  CHECK_STATUS(vtg_gear_transmission_add_drive(b, p, &s), VTG_E_DIM, ctx, "no gear-seat DOF");
  s.n_wheel_dofs = 1;
  s.housing_dofs[1] = 99;
  CHECK_STATUS(vtg_gear_transmission_add_drive(b, p, &s), VTG_E_DIM, ctx, "unregistered housing DOF");
  s.housing_dofs[1] = VTG_GEAR_NO_DOF;
  s.pinion_speed = NAN;
  CHECK_STATUS(vtg_gear_transmission_add_drive(b, p, &s), VTG_E_NONFINITE, ctx, "NaN pinion speed");
  s.pinion_speed = 0.0;
  CHECK_STATUS(vtg_gear_transmission_add_drive(b, p, &s), VTG_OK, ctx, "fixed-housing drive without motor");
  vtg_system_builder_destroy(b);
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  vtg_params *p;
  vtg_params_create(ctx, &p);
  vtg_params_assign(p, "solver.integrator=rk4");
  vtg_params_assign(p, "solver.dt=1e-5");
  vtg_params_assign(p, "gear.pinion.eccentricity=1e-4");
  /* rig reference */
  vtg_gear_rig *rig = NULL;
  vtg_params_assign(p, "gear.rig.settle=0");
  vtg_params_assign(p, "gear.rig.duration=0.05");
  vtg_params_assign(p, "gear.rig.sample_rate=100000");
  CHECK_STATUS(vtg_gear_rig_create(ctx, p, &rig), VTG_OK, ctx, "reference rig");
  vtg_gear_rig_get(rig, "motor_torque", &T_motor);
  vtg_gear_rig_get(rig, "gear_speed", &Om0);
  vtg_gear_rig_get(rig, "pinion_speed", &wp0);
  size_t rows;
  vtg_gear_rig_rows(rig, &rows);
  double *rd = malloc(rows * VTG_GEAR_RIG_NCHAN * sizeof *rd);
  vtg_gear_rig_run(rig, rd, rows * VTG_GEAR_RIG_NCHAN);
  double rig_sep = 0;
  vtg_gear_rig_get(rig, "separations", &rig_sep);
  vtg_gear_rig_destroy(rig);
  chain_t c;
  CHECK_STATUS(build(ctx, p, &c), VTG_OK, ctx, "transmission chain builds into a system");
  if (!c.sys) return vtg_test_done();
  const char *dofs[] = {"drive.rotor.rot", "drive.pinion.y", "drive.pinion.z", "drive.pinion.phi", "drive.pinion.rot"};
  for (size_t i = 0; i < 5; ++i) {
    size_t d;
    CHECK_STATUS(vtg_system_find_dof(c.sys, dofs[i], &d), VTG_OK, ctx, dofs[i]);
  }
  size_t e;
  CHECK(vtg_system_find_element(c.sys, "drive.mesh", &e) == VTG_OK && strcmp(vtg_system_element_kind(c.sys, e), "gear_mesh") == 0,
        "mesh component of kind gear_mesh");
  const char *chans[] = {"drive.mesh.dmf_N", "drive.mesh.dte_m", "drive.mesh.stiffness_N_per_m", "drive.mesh.contact",
                         "drive.mesh.axial_force_N", "drive.motor.torque_N_m", "drive.coupling.moment"};
  for (size_t i = 0; i < sizeof chans / sizeof chans[0]; ++i) {
    size_t ch;
    CHECK_STATUS(vtg_system_find_channel(c.sys, chans[i], &ch), VTG_OK, ctx, chans[i]);
  }
  start(ctx, p, &c);
  vtg_integrator *it = NULL;
  CHECK_STATUS(vtg_integrator_create(ctx, p, c.sys, &it), VTG_OK, ctx, "RK4 integrator on the chain");
  size_t ch[2] = {c.ch_dmf, c.ch_contact}, got = 0;
  double *buf = malloc(rows * 2 * sizeof *buf);
  CHECK_STATUS(vtg_integrator_advance(it, rows, 1, 2, ch, buf, rows, &got), VTG_OK, ctx, "advance 0.05 s");
  /* rig row r is at t = r dt; integrator row r at (r + 1) dt */
  double maxd = 0, lo = INFINITY, hi = -INFINITY;
  for (size_t r = 0; r + 1 < rows && r < got; ++r) {
    double a = rd[(r + 1) * VTG_GEAR_RIG_NCHAN + VTG_GEAR_RIG_DMF], b2 = buf[2 * r];
    maxd = vtg_max(maxd, fabs(a - b2));
    lo = vtg_min(lo, a);
    hi = vtg_max(hi, a);
  }
  printf("     rig vs chain (RK4): max |DMF difference| %.3g N over a range of %.1f N\n", maxd, hi - lo);
  CHECK(maxd < 0.01 * (hi - lo), "chain on the solver's RK4 reproduces the stand-alone rig (pinion eccentricity)");
  size_t sep = 99, back = 99;
  CHECK_STATUS(vtg_gear_transmission_counters(c.sys, "drive", &sep, &back), VTG_OK, ctx, "counters");
  printf("     start transient: %zu separations (rig %.0f)\n", sep, rig_sep);
  CHECK((double)sep == rig_sep, "separations counted by the component commit = the rig's count");
  vtg_integrator_destroy(it);
  vtg_system_destroy(c.sys);
  /* Zhai's method (the solver's default) on the same chain */
  vtg_params_assign(p, "solver.integrator=zhai");
  build(ctx, p, &c);
  start(ctx, p, &c);
  CHECK_STATUS(vtg_integrator_create(ctx, p, c.sys, &it), VTG_OK, ctx, "Zhai integrator on the chain (stability check passes)");
  CHECK_STATUS(vtg_integrator_advance(it, rows, 1, 2, ch, buf, rows, &got), VTG_OK, ctx, "advance 0.05 s (Zhai)");
  double mz = 0, mr = 0, dz = 0;
  for (size_t r = 0; r + 1 < rows && r < got; ++r) {
    mz += buf[2 * r] / (rows - 1);
    mr += rd[(r + 1) * VTG_GEAR_RIG_NCHAN + VTG_GEAR_RIG_DMF] / (rows - 1);
    dz = vtg_max(dz, fabs(buf[2 * r] - rd[(r + 1) * VTG_GEAR_RIG_NCHAN + VTG_GEAR_RIG_DMF]));
  }
  printf("     Zhai: mean DMF %.2f N (rig %.2f N), max difference %.1f N\n", mz, mr, dz);
  CHECK_REL(mz, mr, 0.0001, "Zhai mean DMF = RK4 rig mean DMF (1e-4; achieved 8e-6)");
  CHECK(dz < 0.1 * (hi - lo), "Zhai DMF history within 10 %% of the range of the RK4 rig");
  /* torque setters */
  CHECK_STATUS(vtg_gear_transmission_set_torque(c.sys, "drive", 500.0), VTG_OK, ctx, "set constant torque");
  CHECK_STATUS(vtg_gear_transmission_set_torque(c.sys, "nodrive", 500.0), VTG_E_UNKNOWN_KEY, ctx, "unknown transmission");
  CHECK_STATUS(vtg_gear_transmission_set_torque(c.sys, "drive", NAN), VTG_E_NONFINITE, ctx, "NaN torque");
  double w[2] = {0, 1000}, t2[2] = {900, 700}, wbad[2] = {5, 5};
  CHECK_STATUS(vtg_gear_transmission_set_torque_table(c.sys, "drive", w, t2, 1), VTG_E_DIM, ctx, "table of one point");
  CHECK_STATUS(vtg_gear_transmission_set_torque_table(c.sys, "drive", wbad, t2, 2), VTG_E_RANGE, ctx, "table not increasing");
  CHECK_STATUS(vtg_gear_transmission_set_torque_table(c.sys, "drive", w, t2, 2), VTG_OK, ctx, "torque table");
  size_t chm;
  vtg_system_find_channel(c.sys, "drive.motor.torque_N_m", &chm);
  double tv;
  vtg_integrator_step(it);
  vtg_system_sample(c.sys, 1, &chm, &tv);
  CHECK_NEAR(tv, 900 - 200 * wp0 / 1000, 2.0, "table torque at the rotor speed");
  CHECK_STATUS(vtg_gear_transmission_set_torque_callback(c.sys, "drive", NULL, NULL), VTG_OK, ctx, "callback NULL restores constant");
  CHECK_STATUS(vtg_gear_transmission_counters(c.sys, "load", &sep, &back), VTG_E_UNKNOWN_KEY, ctx, "counters of a non-transmission");
  vtg_integrator_destroy(it);
  vtg_system_destroy(c.sys);
  flexible(ctx, p);
  housing(ctx, p);
  /* add errors */
  vtg_system_builder *b = NULL;
  vtg_system_builder_create(ctx, p, &b);
  CHECK_STATUS(vtg_gear_transmission_add(b, p, "d", NULL, NULL, NULL, "no.such.dof", NULL, NULL, 100), VTG_E_UNKNOWN_KEY,
               ctx, "unknown wheel DOF");
  CHECK_STATUS(vtg_gear_transmission_add(b, p, NULL, NULL, NULL, NULL, "x", NULL, NULL, 100), VTG_E_INVALID_ARG, ctx,
               "NULL prefix");
  size_t d;
  vtg_system_builder_add_dof(b, "w", 100, "rad", &d);
  CHECK_STATUS(vtg_gear_transmission_add(b, p, "d", "no.marker", NULL, NULL, "w", NULL, NULL, 100), VTG_E_UNKNOWN_KEY, ctx,
               "unknown motor shaft marker");
  CHECK_STATUS(vtg_gear_transmission_add(b, p, "e", NULL, NULL, NULL, "w", NULL, NULL, INFINITY), VTG_E_NONFINITE, ctx,
               "infinite torque");
  CHECK_STATUS(vtg_gear_transmission_add(NULL, p, "e", NULL, NULL, NULL, "w", NULL, NULL, 1), VTG_E_INVALID_ARG, NULL, "NULL builder");
  vtg_system_builder_destroy(b);
  free(buf);
  free(rd);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
