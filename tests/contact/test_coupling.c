/* The wheel-rail coupling through the public API only (include/vtgear/coupling.h): a wheelset with a sprung mass on
 * the rigid track, on a prescribed user rail and on a user rail with its own DOFs; the static start carries the
 * weight, the reactions on the user's rail equal the wheel loads, and the errors name their cause. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "vtgear/vtgear.h"

static const double G = 9.81, M_WS = 1627.0, M_SPRUNG = 6000.0, V = 83.3333, R0 = 0.46;

/* a prescribed rail: both rail heads 1 mm low, at rest */
static int low_rail(void *user, double t, double x, const double *q, const double *qd, size_t n, double rail[12])
{
  (void)user, (void)t, (void)x, (void)q, (void)qd, (void)n;
  memset(rail, 0, 12 * sizeof *rail);
  rail[VTG_RS_Z] = rail[VTG_RS_N + VTG_RS_Z] = -1e-3;
  return VTG_OK;
}
/* a rail of two DOFs (left and right head, vertical), loaded by the wheels */
static int dof_rail(void *user, double t, double x, const double *q, const double *qd, size_t n, double rail[12])
{
  (void)user, (void)t, (void)x, (void)n;
  memset(rail, 0, 12 * sizeof *rail);
  for (int s = 0; s < 2; ++s) {
    rail[s * VTG_RS_N + VTG_RS_Z] = q[s];
    rail[s * VTG_RS_N + VTG_RS_VZ] = qd[s];
  }
  return VTG_OK;
}
static int dof_rail_load(void *user, double t, double x, const double fy[2], const double fz[2], const double mx[2],
                         double *f, size_t n)
{
  (void)user, (void)t, (void)x, (void)fy, (void)mx, (void)n;
  f[0] += fz[0];
  f[1] += fz[1];
  return VTG_OK;
}

/* kind 0 rigid track, 1 prescribed low rail, 2 rail with DOFs; on success *sys, *wr */
static int build(vtg_context *ctx, const vtg_params *p, int kind, vtg_system **sys, vtg_wheel_rail_coupling **wr)
{
  vtg_system_builder *b = NULL;
  size_t rail0 = 0;
  int rc = vtg_system_builder_create(ctx, p, &b);
  if (!rc) rc = vtg_system_builder_add_body(b, "wheelset", M_WS, 825.0, 132.0, 830.0, VTG_COORD_ALL, NULL);
  if (!rc) rc = vtg_system_builder_add_body(b, "sprung", M_SPRUNG, 1.0, 1.0, 1.0, VTG_COORD_Z, NULL);
  for (int s = 0; s < 2 && !rc; ++s) {
    const double y = s ? -1.0 : 1.0, k[3] = {1.7e7, 6e6, 1.1e6}, c[3] = {0, 0, 2e4}, f0[3] = {0, 0, 0.5 * M_SPRUNG * G};
    char a[16], w[16], e[16];
    snprintf(a, sizeof a, "sprung.%d", s);
    snprintf(w, sizeof w, "wheelset.%d", s);
    snprintf(e, sizeof e, "primary%d", s);
    if (!rc) rc = vtg_system_builder_add_marker(b, "sprung", a, 0.0, y, 0.46);
    if (!rc) rc = vtg_system_builder_add_marker(b, "wheelset", w, 0.0, y, 0.0);
    if (!rc) rc = vtg_system_builder_add_spring_damper(b, e, a, w, k, c, f0);
  }
  if (kind == 2) { /* two rail heads of 50 kg on 1e9 N/m to the ground */
    if (!rc) rc = vtg_system_builder_add_dof(b, "rail.left.z", 50.0, "m", &rail0);
    if (!rc) rc = vtg_system_builder_add_dof(b, "rail.right.z", 50.0, "m", NULL);
    for (int s = 0; s < 2 && !rc; ++s) rc = vtg_system_builder_add_linear(b, rail0 + s, rail0 + s, 1e9, 1e4);
  }
  const double w = 0.5 * (M_WS + M_SPRUNG) * G;
  const vtg_coupling_wheelset ws = {"wheel_rail1", "wheelset", 0.0, 0.0, w, w, NULL, 0};
  if (!rc) rc = vtg_wheel_rail_coupling_create(ctx, p, V, R0, wr);
  if (!rc) rc = vtg_wheel_rail_coupling_add_wheelset(*wr, b, &ws);
  if (!rc && kind == 0) rc = vtg_wheel_rail_coupling_add_rigid_track(*wr, b);
  const vtg_rail_interface low = {low_rail, NULL, NULL, 0, 0}, dofs = {dof_rail, dof_rail_load, NULL, rail0, 2};
  if (!rc && kind > 0) rc = vtg_wheel_rail_coupling_add_rail(*wr, b, kind == 1 ? &low : &dofs);
  if (!rc) rc = vtg_system_build(b, sys);
  if (!rc) rc = vtg_wheel_rail_coupling_bind(*wr, *sys);
  vtg_system_builder_destroy(b);
  return rc;
}

static double channel(vtg_system *sys, const char *name)
{
  size_t i = 0;
  double v = NAN;
  if (vtg_system_find_channel(sys, name, &i) == VTG_OK) vtg_system_sample(sys, 1, &i, &v);
  return v;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  vtg_context_create(&ctx);
  vtg_params_create(ctx, &p);
  vtg_params_set(p, "core.gravity", G);
  const double w = 0.5 * (M_WS + M_SPRUNG) * G;
  for (int kind = 0; kind < 3; ++kind) {
    static const char *const what[3] = {"rigid track", "prescribed rail 1 mm low", "rail with its own DOFs"};
    vtg_system *sys = NULL;
    vtg_wheel_rail_coupling *wr = NULL;
    CHECK_STATUS(build(ctx, p, kind, &sys, &wr), VTG_OK, ctx, what[kind]);
    const size_t n = sys ? vtg_system_dof_count(sys) : 0;
    double *q = calloc(n + 1, sizeof *q), *qdd = calloc(n + 1, sizeof *qdd), dz = 0.0, z0 = 0.0;
    double loads[2] = {0, 0};
    CHECK_STATUS(vtg_wheel_rail_coupling_static_loads(wr, sys, q, n, loads), VTG_OK, ctx, "static loads");
    CHECK_REL(loads[0], w, 1e-9, "static load of the left wheel from the system = (m_ws + m_sprung) g / 2");
    CHECK_REL(loads[1], w, 1e-9, "static load of the right wheel from the system");
    CHECK_STATUS(vtg_wheel_rail_coupling_static_start(wr, sys, q, n, &dz), VTG_OK, ctx, "static start");
    CHECK_STATUS(vtg_wheel_rail_coupling_contact_approach(wr, 0, 2 * w, &z0), VTG_OK, ctx, "contact approach");
    CHECK(dz == z0 && z0 < 0 && z0 > -2e-4, "%s: bodies lowered by the contact approach (%.2f um)", what[kind],
          -1e6 * dz);
    size_t iz = 0, ir = 0;
    vtg_system_find_dof(sys, "wheelset.z", &iz);
    if (kind == 1) /* the rail is 1 mm low: lower the bodies by as much */
      for (size_t i = 0; i < n; ++i) q[i] += strstr(vtg_system_dof_name(sys, i), ".z") ? -1e-3 : 0.0;
    if (kind == 2 && !vtg_system_find_dof(sys, "rail.left.z", &ir)) /* the rail deflected under its static load */
      for (size_t i = 0; i < n; ++i) {
        if (i == ir || i == ir + 1) q[i] = -w / 1e9;
        else if (strstr(vtg_system_dof_name(sys, i), ".z")) q[i] += -w / 1e9;
      }
    vtg_system_set_state(sys, 0.0, q, NULL);
    CHECK_STATUS(vtg_system_evaluate(sys, qdd), VTG_OK, ctx, "evaluate at the static start");
    const double nl = channel(sys, "wheel_rail1.left.normal"), nr = channel(sys, "wheel_rail1.right.normal");
    CHECK_REL(nl, w, 1e-3, "left wheel carries its static load");
    CHECK_REL(nr, w, 1e-3, "right wheel carries its static load");
    CHECK(fabs(qdd[iz]) < 5e-3 * G, "%s: wheelset at rest vertically (qdd_z %.3g m/s^2)", what[kind], qdd[iz]);
    if (kind == 2) { /* action = reaction: the rail heads take the wheels' vertical forces */
      const double fz = channel(sys, "wheel_rail1.left.fz"), f_rail = 50.0 * qdd[ir] - (-1e9 * (-w / 1e9));
      CHECK_REL(f_rail, -fz, 1e-9, "force on the left rail head = - vertical wheel force");
    }
    if (kind == 0) {
      double rate = 0.0;
      CHECK_STATUS(vtg_wheel_rail_coupling_creep_rate(wr, sys, p, &rate, 1), VTG_E_STATE, ctx, "creep rate: slab only");
      CHECK_STATUS(vtg_wheel_rail_coupling_static_start(wr, sys, q, n + 1, NULL), VTG_E_DIM, ctx, "wrong state size");
      int shifted = 1;
      CHECK(vtg_wheel_rail_coupling_follow(wr, sys, &shifted) == VTG_OK && !shifted,
            "follow: a no-op on the rigid track");
    }
    free(q);
    free(qdd);
    vtg_system_destroy(sys);
    vtg_wheel_rail_coupling_destroy(wr);
  }

  /* ---- errors */
  vtg_system_builder *b = NULL;
  vtg_wheel_rail_coupling *wr = NULL;
  vtg_system_builder_create(ctx, p, &b);
  vtg_system_builder_add_body(b, "ws", M_WS, 825.0, 132.0, 830.0, VTG_COORD_ALL, NULL);
  CHECK_STATUS(vtg_wheel_rail_coupling_create(ctx, p, -1.0, R0, &wr), VTG_E_RANGE, ctx, "negative speed");
  CHECK(wr == NULL, "no coupling after a failure");
  CHECK_STATUS(vtg_wheel_rail_coupling_create(ctx, p, V, R0, &wr), VTG_OK, ctx, "coupling");
  vtg_coupling_wheelset ws = {"wheel_rail1", "nobody", 0.0, 0.0, w, w, NULL, 0};
  CHECK_STATUS(vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws), VTG_E_UNKNOWN_KEY, ctx, "unknown body");
  CHECK_STATUS(vtg_wheel_rail_coupling_add_rigid_track(wr, b), VTG_E_STATE, ctx, "a track without wheelsets");
  ws.body = "ws";
  ws.load_left = 0.0;
  CHECK(vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws) != VTG_OK, "zero static load refused (%s)",
        vtg_context_last_message(ctx));
  ws.load_left = w;
  CHECK_STATUS(vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws), VTG_OK, ctx, "wheelset 'ws'");
  const vtg_rail_interface none = {NULL, NULL, NULL, 0, 0};
  CHECK_STATUS(vtg_wheel_rail_coupling_add_rail(wr, b, &none), VTG_E_INVALID_ARG, ctx, "rail without a state");
  CHECK_STATUS(vtg_wheel_rail_coupling_add_rigid_track(wr, b), VTG_OK, ctx, "rigid track");
  CHECK_STATUS(vtg_wheel_rail_coupling_add_rigid_track(wr, b), VTG_E_STATE, ctx, "a second track");
  CHECK_STATUS(vtg_wheel_rail_coupling_add_wheelset(wr, b, &ws), VTG_E_STATE, ctx, "a wheelset after the track");
  vtg_system_builder_destroy(b);
  vtg_wheel_rail_coupling_destroy(wr);
  vtg_wheel_rail_coupling_destroy(NULL);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
