/* The public transmission calls of include/vtgear/gear.h around the drive components of gear_drive.c: the two
 * short forms of vtg_gear_transmission_add_drive (a fixed housing, absolute angles, the motor component) and
 * the queries and torque laws of a built system's transmission. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "core/internal.h"
#include "solver/component.h"
#include "vtgear/gear.h"
#include "gear/gear_drive.h"

#define NONE VTG_GEAR_NO_DOF

static int find(vtg_system_builder *b, vtg_context *ctx, const char *name, const char *what, size_t *dof)
{
  if (!name) {
    *dof = NONE;
    return VTG_OK;
  }
  if (vtg_system_builder_find_dof(b, name, dof))
    return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "vtg_gear_transmission_add: %s DOF '%s' is not registered", what, name);
  return VTG_OK;
}

/* The short forms: seat rows y, z, rotation given (3 x n), roll held 0. */
static int add_short(vtg_system_builder *b, const vtg_params *params, const char *prefix, const char *motor_shaft_marker,
                     size_t mpitch, const char *pinion_seat_marker, size_t n, const size_t *dofs, const double *map3,
                     double motor_torque)
{
  vtg_context *ctx = vtg__builder_context(b);
  double *map = vtg__calloc(ctx, 4 * n, sizeof *map);
  if (!map) return VTG_E_NOMEM;
  memcpy(map, map3, 3 * n * sizeof *map);
  vtg_gear_drive_spec s = {0};
  s.prefix = prefix;
  s.motor_shaft_marker = motor_shaft_marker;
  s.pinion_seat_marker = pinion_seat_marker;
  s.motor_pitch_dof = mpitch;
  s.housing_dofs[0] = s.housing_dofs[1] = s.housing_dofs[2] = NONE;
  s.n_wheel_dofs = n;
  s.wheel_dofs = dofs;
  s.wheel_map = map;
  s.motor = 1;
  s.motor_torque = motor_torque;
  int rc = vtg_gear_transmission_add_drive(b, params, &s);
  vtg__free(map);
  return rc;
}

int vtg_gear_transmission_add(vtg_system_builder *b, const vtg_params *params, const char *prefix,
                              const char *motor_shaft_marker, const char *motor_pitch_dof,
                              const char *pinion_seat_marker, const char *wheel_rot_dof, const char *wheel_y_dof,
                              const char *wheel_z_dof, double motor_torque)
{
  const char *fn = "vtg_gear_transmission_add";
  if (!b) return VTG_E_INVALID_ARG;
  vtg_context *ctx = vtg__builder_context(b);
  int rc = vtg__check_ptr(ctx, params, fn, "params");
  if (!rc) rc = vtg__check_ptr(ctx, prefix, fn, "prefix");
  if (!rc) rc = vtg__check_ptr(ctx, wheel_rot_dof, fn, "wheel_rot_dof");
  if (rc) return rc;
  size_t wrot, wy, wz, mpitch;
  if ((rc = find(b, ctx, wheel_rot_dof, "wheel rotation", &wrot)) || (rc = find(b, ctx, wheel_y_dof, "wheel lateral", &wy)) ||
      (rc = find(b, ctx, wheel_z_dof, "wheel vertical", &wz)) || (rc = find(b, ctx, motor_pitch_dof, "motor pitch", &mpitch)))
    return rc;
  /* identity rows: y, z, rotation */
  size_t dofs[3], n = 0;
  double map[9] = {0};
  const size_t cand[3] = {wy, wz, wrot};
  for (int r = 0; r < 3; ++r)
    if (cand[r] != NONE) dofs[n++] = cand[r];
  size_t col = 0;
  for (int r = 0; r < 3; ++r)
    if (cand[r] != NONE) map[(size_t)r * n + col++] = 1.0;
  return add_short(b, params, prefix, motor_shaft_marker, mpitch, pinion_seat_marker, n, dofs, map, motor_torque);
}

int vtg_gear_transmission_add_mapped(vtg_system_builder *b, const vtg_params *params, const char *prefix,
                                     const char *motor_shaft_marker, const char *motor_pitch_dof,
                                     const char *pinion_seat_marker, size_t n_wheel_dofs, const size_t wheel_dofs[],
                                     const double wheel_map[], double motor_torque)
{
  const char *fn = "vtg_gear_transmission_add_mapped";
  if (!b) return VTG_E_INVALID_ARG;
  vtg_context *ctx = vtg__builder_context(b);
  int rc = vtg__check_ptr(ctx, params, fn, "params");
  if (!rc) rc = vtg__check_ptr(ctx, prefix, fn, "prefix");
  if (rc) return rc;
  if (n_wheel_dofs == 0) return vtg__fail(ctx, VTG_E_DIM, "%s: n_wheel_dofs is 0", fn);
  if (!wheel_dofs || !wheel_map) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: wheel_dofs or wheel_map is NULL", fn);
  size_t mpitch;
  if ((rc = find(b, ctx, motor_pitch_dof, "motor pitch", &mpitch))) return rc;
  return add_short(b, params, prefix, motor_shaft_marker, mpitch, pinion_seat_marker, n_wheel_dofs, wheel_dofs,
                   wheel_map, motor_torque);
}

static vtg__gear_motor_comp *find_motor(const vtg_system *sys, const char *prefix, const char *fn)
{
  vtg__gear_motor_comp *m = vtg__gear_find_motor_comp(sys, prefix);
  if (!m) vtg__fail(vtg_system_context(sys), VTG_E_UNKNOWN_KEY, "%s: no transmission '%s' with a motor in the system", fn, prefix);
  return m;
}

int vtg_gear_transmission_set_torque(vtg_system *sys, const char *prefix, double torque)
{
  const char *fn = "vtg_gear_transmission_set_torque";
  if (!sys) return VTG_E_INVALID_ARG;
  if (!prefix) return vtg__fail(vtg_system_context(sys), VTG_E_INVALID_ARG, "%s: prefix is NULL", fn);
  if (!isfinite(torque)) return vtg__fail(vtg_system_context(sys), VTG_E_NONFINITE, "%s: torque = %g", fn, torque);
  vtg__gear_motor_comp *m = find_motor(sys, prefix, fn);
  if (!m) return VTG_E_UNKNOWN_KEY;
  vtg__gear_motor_set_constant(m, torque);
  return VTG_OK;
}

int vtg_gear_transmission_set_torque_table(vtg_system *sys, const char *prefix, const double w[], const double t[],
                                           size_t n)
{
  const char *fn = "vtg_gear_transmission_set_torque_table";
  if (!sys) return VTG_E_INVALID_ARG;
  vtg_context *ctx = vtg_system_context(sys);
  if (!prefix) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: prefix is NULL", fn);
  vtg__gear_motor_comp *m = find_motor(sys, prefix, fn);
  if (!m) return VTG_E_UNKNOWN_KEY;
  return vtg__gear_motor_set_table(ctx, fn, m, w, t, n);
}

int vtg_gear_transmission_set_torque_callback(vtg_system *sys, const char *prefix, vtg_gear_torque_fn f, void *user)
{
  const char *fn = "vtg_gear_transmission_set_torque_callback";
  if (!sys) return VTG_E_INVALID_ARG;
  if (!prefix) return vtg__fail(vtg_system_context(sys), VTG_E_INVALID_ARG, "%s: prefix is NULL", fn);
  vtg__gear_motor_comp *m = find_motor(sys, prefix, fn);
  if (!m) return VTG_E_UNKNOWN_KEY;
  vtg__gear_motor_set_callback(m, f, user);
  return VTG_OK;
}

int vtg_gear_transmission_counters(const vtg_system *sys, const char *prefix, size_t *sep, size_t *back)
{
  const char *fn = "vtg_gear_transmission_counters";
  if (!sys) return VTG_E_INVALID_ARG;
  if (!prefix) return vtg__fail(vtg_system_context(sys), VTG_E_INVALID_ARG, "%s: prefix is NULL", fn);
  vtg__gear_mesh_comp *c = vtg__gear_find_mesh_comp(sys, prefix);
  if (!c) return vtg__fail(vtg_system_context(sys), VTG_E_UNKNOWN_KEY, "%s: no transmission '%s' in the system", fn, prefix);
  return vtg_gear_mesh_counters(vtg__gear_mesh_comp_mesh(c), sep, back);
}
