/* The traction transmission of each axle on the car (docs/vehicle.md §5.1c): motor rotor, flexible
 * coupling, pinion in the gearbox housing, and the gear mesh between the pinion and the gear wheel on the
 * axle (Wang et al. eqs. 1-3; paper Fig. 4), built by the gear subsystem's public
 * vtg_gear_transmission_add_drive; what stays here is the car's wiring (which body carries the pinion seat
 * and the motor shaft end, which wheelset and housing coordinates the mesh sees). Constant-speed operation: the motor
 * torque of the traction characteristic at the running speed drives every rotor and the same tractive
 * force, transmitted losslessly, is resisted at every wheelset (the paper applies the resistance to the
 * wheelsets, §3). The pinion has the DOFs of Table 2: Y, Z, roll and rotation; its roll is held by the bearing
 * pair in the housing and by the mesh's load distribution across the face width (src/gear/gear_drive.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"
#include "params/param_def.h"
#include "vehicle/vehicle_internal.h"
#include "vtgear/gear.h"
#include "vtgear/vehicle.h"
#include "vtgear/wheelset.h"

/* rows of the gear-seat map of vtg_gear_drive_spec */
enum { SEAT_Y, SEAT_Z, SEAT_ROT, SEAT_ROLL, SEAT_ROWS };

void vtg__vehicle_transmission_reset_counters(vtg__vehicle_transmission *tr)
{
  for (int j = 0; tr && j < 4; ++j) vtg_gear_mesh_reset(tr->drive[j].mesh);
}

int vtg__vehicle_transmission_counters(const vtg__vehicle_transmission *tr, int j, size_t *separations,
                                       size_t *back_contacts)
{
  if (!tr || j < 0 || j > 3) return VTG_E_INVALID_ARG;
  return vtg_gear_mesh_counters(tr->drive[j].mesh, separations, back_contacts);
}

void vtg__vehicle_transmission_destroy(vtg__vehicle_transmission *tr) { vtg__free(tr); }

/* The pair's data the car needs (the same for every axle: the pinion position changes only the mesh). */
typedef struct {
  double mp, Ip, rb1, ratio, kmean;
} pair_data;

static int read_pair(vtg_context *ctx, const vtg_params *p, pair_data *pd)
{
  vtg_gear_pair *pair = NULL;
  int rc = vtg_gear_pair_create(ctx, p, &pair);
  if (rc) return rc;
  const char *keys[] = {"mass_pinion", "inertia_pinion", "base_radius_pinion", "ratio", "mesh_stiffness_mean"};
  double *dst[] = {&pd->mp, &pd->Ip, &pd->rb1, &pd->ratio, &pd->kmean};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0] && !rc; ++i) rc = vtg_gear_pair_get(pair, keys[i], dst[i]);
  vtg_gear_pair_destroy(pair);
  return rc;
}

/* Gear-seat motion = map . wheelset coordinates (rows y, z, rotation about +y, roll about +x): for a rigid
 * wheelset y, z + seat_y phi, beta and phi; for the flexible one vtg_wheelset_point_row of the gear seat, so
 * that the axle's bending and torsion reach the mesh (eq. 13 at the seat). */
static int seat_map(const vtg__vehicle_car *car, const vtg__vehicle_static_inputs *in, double *map)
{
  const size_t n = car->ws_n;
  if (car->flex) {
    static const int comp[SEAT_ROWS] = {1, 2, 4, 3}; /* y, z, rotation about y, about x */
    int rc = VTG_OK;
    for (int r = 0; r < SEAT_ROWS && !rc; ++r) rc = vtg_wheelset_point_row(car->flex, VTG_WHEELSET_GEAR, comp[r], map + r * n, n);
    return rc;
  }
  map[SEAT_Y * n + 1] = 1.0;                                 /* y */
  map[SEAT_Z * n + 2] = 1.0;                                 /* z */
  map[SEAT_Z * n + 3] = in->gear_y - in->wheelset_cg_y;      /* + seat_y phi */
  map[SEAT_ROT * n + 4] = 1.0;                               /* beta */
  map[SEAT_ROLL * n + 3] = 1.0;                              /* phi */
  return VTG_OK;
}

/* The car's wiring of one drive: which of its bodies carry the pinion seat and the motor shaft end, the
 * wheelset the gear seat follows, the housing coordinates; then the drive of the gear subsystem (which also
 * declares how stiff the mesh is, k_max h h^T along the DTE gradient, for the stable step and Newmark). */
typedef struct {
  const vtg__vehicle_car *car;
  const vtg__vehicle_static_inputs *in;
  double g0, mxo, mzo, my, speed, wheel_radius, Tm;
  pair_data pd;
} car_drive_inputs;

static int add_drive(vtg_context *ctx, vtg_params *pp, vtg_system_builder *b, const car_drive_inputs *ci, int j,
                     int constant_speed, double axle_force, vtg__vehicle_drive *d)
{
  const vtg__vehicle_car *car = ci->car;
  const double sgc = car->toward_centre[j], a = ci->in->centre_distance; /* sgc +1: the pinion lies at +x of its axle */
  const size_t nws = car->ws_n, ws = car->wheelset[j];
  int rc;
  if ((rc = vtg_params_set_text(pp, "gear.pinion_position", sgc > 0 ? "ahead" : "behind"))) return rc;
  char prefix[16], seat[48], shaft[48], nm[64];
  snprintf(prefix, sizeof prefix, "drive%d", j + 1);
  snprintf(seat, sizeof seat, "gearbox%d.pinion_seat", j + 1);
  snprintf(shaft, sizeof shaft, "motor%d.shaft_end", j + 1);
  snprintf(nm, sizeof nm, "gearbox%d", j + 1);
  if ((rc = vtg_system_builder_add_marker(b, nm, seat, sgc * (a - car->gearbox_cg_x), 0.0, 0.0))) return rc;
  snprintf(nm, sizeof nm, "motor%d", j + 1);
  if ((rc = vtg_system_builder_add_marker(b, nm, shaft, sgc * (a - ci->mxo), ci->in->gear_y - ci->my, -ci->mzo))) return rc;
  double *map = vtg__calloc(ctx, SEAT_ROWS * nws, sizeof *map);
  size_t *wd = vtg__calloc(ctx, nws, sizeof *wd);
  if (!map || !wd) rc = VTG_E_NOMEM;
  if (!rc) rc = seat_map(car, ci->in, map);
  for (size_t k = 0; k < nws && !rc; ++k) wd[k] = ws + k;
  vtg_gear_drive_spec s = {0};
  s.prefix = prefix;
  s.motor_shaft_marker = shaft;
  s.pinion_seat_marker = seat;
  s.motor_pitch_dof = VTG_GEAR_NO_DOF;
  for (int k = 0; k < 3; ++k) s.housing_dofs[k] = car->gearbox[j] + 1 + (size_t)k; /* y, z, pitch */
  s.pinion_offset = sgc * ci->in->pinion_offset;
  s.n_wheel_dofs = nws;
  s.wheel_dofs = wd;
  s.wheel_map = map;
  s.wheel_speed = ci->speed / ci->wheel_radius;
  s.pinion_speed = ci->pd.ratio * s.wheel_speed;
  d->omega_g = s.wheel_speed;
  d->omega_p = s.pinion_speed;
  s.gravity = ci->g0;
  s.coupling_preload = -ci->Tm; /* the operating point starts untwisted */
  s.mesh = &d->mesh;
  if (!rc) rc = vtg_gear_transmission_add_drive(b, pp, &s);
  const char *sfx[5] = {"rotor.rot", "pinion.y", "pinion.z", "pinion.rot", "pinion.phi"};
  size_t *dst[5] = {&d->dof_rotor, &d->dof_pinion_y, &d->dof_pinion_z, &d->dof_pinion_rot, &d->dof_pinion_phi};
  for (int k = 0; k < 5 && !rc; ++k) {
    snprintf(nm, sizeof nm, "%s.%s", prefix, sfx[k]);
    rc = vtg_system_builder_find_dof(b, nm, dst[k]);
  }
  /* constant speed: the motor torque on the rotor (about -y, the pinion's sense), its reaction on the stator
   * (about +y) and the steady resistance at the wheelset, equal to the transmitted tractive force; the
   * acceleration run applies speed-dependent ones instead (vtg__vehicle_add_acceleration) */
  if (!rc && constant_speed && !(rc = vtg_system_builder_add_load(b, d->dof_rotor, ci->Tm)) &&
      !(rc = vtg_system_builder_add_load(b, car->motor[j] + 3, ci->Tm)))
    rc = vtg_system_builder_add_load(b, ws + 0, -axle_force);
  vtg__free(map);
  vtg__free(wd);
  return rc;
}

int vtg__vehicle_add_transmission(vtg_context *ctx, const vtg_params *p, vtg_system_builder *b,
                                  const vtg__vehicle_car *car, const vtg__vehicle_static_inputs *in, double speed,
                                  double wheel_radius, int constant_speed, vtg__vehicle_transmission **out)
{
  static const char *func = "vtg__vehicle_add_transmission";
  int rc = vtg__check_ptr(ctx, p, func, "p");
  if (!rc) rc = vtg__check_ptr(ctx, b, func, "b");
  if (!rc) rc = vtg__check_ptr(ctx, car, func, "car");
  if (!rc) rc = vtg__check_ptr(ctx, in, func, "in");
  if (!rc) rc = vtg__check_ptr(ctx, out, func, "out");
  if (!rc) rc = vtg__check_positive(ctx, speed, func, "speed");
  if (!rc) rc = vtg__check_positive(ctx, wheel_radius, func, "wheel_radius");
  if (rc) return rc;
  *out = NULL;
  if (car->ws_n < 6) return vtg__fail(ctx, VTG_E_RANGE, "%s: %zu wheelset coordinates (6 or more needed)", func, car->ws_n);
  car_drive_inputs ci = {.car = car, .in = in, .speed = speed, .wheel_radius = wheel_radius};
  struct { const char *key; double *v; } keys[] = {
    {"core.gravity", &ci.g0}, {"vehicle.motor.x_offset", &ci.mxo},
    {"vehicle.motor.z_offset", &ci.mzo}, {"vehicle.motor.y", &ci.my}};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i)
    if ((rc = vtg__param_get(p, keys[i].key, keys[i].v))) return vtg__fail(ctx, rc, "%s: cannot read '%s'", func, keys[i].key);
  if ((rc = read_pair(ctx, p, &ci.pd))) return rc;
  vtg__vehicle_transmission *tr = vtg__calloc(ctx, 1, sizeof *tr);
  if (!tr) return VTG_E_NOMEM;
  vtg_params *pp = NULL;
  vtg_traction *trac = NULL;
  if ((rc = vtg_params_copy(p, &pp)) || (rc = vtg_traction_create(ctx, p, &trac))) goto fail;
  /* Motor torque of the characteristic at this speed; the lossless mesh transmits T_m i to the axle. */
  if ((rc = vtg_traction_motor_torque(trac, speed, wheel_radius, ci.pd.ratio, &ci.Tm))) goto fail;
  tr->motor_torque = ci.Tm;
  tr->axle_force = ci.Tm * ci.pd.ratio / wheel_radius;
  tr->mesh_force = ci.Tm / ci.pd.rb1;
  tr->pinion_mass = ci.pd.mp;
  tr->pinion_inertia = ci.pd.Ip;
  tr->base_radius_pinion = ci.pd.rb1;
  tr->mesh_stiffness_mean = ci.pd.kmean;
  tr->ratio = ci.pd.ratio;
  for (int j = 0; j < 4 && !rc; ++j) rc = add_drive(ctx, pp, b, &ci, j, constant_speed, tr->axle_force, &tr->drive[j]);
  if (rc) goto fail;
  vtg_traction_destroy(trac);
  vtg_params_destroy(pp);
  *out = tr;
  return VTG_OK;
fail:
  vtg_traction_destroy(trac);
  vtg_params_destroy(pp);
  vtg__vehicle_transmission_destroy(tr);
  return rc;
}

int vtg__vehicle_transmission_start(const vtg__vehicle_transmission *tr, double *q, size_t n)
{
  /* static mesh deflection F0 / k_mean along the line of action, taken by the pinion rotation */
  for (int j = 0; j < 4; ++j) {
    const vtg__vehicle_drive *d = &tr->drive[j];
    if (d->dof_pinion_rot >= n) return VTG_E_DIM;
    q[d->dof_pinion_rot] = tr->mesh_force / tr->mesh_stiffness_mean / tr->base_radius_pinion;
  }
  return VTG_OK;
}
