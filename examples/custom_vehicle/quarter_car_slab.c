/* A quarter car on the slab track through the public builder and the wheel-rail coupling (coupling.h): one rigid
 * wheelset, a sprung mass (an eighth of the car body and half a bogie frame of Wang et al. Table 3) on two primary
 * springs, the slab track with the Chinese high-speed irregularity (track.* keys), S1002 on CHN60 (contact.* keys),
 * Zhai's method.
 * Prints the static start and the wheel forces' statistics after 0.05 s of running.
 *
 * Usage: example_quarter_car_slab [key=value ...]   e.g. vehicle.run.speed=69.44 (m/s)  */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "vtgear/vtgear.h"

enum { STEPS = 200, SETTLE = 25, RECORD = 50 }; /* chunks of STEPS steps of 1e-5 s: 0.05 s, then 0.1 s */
static const char *const CHANNELS[] = {"wheel_rail1.left.normal", "wheel_rail1.right.normal", "wheel_rail1.left.fy",
                                       "sprung.z.acc"};
enum { NCH = sizeof CHANNELS / sizeof CHANNELS[0] };

/* The vehicle: body "wheelset" (6 DOF), body "sprung" (vertical only) on two springs at the axle boxes. */
static int build_vehicle(vtg_system_builder *b, double m_sprung, double g)
{
  const double m_ws = 1627.0, r0 = 0.46, span = 1.0, kz = 1.1e6, c = 2.0e4, kxy[2] = {1.71e7, 6.1e6};
  int rc = vtg_system_builder_add_body(b, "wheelset", m_ws, 825.0, 132.0, 830.0, VTG_COORD_ALL, NULL);
  if (!rc) rc = vtg_system_builder_add_body(b, "sprung", m_sprung, 1.0, 1.0, 1.0, VTG_COORD_Z, NULL);
  for (int s = 0; s < 2 && !rc; ++s) {
    char a[32], w[32], e[32];
    const double y = s == 0 ? span : -span;
    snprintf(a, sizeof a, "sprung.box%d", s);
    snprintf(w, sizeof w, "wheelset.box%d", s);
    snprintf(e, sizeof e, "primary%d", s);
    /* the box marker follows the wheelset's spin: fine for springs on the axle centre line (x = z = 0) */
    const double k[3] = {kxy[0], kxy[1], kz}, cc[3] = {0.0, 0.0, c}, f0[3] = {0.0, 0.0, 0.5 * m_sprung * g};
    if (!rc) rc = vtg_system_builder_add_marker(b, "sprung", a, 0.0, y, r0);
    if (!rc) rc = vtg_system_builder_add_marker(b, "wheelset", w, 0.0, y, 0.0);
    if (!rc) rc = vtg_system_builder_add_spring_damper(b, e, a, w, k, cc, f0); /* preloaded with its share */
  }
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
  double *q = NULL, *data = NULL, speed = 0.0, g = 0.0, dz = 0.0;
  const double m_sprung = 37200.0 / 8.0 + 2700.0 / 2.0;
  int rc = vtg_context_create(&ctx);
  if (!rc) rc = vtg_params_create(ctx, &p);
  if (!rc) rc = vtg_params_assign(p, "track.irregularity.spectrum=chinese-hsr"); /* the rails' random geometry */
  for (int i = 1; i < argc && !rc; ++i) rc = vtg_params_assign(p, argv[i]);
  if (!rc) rc = vtg_params_get(p, "vehicle.run.speed", &speed);
  if (!rc) rc = vtg_params_get(p, "core.gravity", &g);
  if (!rc) rc = vtg_params_assign(p, "solver.dt=1e-5"); /* the track's shear branches and the creep damping */
  const double axle_load = (m_sprung + 1627.0) * g;
  /* 1. the vehicle, 2. its wheelset on the coupling, 3. the slab track under it */
  if (!rc) rc = vtg_system_builder_create(ctx, p, &b);
  if (!rc) rc = build_vehicle(b, m_sprung, g);
  if (!rc) rc = vtg_wheel_rail_coupling_create(ctx, p, speed, 0.46, &wr);
  const vtg_coupling_wheelset ws = {"wheel_rail1", "wheelset", 0.0, 0.0, 0.5 * axle_load, 0.5 * axle_load, NULL, 0};
  if (!rc) rc = vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws);
  if (!rc) rc = vtg_wheel_rail_coupling_add_slab_track(wr, b, p, "track");
  if (!rc) rc = vtg_system_build(b, &sys);
  if (!rc) rc = vtg_wheel_rail_coupling_bind(wr, sys);
  /* 4. static start: track deflected under the wheels, the bodies lowered onto it; the step limit checked */
  const size_t n = sys ? vtg_system_dof_count(sys) : 0;
  if (!rc && !(q = calloc(n, sizeof *q))) rc = VTG_E_NOMEM;
  if (!rc) rc = vtg_wheel_rail_coupling_static_start(wr, sys, q, n, &dz);
  if (!rc) rc = vtg_system_set_state(sys, 0.0, q, NULL);
  double dt = 0.0;
  if (!rc) rc = vtg_wheel_rail_coupling_creep_check(wr, sys, p, NULL, &dt);
  if (!rc) rc = vtg_integrator_create(ctx, p, sys, &it);
  size_t ch[NCH], rows = 0;
  for (int k = 0; k < NCH && !rc; ++k) rc = vtg_system_find_channel(sys, CHANNELS[k], &ch[k]);
  if (!rc && !(data = malloc((size_t)RECORD * STEPS * NCH * sizeof *data))) rc = VTG_E_NOMEM;
  if (!rc) printf("quarter car on the slab track at %.1f km/h: %zu DOFs, static lowering %.2f um, dt %.3g s\n",
                  3.6 * speed, n, -1e6 * dz, dt);
  /* 5. run: the track window follows the wheelset between chunks */
  for (int k = 0; k < SETTLE + RECORD && !rc; ++k) {
    size_t got = 0;
    rc = vtg_wheel_rail_coupling_follow(wr, sys, NULL);
    if (!rc && k < SETTLE) rc = vtg_integrator_advance(it, STEPS, STEPS, 0, NULL, NULL, 0, NULL);
    else if (!rc) rc = vtg_integrator_advance(it, STEPS, 1, NCH, ch, data + rows * NCH, STEPS, &got);
    rows += got;
  }
  for (int c = 0; c < NCH && !rc; ++c) {
    double *col = malloc(rows * sizeof *col), mean = 0, rms = 0, mn = 0, mx = 0;
    if (!col) {
      rc = VTG_E_NOMEM;
      break;
    }
    for (size_t r = 0; r < rows; ++r) col[r] = data[r * NCH + c];
    rc = vtg_signal_stats(ctx, col, rows, &mean, &rms, &mn, &mx);
    free(col);
    if (!rc) printf("%-26s mean %12.6g  rms %12.6g  min %12.6g  max %12.6g\n", CHANNELS[c], mean, rms, mn, mx);
  }
  if (!rc) printf("static wheel load %.1f N (%zu samples over %.2f s)\n", 0.5 * axle_load, rows, rows * 1e-5);
  if (rc) fprintf(stderr, "example_quarter_car_slab: %s: %s\n", vtg_status_string(rc), vtg_context_last_message(ctx));
  free(q);
  free(data);
  vtg_integrator_destroy(it);
  vtg_system_destroy(sys);
  vtg_system_builder_destroy(b);
  vtg_wheel_rail_coupling_destroy(wr);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc ? 1 : 0;
}
