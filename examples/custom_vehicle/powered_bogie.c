/* A single powered bogie on the slab track through the public API: frame (carrying half a car body), two rigid
 * wheelsets on primary springs, a frame-hung motor driving wheelset 1 through the flexible coupling and helical
 * gear pair of gear.h (vtg_gear_transmission_add_mapped, Wang et al. Table 1), both wheelsets on the slab track
 * through the wheel-rail coupling (coupling.h), static wheel loads from the built system. The pinion seat is rigid
 * on the axle (no housing DOFs); a constant resistance on the frame balances the tractive force. Prints the mean
 * and RMS of the dynamic mesh force and of the wheel forces after 0.05 s of running.
 *
 * Usage: example_powered_bogie [key=value ...]   e.g. gear.pinion.eccentricity=1e-4 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "vtgear/vtgear.h"

enum { STEPS = 200, SETTLE = 25, RECORD = 50 }; /* chunks of STEPS steps of 1e-5 s */
static const char *const CHANNELS[] = {"drive.mesh.dmf_N", "wheel_rail1.left.normal", "wheel_rail1.left.fx",
                                       "wheel_rail2.left.normal", "frame.z.acc"};
enum { NCH = sizeof CHANNELS / sizeof CHANNELS[0] };
static const double R0 = 0.46, LT = 1.25, M_FRAME = 2700.0 + 37200.0 / 2.0, M_MOTOR = 525.0;
static const double TORQUE = 1000.0; /* N m, constant */

/* an axle marker (first DOF of the wheelset): follows the wheelset's translations, roll and yaw, not its spin (u = u_cg + (phi, 0, psi) x r) */
static int axle_marker(vtg_system_builder *b, size_t first, const char *name, double rx, double ry, double rz)
{
  const size_t d[5] = {first, first + 1, first + 2, first + 3, first + 5};
  const double g[15] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -rz, ry, -ry, rx, 0};
  return vtg_system_builder_add_linear_marker(b, name, 5, d, g);
}

static int build_bogie(vtg_system_builder *b, const vtg_params *p, double m_gear, double i_gear, double g)
{
  const double kp[3] = {1.71e7, 6.1e6, 1.1e6}, cp[3] = {0, 0, 2e4}, km[3] = {3e7, 3e7, 3e7}, cm[3] = {3e3, 3e3, 3e3};
  size_t wf[2] = {0, 0}; /* first DOF of each wheelset */
  int rc = vtg_system_builder_add_body(b, "frame", M_FRAME, 56000.0, 700000.0, 700000.0, VTG_COORD_ALL, NULL);
  for (int j = 0; j < 2 && !rc; ++j) { /* wheelset 1 at x = +LT carries the gear wheel */
    char ws[16], a[48], w[48], e[48];
    snprintf(ws, sizeof ws, "wheelset%d", j + 1);
    rc = vtg_system_builder_add_body(b, ws, 1627.0 + (j ? 0 : m_gear), 825.0, 132.0 + (j ? 0 : i_gear), 830.0,
                                     VTG_COORD_ALL, &wf[j]);
    for (int s = 0; s < 2 && !rc; ++s) {
      const double x = j ? -LT : LT, y = s ? -1.0 : 1.0, f0[3] = {0, 0, 0.25 * (M_FRAME + M_MOTOR) * g};
      snprintf(a, sizeof a, "frame.box%d%d", j, s);
      snprintf(w, sizeof w, "%s.box%d", ws, s);
      snprintf(e, sizeof e, "primary%d%d", j, s);
      if (!rc) rc = vtg_system_builder_add_marker(b, "frame", a, x, y, 0.0);
      if (!rc) rc = axle_marker(b, wf[j], w, 0.0, y, 0.0);
      if (!rc) rc = vtg_system_builder_add_spring_damper(b, e, a, w, kp, cp, f0);
    }
  }
  /* the motor on the frame on two mounts 0.4 m apart, its shaft end in line with the pinion (0.38 m ahead of
   * axle 1, towards the centre, in the gear plane y = 0.42 m) */
  const double xm = LT - 0.38, f0[3] = {0, 0, 0.5 * M_MOTOR * g};
  if (!rc) rc = vtg_system_builder_add_body(b, "motor", M_MOTOR, 30, 30, 30, VTG_COORD_X | VTG_COORD_Y | VTG_COORD_Z |
                                            VTG_COORD_PITCH, NULL);
  for (int m = 0; m < 2 && !rc; ++m) {
    const char *fm = m ? "frame.motor1" : "frame.motor0", *mm = m ? "motor.mount1" : "motor.mount0";
    rc = vtg_system_builder_add_marker(b, "frame", fm, xm + (m ? -0.2 : 0.2), 0.42, 0.0);
    if (!rc) rc = vtg_system_builder_add_marker(b, "motor", mm, m ? -0.2 : 0.2, 0.0, 0.0);
    if (!rc) rc = vtg_system_builder_add_spring_damper(b, m ? "motor_mount1" : "motor_mount0", fm, mm, km, cm, f0);
  }
  if (!rc) rc = vtg_system_builder_add_marker(b, "motor", "motor.shaft", 0.0, 0.0, 0.0);
  if (!rc) rc = axle_marker(b, wf[0], "wheelset1.pinion_seat", -0.38, 0.42, 0.0);
  /* the gear seat at y = 0.42 m on axle 1: y, z + 0.42 roll and the axle angle of its six coordinates */
  const size_t dofs[6] = {wf[0], wf[0] + 1, wf[0] + 2, wf[0] + 3, wf[0] + 4, wf[0] + 5};
  double map[18] = {0};
  map[1] = map[6 + 2] = map[12 + 4] = 1.0;
  map[6 + 3] = 0.42;
  if (!rc) rc = vtg_gear_transmission_add_mapped(b, p, "drive", "motor.shaft", "motor.beta", "wheelset1.pinion_seat", 6,
                                                 dofs, map, TORQUE);
  return rc;
}

int main(int argc, char **argv)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  vtg_system_builder *b = NULL;
  vtg_system *sys = NULL;
  vtg_integrator *it = NULL;
  vtg_wheel_rail_coupling *wr = NULL;
  vtg_gear_pair *pair = NULL;
  double *q = NULL, *qd = NULL, *data = NULL, V = 0, g = 0, ratio = 0, mg = 0, ig = 0, mp = 0, rb1 = 0;
  int rc = vtg_context_create(&ctx);
  if (!rc) rc = vtg_params_create(ctx, &p);
  if (!rc) rc = vtg_params_assign(p, "track.irregularity.spectrum=chinese-hsr");
  for (int i = 1; i < argc && !rc; ++i) rc = vtg_params_assign(p, argv[i]);
  if (!rc) rc = vtg_params_assign(p, "solver.dt=1e-5");
  if (!rc) rc = vtg_params_get(p, "vehicle.run.speed", &V);
  if (!rc) rc = vtg_params_get(p, "core.gravity", &g);
  if (!rc) rc = vtg_gear_pair_create(ctx, p, &pair);
  static const char *const gk[5] = {"ratio", "mass_wheel", "inertia_wheel", "mass_pinion", "base_radius_pinion"};
  double *gv[5] = {&ratio, &mg, &ig, &mp, &rb1};
  for (int k = 0; k < 5 && !rc; ++k) rc = vtg_gear_pair_get(pair, gk[k], gv[k]);
  if (!rc) rc = vtg_system_builder_create(ctx, p, &b);
  if (!rc) rc = build_bogie(b, p, mg, ig, g);
  size_t fx = 0; /* the running resistance on the frame balances the tractive force T i / r0 */
  if (!rc) rc = vtg_system_builder_find_dof(b, "frame.x", &fx);
  if (!rc) rc = vtg_system_builder_add_load(b, fx, -TORQUE * ratio / R0);
  if (!rc) rc = vtg_wheel_rail_coupling_create(ctx, p, V, R0, &wr);
  for (int j = 0; j < 2 && !rc; ++j) {
    const double w = 0.5 * (0.5 * (M_FRAME + M_MOTOR) + 1627.0 + (j ? 0.0 : mg + mp)) * g; /* estimate */
    const vtg_coupling_wheelset ws = {j ? "wheel_rail2" : "wheel_rail1", j ? "wheelset2" : "wheelset1",
                                      j ? -LT : LT, 0.0, w, w, NULL, j == 0 /* the drive turns axle 1 */};
    rc = vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws);
  }
  if (!rc) rc = vtg_wheel_rail_coupling_add_slab_track(wr, b, p, "track");
  if (!rc) rc = vtg_system_build(b, &sys);
  if (!rc) rc = vtg_wheel_rail_coupling_bind(wr, sys);
  const size_t n = sys ? vtg_system_dof_count(sys) : 0;
  if (!rc && (!(q = calloc(n, sizeof *q)) || !(qd = calloc(n, sizeof *qd)))) rc = VTG_E_NOMEM;
  double wl[4] = {0}; /* the static wheel loads the bogie puts down, from the built system */
  if (!rc) rc = vtg_wheel_rail_coupling_static_loads(wr, sys, q, n, wl);
  if (!rc) rc = vtg_wheel_rail_coupling_static_start(wr, sys, q, n, NULL);
  static const char *const spin[3] = {"wheelset1.beta", "drive.pinion.rot", "drive.rotor.rot"};
  for (int k = 0; k < 3 && !rc; ++k) { /* rolling at V: axle V / r0, pinion and rotor i times faster */
    size_t i = 0;
    if (!(rc = vtg_system_find_dof(sys, spin[k], &i))) qd[i] = (k ? ratio : 1.0) * V / R0;
  }
  if (!rc) rc = vtg_system_set_state(sys, 0.0, q, qd);
  if (!rc) rc = vtg_integrator_create(ctx, p, sys, &it);
  size_t ch[NCH], rows = 0;
  for (int k = 0; k < NCH && !rc; ++k) rc = vtg_system_find_channel(sys, CHANNELS[k], &ch[k]);
  if (!rc && !(data = malloc((size_t)RECORD * STEPS * NCH * sizeof *data))) rc = VTG_E_NOMEM;
  for (int k = 0; k < SETTLE + RECORD && !rc; ++k) { /* the track window follows the bogie between chunks */
    size_t got = 0;
    rc = vtg_wheel_rail_coupling_follow(wr, sys, NULL);
    if (!rc && k < SETTLE) rc = vtg_integrator_advance(it, STEPS, STEPS, 0, NULL, NULL, 0, NULL);
    else if (!rc) rc = vtg_integrator_advance(it, STEPS, 1, NCH, ch, data + rows * NCH, STEPS, &got);
    rows += got;
  }
  if (!rc) printf("powered bogie on the slab track at %.1f km/h: %zu DOFs, motor torque %.0f N m, i = %.4f\n"
                  "static wheel loads %.1f / %.1f N (axle 1), %.1f / %.1f N (axle 2)\n",
                  3.6 * V, n, TORQUE, ratio, wl[0], wl[1], wl[2], wl[3]);
  for (int c = 0; c < NCH && !rc; ++c) {
    double s = 0, s2 = 0;
    for (size_t r = 0; r < rows; ++r) s += data[r * NCH + c], s2 += data[r * NCH + c] * data[r * NCH + c];
    printf("%-24s mean %12.6g  rms %12.6g\n", CHANNELS[c], s / rows, sqrt(s2 / rows));
  }
  if (!rc) printf("static mesh force T_m / r_b1 %.1f N, tractive force T_m i / r0 %.1f N (%zu samples)\n",
                  TORQUE / rb1, TORQUE * ratio / R0, rows);
  if (rc) fprintf(stderr, "example_powered_bogie: %s: %s\n", vtg_status_string(rc), vtg_context_last_message(ctx));
  free(q), free(qd), free(data);
  vtg_integrator_destroy(it);
  vtg_system_destroy(sys);
  vtg_system_builder_destroy(b);
  vtg_wheel_rail_coupling_destroy(wr);
  vtg_gear_pair_destroy(pair);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc ? 1 : 0;
}
