/* Gear rig: motor rotor -> flexible coupling -> pinion on bearings in a fixed housing -> gear wheel
 * on the wheelset (load inertia) with a resisting torque, at a steady operating point.
 *
 * Built as a system through the public builder: a DOF `wheel.rot` (gear + wheelset inertia), the drive
 * `rig` of vtg_gear_transmission_add_drive (the library's one mesh and motor components; fixed housing,
 * motor shaft end fixed, absolute angles) and the resisting torque as a torsion damper `load` to ground
 * (T_res = T_res0 + c_L (Omega - Omega_0)). The wheelset is held by its axle boxes (no translation).
 * Integration: vtg_integrator with `gear.rig.integrator` (default RK4) at `gear.rig.time_step`. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "core/internal.h"
#include "core/table.h"
#include "params/param_def.h"
#include "gear/gear_drive.h"
#include "gear/gear_internal.h"
#include "vtgear/elements.h"
#include "vtgear/integrator.h"
#include "vtgear/output.h"
#include "vtgear/system.h"
#include "vtgear/traction.h"

#define PI 3.14159265358979323846

struct vtg_gear_rig {
  vtg_context *ctx;
  vtg_params *params;  /* copy, with solver.integrator and solver.dt of the rig */
  vtg_system *sys;
  vtg_integrator *it;
  vtg_gear_mesh *mesh; /* the mesh component's element (owned by sys) */
  double Iw, cL;
  double Om0, wp0; /* wheel and pinion speeds at the operating point */
  double Tm0, Tres0;
  double dt, settle, duration;
  size_t nsettle, nrec, ndec, rows;
  int torque_mode; /* 0 constant, 1 table, 2 callback */
  vtg__table table;
  vtg_gear_torque_fn fn;
  void *user;
  int ran;
  size_t separations, back_contacts;
  size_t ch[VTG_GEAR_RIG_NCHAN]; /* system channels of the rig's channels (ch[0]: a placeholder for time) */
};

static const char *const chan[VTG_GEAR_RIG_NCHAN] = {
  "time_s", "dmf_N", "dte_m", "mesh_stiffness_N_per_m", "contact_state", "motor_ang_acc_rad_s2",
  "pinion_ang_acc_rad_s2", "gear_ang_acc_rad_s2", "pinion_speed_rad_s", "gear_speed_rad_s", "pinion_y_m",
  "pinion_z_m", "pinion_acc_y_m_s2", "pinion_acc_z_m_s2", "coupling_torque_N_m"};

static const char *const unit[VTG_GEAR_RIG_NCHAN] = {
  "s", "N", "m", "N/m", "1", "rad/s^2", "rad/s^2", "rad/s^2", "rad/s", "rad/s", "m", "m", "m/s^2", "m/s^2", "N m"};

const char *vtg_gear_rig_channel_name(size_t i) { return i < VTG_GEAR_RIG_NCHAN ? chan[i] : NULL; }
const char *vtg_gear_rig_channel_unit(size_t i) { return i < VTG_GEAR_RIG_NCHAN ? unit[i] : NULL; }

/* The motor torque of the rig's torque law at time t and rotor speed w (the law is handed to the motor
 * component after every build). */
static double torque_law(const vtg_gear_rig *r, double t, double w)
{
  if (r->torque_mode == 2) return r->fn(r->user, t, w);
  if (r->torque_mode == 1) return vtg__table_eval(&r->table, w);
  return r->Tm0;
}

/* Static equilibrium start for motor torque T at the operating speed: coupling twist, mesh deflection,
 * bearing deflections (bearings and coupling misalignment in parallel: the shaft end is fixed); speeds at
 * the operating point. */
static int start_state(vtg_gear_rig *r, double T)
{
  const vtg_gear_pair *p = vtg_gear_mesh_pair(r->mesh);
  double kb, kmis, kc;
  vtg__param_get(r->params, "gear.pinion.bearing_stiffness", &kb);
  vtg__param_get(r->params, "gear.coupling.misalignment_stiffness", &kmis);
  vtg__param_get(r->params, "gear.coupling.torsional_stiffness", &kc);
  kb += kmis;
  const double rb1 = p->g[0].rb, F0 = T / rb1;
  const double s = vtg__gear_mesh_s(r->mesh), h = vtg__gear_mesh_h(r->mesh), tb = tan(p->beta_b) * h;
  const double y0 = -F0 * tb / kb, z0 = s * F0 / kb, d0 = F0 / p->k_mean;
  const char *names[] = {"wheel.rot", "rig.rotor.rot", "rig.pinion.y", "rig.pinion.z", "rig.pinion.rot"};
  size_t i[5];
  double q[8] = {0}, qd[8] = {0};
  if (vtg_system_dof_count(r->sys) > 8) return VTG_E_DIM;
  for (int k = 0; k < 5; ++k)
    if (vtg_system_find_dof(r->sys, names[k], &i[k])) return VTG_E_UNKNOWN_KEY;
  q[i[2]] = y0;
  q[i[3]] = z0;
  q[i[4]] = (d0 + s * z0 - tb * y0) / rb1;
  q[i[1]] = q[i[4]] + T / kc;
  qd[i[1]] = r->wp0;
  qd[i[4]] = r->wp0;
  qd[i[0]] = r->Om0;
  return vtg_system_set_state(r->sys, 0.0, q, qd);
}

static const char *const sysch[VTG_GEAR_RIG_NCHAN] = {
  "rig.mesh.dmf_N", "rig.mesh.dmf_N", "rig.mesh.dte_m", "rig.mesh.stiffness_N_per_m", "rig.mesh.contact",
  "rig.rotor.rot.acc", "rig.pinion.rot.acc", "wheel.rot.acc", "rig.pinion.rot.vel", "wheel.rot.vel", "rig.pinion.y",
  "rig.pinion.z", "rig.pinion.y.acc", "rig.pinion.z.acc", "rig.coupling.moment"};

static int build_system(vtg_gear_rig *r, vtg_system_builder *b)
{
  size_t wrot;
  int rc = vtg_system_builder_set_gravity(b, 0.0);
  if (!rc) rc = vtg_system_builder_add_dof(b, "wheel.rot", r->Iw, "rad", &wrot);
  if (rc) return rc;
  const double map[4] = {0.0, 0.0, 1.0, 0.0}; /* the gear seat turns with the wheelset, no translation */
  vtg_gear_drive_spec s = {0};
  s.prefix = "rig";
  s.motor_pitch_dof = VTG_GEAR_NO_DOF;
  s.housing_dofs[0] = s.housing_dofs[1] = s.housing_dofs[2] = VTG_GEAR_NO_DOF;
  s.n_wheel_dofs = 1;
  s.wheel_dofs = &wrot;
  s.wheel_map = map;
  s.motor = 1;
  s.motor_torque = r->Tm0;
  if ((rc = vtg_gear_transmission_add_drive(b, r->params, &s))) return rc;
  /* resisting torque on the wheel: -(T_res0 + c_L (Omega - Omega_0)) */
  if ((rc = vtg_system_builder_add_torsion(b, "load", "wheel.rot", NULL, 0.0, r->cL, -r->Tres0 + r->cL * r->Om0)))
    return rc;
  return vtg_system_build(b, &r->sys);
}

/* (Re)build the system and its integrator for motor torque T at the operating speed (the resisting torque
 * T_res0 balances it), with the rig's torque law on the motor component and the equilibrium start. */
static int rig_build(vtg_gear_rig *r, double T, const char *fn)
{
  vtg_integrator_destroy(r->it);
  vtg_system_destroy(r->sys);
  r->it = NULL;
  r->sys = NULL;
  r->mesh = NULL;
  r->Tres0 = T * (r->wp0 / r->Om0);
  vtg_system_builder *b = NULL;
  int rc = vtg_system_builder_create(r->ctx, r->params, &b);
  if (!rc) rc = build_system(r, b);
  vtg_system_builder_destroy(b);
  if (rc) return rc;
  vtg__gear_motor_comp *m = vtg__gear_find_motor_comp(r->sys, "rig");
  r->mesh = vtg__gear_mesh_comp_mesh(vtg__gear_find_mesh_comp(r->sys, "rig"));
  if (!m || !r->mesh) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the rig's drive components are missing", fn);
  if (r->torque_mode == 1) rc = vtg__gear_motor_set_table(r->ctx, fn, m, r->table.x, r->table.y, r->table.n);
  else if (r->torque_mode == 2) vtg__gear_motor_set_callback(m, r->fn, r->user);
  for (int c = 0; c < VTG_GEAR_RIG_NCHAN && !rc; ++c) rc = vtg_system_find_channel(r->sys, sysch[c], &r->ch[c]);
  if (!rc) rc = start_state(r, T);
  if (!rc) rc = vtg_integrator_create(r->ctx, r->params, r->sys, &r->it);
  if (rc) return rc;
  if (vtg_integrator_kind(r->it) == VTG_INTEGRATOR_RK4) {
    /* RK4 stability (imaginary-axis limit 2.83): the system's highest natural frequency, with a margin */
    double wmax = 0.0, bound = 0.0, rate = 0.0;
    if ((rc = vtg_system_frequency_estimate(r->sys, &wmax, &bound, &rate))) return rc;
    if (wmax * r->dt > 2.5)
      return vtg__fail(r->ctx, VTG_E_UNSTABLE,
                       "%s: gear.rig.time_step = %g s is above the RK4 stability limit (omega_max = %g rad/s; use <= %g s)",
                       fn, r->dt, wmax, 2.5 / wmax);
  }
  return VTG_OK;
}

static int read_rig(vtg_context *ctx, const vtg_params *params, vtg_gear_rig *r, const char *fn)
{
  double V, rw, Iws, Tover, rate;
  const char *keys[] = {"gear.rig.speed", "wheelset.wheel.radius", "wheelset.inertia_yy", "gear.rig.motor_torque",
                        "gear.rig.load_damping", "gear.rig.time_step", "gear.rig.sample_rate", "gear.rig.duration",
                        "gear.rig.settle"};
  double *dst[] = {&V, &rw, &Iws, &Tover, &r->cL, &r->dt, &rate, &r->duration, &r->settle};
  int rc;
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i)
    if ((rc = vtg__param_get(params, keys[i], dst[i]))) return vtg__fail(ctx, rc, "%s: cannot read '%s'", fn, keys[i]);
  char integ[16];
  if ((rc = vtg_params_get_text(params, "gear.rig.integrator", integ, sizeof integ, NULL)) ||
      (rc = vtg_params_set_text(r->params, "solver.integrator", integ)) ||
      (rc = vtg_params_set(r->params, "solver.dt", r->dt)))
    return vtg__fail(ctx, rc, "%s: cannot set the rig's integrator", fn);
  vtg_gear_pair *p = NULL;
  if ((rc = vtg__gear_pair_make(ctx, params, &p))) return rc;
  r->Iw = Iws + p->g[1].inertia;
  const double ratio = (double)p->g[1].z / (double)p->g[0].z;
  vtg_gear_pair_destroy(p);
  r->Om0 = V / rw;
  r->wp0 = ratio * r->Om0;
  /* motor torque: override, or the vehicle's traction characteristic at the rig speed (docs/vehicle.md:
   * T_m = F_axle r / (i eta)); the rig's mesh is lossless, so the resisting torque is T_m i */
  if (Tover > 0.0) r->Tm0 = Tover;
  else {
    vtg_traction *tr = NULL;
    rc = vtg_traction_create(ctx, params, &tr);
    if (!rc) rc = vtg_traction_motor_torque(tr, V, rw, ratio, &r->Tm0);
    vtg_traction_destroy(tr);
    if (rc) return rc;
  }
  /* steps and samples */
  r->nsettle = (size_t)llround(r->settle / r->dt);
  r->nrec = (size_t)llround(r->duration / r->dt);
  r->ndec = (size_t)llround(1.0 / (rate * r->dt));
  if (r->ndec < 1) r->ndec = 1;
  r->rows = r->nrec / r->ndec;
  if (r->rows < 1)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: gear.rig.duration = %g s gives no sample at gear.rig.sample_rate = %g Hz", fn,
                     r->duration, rate);
  return VTG_OK;
}

int vtg_gear_rig_create(vtg_context *ctx, const vtg_params *params, vtg_gear_rig **out)
{
  const char *fn = "vtg_gear_rig_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc;
  if ((rc = vtg__check_ptr(ctx, out, fn, "out")) || (rc = vtg__check_ptr(ctx, params, fn, "params"))) return rc;
  vtg_gear_rig *r = vtg__calloc(ctx, 1, sizeof *r);
  if (!r) return VTG_E_NOMEM;
  r->ctx = ctx;
  if (!(rc = vtg_params_copy(params, &r->params)) && !(rc = read_rig(ctx, params, r, fn))) rc = rig_build(r, r->Tm0, fn);
  if (rc) {
    vtg_gear_rig_destroy(r);
    return rc;
  }
  *out = r;
  return VTG_OK;
}

void vtg_gear_rig_destroy(vtg_gear_rig *r)
{
  if (!r) return;
  vtg_integrator_destroy(r->it);
  vtg_system_destroy(r->sys);
  vtg_params_destroy(r->params);
  vtg__table_free(&r->table);
  vtg__free(r);
}

int vtg_gear_rig_set_motor_torque_table(vtg_gear_rig *r, const double w[], const double t[], size_t n)
{
  const char *fn = "vtg_gear_rig_set_motor_torque_table";
  if (!r) return VTG_E_INVALID_ARG;
  if (r->ran) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the rig has already run", fn);
  int rc = vtg__table_set(r->ctx, fn, "omega", "torque", w, t, n, &r->table);
  if (rc) return rc;
  r->torque_mode = 1;
  return rig_build(r, torque_law(r, 0.0, r->wp0), fn); /* balance at the operating speed */
}

int vtg_gear_rig_set_motor_torque_callback(vtg_gear_rig *r, vtg_gear_torque_fn f, void *user)
{
  const char *fn = "vtg_gear_rig_set_motor_torque_callback";
  if (!r) return VTG_E_INVALID_ARG;
  if (r->ran) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the rig has already run", fn);
  double T = f ? f(user, 0.0, r->wp0) : r->Tm0;
  if (!isfinite(T)) return vtg__fail(r->ctx, VTG_E_NONFINITE, "%s: callback returned %g at the operating speed", fn, T);
  r->fn = f;
  r->user = user;
  r->torque_mode = f ? 2 : 0;
  return rig_build(r, T, fn);
}

int vtg_gear_rig_rows(const vtg_gear_rig *r, size_t *rows)
{
  if (!r || !rows) return r ? vtg__fail(r->ctx, VTG_E_INVALID_ARG, "vtg_gear_rig_rows: rows is NULL") : VTG_E_INVALID_ARG;
  *rows = r->rows;
  return VTG_OK;
}

/* Rows at t = (n_settle + k n_dec) dt; the mesh's contact counters over the recorded window (reset after the
 * settling, counted up to one decimation past the last row). */
int vtg_gear_rig_run(vtg_gear_rig *r, double data[], size_t size)
{
  const char *fn = "vtg_gear_rig_run";
  if (!r) return VTG_E_INVALID_ARG;
  if (r->ran) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the rig has already run (create a new one)", fn);
  if (!data) return vtg__fail(r->ctx, VTG_E_INVALID_ARG, "%s: data is NULL", fn);
  if (size < r->rows * VTG_GEAR_RIG_NCHAN)
    return vtg__fail(r->ctx, VTG_E_DIM, "%s: buffer of %zu doubles, %zu needed (%zu rows x %d channels)", fn, size,
                     r->rows * VTG_GEAR_RIG_NCHAN, r->rows, VTG_GEAR_RIG_NCHAN);
  r->ran = 1;
  const size_t nch = VTG_GEAR_RIG_NCHAN;
  int rc = r->nsettle ? vtg_integrator_advance(r->it, r->nsettle, 1, 0, NULL, NULL, 0, NULL) : vtg_system_evaluate(r->sys, NULL);
  vtg_gear_mesh_reset(r->mesh);
  if (!rc) rc = vtg_system_sample(r->sys, nch, r->ch, data);
  if (!rc && r->rows > 1)
    rc = vtg_integrator_advance(r->it, (r->rows - 1) * r->ndec, r->ndec, nch, r->ch, data + nch, r->rows - 1, NULL);
  if (!rc) rc = vtg_integrator_advance(r->it, r->ndec, r->ndec, 0, NULL, NULL, 0, NULL);
  for (size_t k = 0; k < r->rows; ++k) {
    double *d = data + k * nch;
    d[VTG_GEAR_RIG_TIME] = (double)(r->nsettle + k * r->ndec) * r->dt;
    d[VTG_GEAR_RIG_COUPLING_TORQUE] = -d[VTG_GEAR_RIG_COUPLING_TORQUE]; /* the torsion's moment acts on the rotor */
  }
  if (rc) return rc;
  vtg_gear_mesh_counters(r->mesh, &r->separations, &r->back_contacts);
  return VTG_OK;
}

int vtg_gear_rig_get(const vtg_gear_rig *r, const char *name, double *v)
{
  if (!r || !name || !v) return r ? vtg__fail(r->ctx, VTG_E_INVALID_ARG, "vtg_gear_rig_get: NULL name or value") : VTG_E_INVALID_ARG;
  const vtg_gear_pair *p = vtg_gear_mesh_pair(r->mesh);
  double Tm = torque_law(r, 0.0, r->wp0);
  const struct { const char *n; double v; } t[] = {
    {"motor_torque", Tm},
    {"wheel_torque", r->Tres0},
    {"pinion_speed", r->wp0},
    {"gear_speed", r->Om0},
    {"pinion_rotation_frequency", r->wp0 / (2.0 * PI)},
    {"gear_rotation_frequency", r->Om0 / (2.0 * PI)},
    {"mesh_frequency", p->g[0].z * r->wp0 / (2.0 * PI)},
    {"static_mesh_force", Tm / p->g[0].rb},
    {"separations", (double)r->separations},
    {"back_contacts", (double)r->back_contacts},
  };
  for (size_t i = 0; i < sizeof t / sizeof t[0]; ++i)
    if (strcmp(t[i].n, name) == 0) {
      *v = t[i].v;
      return VTG_OK;
    }
  return vtg__fail(r->ctx, VTG_E_UNKNOWN_KEY, "vtg_gear_rig_get: unknown quantity '%s'", name);
}

const vtg_gear_mesh *vtg_gear_rig_mesh(const vtg_gear_rig *r) { return r ? r->mesh : NULL; }
