/* The transmission chain of one axle as elements and components of the coupling assembler
 * (include/vtgear/gear.h, vtg_gear_transmission_add_drive; src/solver/component.h): motor rotor, flexible
 * coupling, pinion on bearings in the gearbox housing, the gear mesh between the pinion and the gear wheel
 * on the axle (Wang et al. eqs. 1-3, Fig. 4; the pinion's DOFs Y, Z, roll and rotation of Table 2), and the
 * motor torque. The one "gear_mesh" and "motor_torque" component of the library: the car, the gear rig
 * and users build their drives here. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "core/internal.h"
#include "core/table.h"
#include "params/param_def.h"
#include "solver/component.h"
#include "vtgear/elements.h"
#include "vtgear/gear.h"
#include "gear/gear_drive.h"
#include "gear/gear_internal.h"

#define NONE VTG_GEAR_NO_DOF

/* rows of the gear-seat map */
enum { SEAT_Y, SEAT_Z, SEAT_ROT, SEAT_ROLL, SEAT_ROWS };
/* output channels of the mesh component */
enum { O_DMF, O_DTE, O_STIFFNESS, O_CONTACT, O_AXIAL, O_ROLL, N_OUT };

/* ------------------------------------------------------------------------------------------ mesh */

/* The mesh sees the pinion relative to the housing (y, z + s l_p pitch), the total rotations (nominal spin
 * plus perturbation), the gear seat as linear maps of the wheelset DOFs (rigid: y, z + seat_y phi, beta,
 * phi; flexible: vtg_wheelset_point_row of the gear seat, so that the axle's bending and torsion reach the
 * mesh, eq. 13 at the seat) and the housing z and pitch. */
struct vtg__gear_mesh_comp {
  vtg_gear_mesh *mesh;
  size_t py, pz, prot, pphi; /* pinion DOFs */
  size_t h[3];               /* housing y, z, pitch, or NONE */
  double slp;                /* s l_p: pinion x relative to the housing CG (m, signed) */
  double omega_p, omega_g;   /* nominal spins (rad/s) */
  double b2_12, c_mesh;      /* b^2/12 (m^2), the roll moment's arm squared; mesh damping (N s/m) */
  size_t nw;                 /* gear-seat DOFs */
  size_t *wdofs;             /* nw indices (owned) */
  double *map;               /* SEAT_ROWS x nw (owned, one block with wdofs' storage) */
  /* the last evaluation: the mesh inputs and the contact state they gave (the commit reuses it) */
  double cq[VTG_GEAR_NQ], cqd[VTG_GEAR_NQ];
  int ccontact, cvalid;
  char name[VTG__GEAR_NAME_LEN];
};

static double seat(const vtg__gear_mesh_comp *c, int row, const double *x)
{
  const double *m = c->map + (size_t)row * c->nw;
  double s = 0.0;
  for (size_t k = 0; k < c->nw; ++k) s += m[k] * x[c->wdofs[k]];
  return s;
}

static double dof_or_zero(const double *x, size_t i) { return i == NONE ? 0.0 : x[i]; }

static void mesh_inputs(const vtg__gear_mesh_comp *c, double t, const double *q, const double *qd, double *mq,
                        double *mqd)
{
  const double hy = dof_or_zero(q, c->h[0]), hz = dof_or_zero(q, c->h[1]), hp = dof_or_zero(q, c->h[2]);
  const double vy = dof_or_zero(qd, c->h[0]), vz = dof_or_zero(qd, c->h[1]), vp = dof_or_zero(qd, c->h[2]);
  mq[VTG_GEAR_Q_PINION_Y] = q[c->py] - hy;
  mq[VTG_GEAR_Q_PINION_Z] = q[c->pz] - hz + c->slp * hp;
  mq[VTG_GEAR_Q_PINION_ROT] = c->omega_p * t + q[c->prot];
  mq[VTG_GEAR_Q_WHEEL_Y] = seat(c, SEAT_Y, q);
  mq[VTG_GEAR_Q_WHEEL_Z] = seat(c, SEAT_Z, q);
  mq[VTG_GEAR_Q_WHEEL_ROT] = c->omega_g * t + seat(c, SEAT_ROT, q);
  mq[VTG_GEAR_Q_HOUSING_Z] = hz;
  mq[VTG_GEAR_Q_HOUSING_PITCH] = hp;
  mqd[VTG_GEAR_Q_PINION_Y] = qd[c->py] - vy;
  mqd[VTG_GEAR_Q_PINION_Z] = qd[c->pz] - vz + c->slp * vp;
  mqd[VTG_GEAR_Q_PINION_ROT] = c->omega_p + qd[c->prot];
  mqd[VTG_GEAR_Q_WHEEL_Y] = seat(c, SEAT_Y, qd);
  mqd[VTG_GEAR_Q_WHEEL_Z] = seat(c, SEAT_Z, qd);
  mqd[VTG_GEAR_Q_WHEEL_ROT] = c->omega_g + seat(c, SEAT_ROT, qd);
  mqd[VTG_GEAR_Q_HOUSING_Z] = vz;
  mqd[VTG_GEAR_Q_HOUSING_PITCH] = vp;
}

static int mesh_eval(void *self, vtg_context *ctx, const vtg_component_eval *ev)
{
  (void)ctx;
  vtg__gear_mesh_comp *c = self;
  const double *q = ev->q, *qd = ev->qd;
  double mq[VTG_GEAR_NQ], mqd[VTG_GEAR_NQ], g[VTG_GEAR_NQ], mo[VTG_GEAR_NOUT], w[2];
  mesh_inputs(c, ev->t, q, qd, mq, mqd);
  int rc = vtg_gear_mesh_evaluate(c->mesh, mq, mqd, g, mo);
  if (rc) return rc;
  memcpy(c->cq, mq, sizeof mq);
  memcpy(c->cqd, mqd, sizeof mqd);
  c->ccontact = (int)mo[VTG_GEAR_OUT_CONTACT];
  c->cvalid = 1;
  /* Eccentric inertia forces (eq. 3) without the angular-acceleration term (a force element sees no
   * accelerations; the term is below 1 % of the centripetal one at running speed) */
  rc = vtg_gear_mesh_eccentric_inertia(c->mesh, mq[VTG_GEAR_Q_PINION_ROT], mqd[VTG_GEAR_Q_PINION_ROT], 0.0,
                                       mq[VTG_GEAR_Q_WHEEL_ROT], mqd[VTG_GEAR_Q_WHEEL_ROT], 0.0, w);
  if (rc) return rc;
  const double fpz = g[VTG_GEAR_Q_PINION_Z] + w[0], fwz = g[VTG_GEAR_Q_WHEEL_Z] + w[1];
  /* Roll: a relative tilt dphi = phi_p - phi_seat about x turns the mesh deflection across the face width,
   * DTE(y) = DTE - s dphi y (y from the face centre, the gear plane); the line load k/b DTE(y) then has the
   * moment -k b^2/12 dphi about x on the pinion (+ on the gear seat), with c b^2/12 on the rate, while the
   * flanks are in contact. The helical axial force acts at the contact point at the pinion's height on the
   * vertical line of action: its moment is about z (the pinion has no yaw DOF, Table 2), not about x. */
  double mroll = 0.0;
  if (mo[VTG_GEAR_OUT_CONTACT] != 0.0) {
    const double dphi = q[c->pphi] - seat(c, SEAT_ROLL, q), dphid = qd[c->pphi] - seat(c, SEAT_ROLL, qd);
    mroll = -c->b2_12 * (mo[VTG_GEAR_OUT_STIFFNESS] * dphi + c->c_mesh * dphid);
  }
  /* back to the system's coordinates by virtual work: Q = T^T Q_mesh; the inertia forces act on the
   * absolute pinion and gear-seat z */
  double *f = ev->f;
  f[c->py] += g[VTG_GEAR_Q_PINION_Y];
  f[c->pz] += fpz;
  f[c->prot] += g[VTG_GEAR_Q_PINION_ROT];
  f[c->pphi] += mroll;
  const size_t nw = c->nw;
  const double *my = c->map + SEAT_Y * nw, *mz = c->map + SEAT_Z * nw, *mr = c->map + SEAT_ROT * nw,
               *mx = c->map + SEAT_ROLL * nw;
  for (size_t k = 0; k < nw; ++k)
    f[c->wdofs[k]] += my[k] * g[VTG_GEAR_Q_WHEEL_Y] + mz[k] * fwz + mr[k] * g[VTG_GEAR_Q_WHEEL_ROT] - mx[k] * mroll;
  if (c->h[0] != NONE) f[c->h[0]] += -g[VTG_GEAR_Q_PINION_Y];
  if (c->h[1] != NONE) f[c->h[1]] += g[VTG_GEAR_Q_HOUSING_Z] - g[VTG_GEAR_Q_PINION_Z];
  if (c->h[2] != NONE) f[c->h[2]] += g[VTG_GEAR_Q_HOUSING_PITCH] + c->slp * g[VTG_GEAR_Q_PINION_Z];
  if (ev->out) {
    ev->out[O_DMF] = mo[VTG_GEAR_OUT_DMF];
    ev->out[O_DTE] = mo[VTG_GEAR_OUT_DTE];
    ev->out[O_STIFFNESS] = mo[VTG_GEAR_OUT_STIFFNESS];
    ev->out[O_CONTACT] = mo[VTG_GEAR_OUT_CONTACT];
    ev->out[O_AXIAL] = mo[VTG_GEAR_OUT_AXIAL];
    ev->out[O_ROLL] = mroll;
  }
  return VTG_OK;
}

/* Every accepted state is recorded in the mesh element, which counts the losses of contact. The
 * integrators evaluate the accepted state last before the commit, so the contact state of that
 * evaluation is reused when its inputs are the same bits; otherwise the mesh is evaluated again. */
static int mesh_commit(void *self, vtg_context *ctx, const vtg_component_eval *ev)
{
  (void)ctx;
  vtg__gear_mesh_comp *c = self;
  double mq[VTG_GEAR_NQ], mqd[VTG_GEAR_NQ];
  mesh_inputs(c, ev->t, ev->q, ev->qd, mq, mqd);
  if (c->cvalid && memcmp(mq, c->cq, sizeof mq) == 0 && memcmp(mqd, c->cqd, sizeof mqd) == 0) {
    vtg__gear_mesh_record(c->mesh, c->ccontact);
    return VTG_OK;
  }
  return vtg_gear_mesh_accept(c->mesh, mq, mqd);
}

static void mesh_destroy(void *self)
{
  vtg__gear_mesh_comp *c = self;
  if (!c) return;
  vtg_gear_mesh_destroy(c->mesh);
  vtg__free(c->wdofs);
  vtg__free(c->map);
  vtg__free(c);
}

static const vtg_component_ops MESH_OPS = {"gear_mesh", mesh_eval, mesh_commit, mesh_destroy};

vtg_gear_mesh *vtg__gear_mesh_comp_mesh(vtg__gear_mesh_comp *c) { return c ? c->mesh : NULL; }

/* The component "<prefix>.<what>" of kind ops->kind, NULL if there is none. */
static void *find_comp(const vtg_system *sys, const char *prefix, const char *what, const vtg_component_ops *ops)
{
  char n[VTG__GEAR_NAME_LEN];
  snprintf(n, sizeof n, "%s.%s", prefix, what);
  size_t idx;
  if (vtg_system_find_element(sys, n, &idx) || strcmp(vtg_system_element_kind(sys, idx), ops->kind) != 0) return NULL;
  return vtg__system_component(sys, n);
}

vtg__gear_mesh_comp *vtg__gear_find_mesh_comp(const vtg_system *sys, const char *prefix)
{
  return find_comp(sys, prefix, "mesh", &MESH_OPS);
}

/* ------------------------------------------------------------------------------------------ motor */

struct vtg__gear_motor_comp {
  size_t rotor, pitch;
  double spin; /* nominal rotor speed added to the rotor DOF's rate (rad/s) */
  int mode;    /* 0 constant, 1 table, 2 callback */
  double torque;
  vtg__table table;
  vtg_gear_torque_fn fn;
  void *user;
};

static double motor_value(const vtg__gear_motor_comp *m, double t, double w)
{
  if (m->mode == 2) return m->fn(m->user, t, w);
  if (m->mode == 1) return vtg__table_eval(&m->table, w);
  return m->torque;
}

static int motor_eval(void *self, vtg_context *ctx, const vtg_component_eval *ev)
{
  vtg__gear_motor_comp *m = self;
  const double w = m->spin + ev->qd[m->rotor], T = motor_value(m, ev->t, w);
  if (!isfinite(T))
    return vtg__fail(ctx, VTG_E_NONFINITE, "motor torque component: torque %g at t = %g s (rotor speed %g rad/s)", T, ev->t,
                     w);
  ev->f[m->rotor] += T;                       /* rotor positive about -y, driving */
  if (m->pitch != NONE) ev->f[m->pitch] += T; /* reaction on the stator, about +y */
  if (ev->out) ev->out[0] = T;
  return VTG_OK;
}

static void motor_destroy(void *self)
{
  vtg__gear_motor_comp *m = self;
  if (!m) return;
  vtg__table_free(&m->table);
  vtg__free(m);
}

static const vtg_component_ops MOTOR_OPS = {"motor_torque", motor_eval, NULL, motor_destroy};

vtg__gear_motor_comp *vtg__gear_find_motor_comp(const vtg_system *sys, const char *prefix)
{
  return find_comp(sys, prefix, "motor", &MOTOR_OPS);
}

void vtg__gear_motor_set_constant(vtg__gear_motor_comp *m, double torque)
{
  m->torque = torque;
  m->mode = 0;
}

int vtg__gear_motor_set_table(vtg_context *ctx, const char *fn, vtg__gear_motor_comp *m, const double w[],
                              const double t[], size_t n)
{
  int rc = vtg__table_set(ctx, fn, "omega", "torque", w, t, n, &m->table);
  if (!rc) m->mode = 1;
  return rc;
}

void vtg__gear_motor_set_callback(vtg__gear_motor_comp *m, vtg_gear_torque_fn f, void *user)
{
  m->fn = f;
  m->user = user;
  m->mode = f ? 2 : 0;
}

double vtg__gear_motor_torque_at(const vtg__gear_motor_comp *m, double t, double w) { return motor_value(m, t, w); }

/* ------------------------------------------------------------------------------------------ builder */

typedef struct {
  double Im, kc, cc, kmis, kb, cb, span;
} chain_params;

static int read_chain(vtg_context *ctx, const vtg_params *params, const char *fn, chain_params *cp)
{
  const char *keys[] = {"gear.motor.rotor_inertia", "gear.coupling.torsional_stiffness", "gear.coupling.torsional_damping",
                        "gear.coupling.misalignment_stiffness", "gear.pinion.bearing_stiffness",
                        "gear.pinion.bearing_damping", "gear.pinion.bearing_span"};
  double *dst[] = {&cp->Im, &cp->kc, &cp->cc, &cp->kmis, &cp->kb, &cp->cb, &cp->span};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i) {
    int rc = vtg__param_get(params, keys[i], dst[i]);
    if (rc) return vtg__fail(ctx, rc, "%s: cannot read '%s'", fn, keys[i]);
  }
  return VTG_OK;
}

static int check_spec(vtg_system_builder *b, vtg_context *ctx, const vtg_params *params, const vtg_gear_drive_spec *s,
                      const char *fn)
{
  int rc;
  if ((rc = vtg__check_ptr(ctx, params, fn, "params")) || (rc = vtg__check_ptr(ctx, s, fn, "spec")) ||
      (rc = vtg__check_ptr(ctx, s->prefix, fn, "spec->prefix")))
    return rc;
  if (!*s->prefix || strlen(s->prefix) > VTG__GEAR_NAME_LEN - 40)
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: prefix must have 1..%d characters", fn, VTG__GEAR_NAME_LEN - 40);
  const double v[] = {s->pinion_offset, s->pinion_speed, s->wheel_speed, s->gravity, s->coupling_preload, s->motor_torque};
  const char *vn[] = {"pinion_offset", "pinion_speed", "wheel_speed", "gravity", "coupling_preload", "motor_torque"};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
    if ((rc = vtg__check_finite(ctx, v[i], fn, vn[i]))) return rc;
  if (s->n_wheel_dofs == 0) return vtg__fail(ctx, VTG_E_DIM, "%s: n_wheel_dofs is 0", fn);
  if (!s->wheel_dofs || !s->wheel_map) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: wheel_dofs or wheel_map is NULL", fn);
  const size_t ndof = vtg_system_builder_dof_count(b);
  for (size_t j = 0; j < s->n_wheel_dofs; ++j)
    if (s->wheel_dofs[j] >= ndof)
      return vtg__fail(ctx, VTG_E_DIM, "%s: wheel_dofs[%zu] = %zu is not a registered DOF (%zu so far)", fn, j,
                       s->wheel_dofs[j], ndof);
  const size_t other[4] = {s->motor_pitch_dof, s->housing_dofs[0], s->housing_dofs[1], s->housing_dofs[2]};
  for (int j = 0; j < 4; ++j)
    if (other[j] != NONE && other[j] >= ndof)
      return vtg__fail(ctx, VTG_E_DIM, "%s: %s DOF %zu is not registered (%zu so far)", fn,
                       j ? "housing" : "motor pitch", other[j], ndof);
  return vtg__check_finite_array(ctx, s->wheel_map, SEAT_ROWS * s->n_wheel_dofs, fn, "wheel_map");
}

#define NAME(buf, fmt) snprintf(buf, sizeof buf, fmt, s->prefix)

/* Rotor, pinion, bearings and coupling (in the order the group description of gear.h lists them). */
static int add_pinion_chain(vtg_system_builder *b, const vtg_gear_drive_spec *s, const chain_params *cp,
                            const vtg_gear_pair *p, size_t dof[5])
{
  char n1[VTG__GEAR_NAME_LEN], n2[VTG__GEAR_NAME_LEN], n3[VTG__GEAR_NAME_LEN];
  const double mp = p->g[0].mass, Ip = p->g[0].inertia, r1 = p->g[0].r;
  /* roll (Table 2): the pinion as a disc of its reference radius and the face width about a diameter */
  const double Iroll = mp * r1 * r1 / 4.0 + mp * p->b * p->b / 12.0;
  const char *sfx[5] = {"%s.rotor.rot", "%s.pinion.y", "%s.pinion.z", "%s.pinion.rot", "%s.pinion.phi"};
  const double mass[5] = {cp->Im, mp, mp, Ip, Iroll};
  const char *unit[5] = {"rad", "m", "m", "rad", "rad"};
  int rc;
  for (int i = 0; i < 5; ++i) {
    snprintf(n1, sizeof n1, sfx[i], s->prefix);
    if ((rc = vtg_system_builder_add_dof(b, n1, mass[i], unit[i], &dof[i]))) return rc;
  }
  /* the weight (scalar DOFs carry none), carried by the bearings */
  if (s->gravity != 0.0 && (rc = vtg_system_builder_add_load(b, dof[2], -mp * s->gravity))) return rc;
  /* the two bearings at +- span/2 (kb/2 each) hold the roll: kb span^2/4 against the ground (the housing
   * has no roll DOF, Table 2) */
  NAME(n1, "%s.pinion.roll_bearings");
  NAME(n2, "%s.pinion.phi");
  if ((rc = vtg_system_builder_add_torsion(b, n1, n2, NULL, cp->kb * cp->span * cp->span / 4.0,
                                           cp->cb * cp->span * cp->span / 4.0, 0.0)))
    return rc;
  const size_t pd[2] = {dof[1], dof[2]};
  const double pg[6] = {0, 1, 0, 0, 0, 1};
  NAME(n3, "%s.pinion.centre");
  if ((rc = vtg_system_builder_add_linear_marker(b, n3, 2, pd, pg))) return rc;
  {
    const double k3[3] = {0, cp->kb, cp->kb}, c3[3] = {0, cp->cb, cp->cb}, f0[3] = {0, 0, mp * s->gravity};
    NAME(n1, "%s.pinion.bearings");
    if ((rc = vtg_system_builder_add_spring_damper(b, n1, n3, s->pinion_seat_marker, k3, c3, f0))) return rc;
  }
  {
    const double k3[3] = {0, cp->kmis, cp->kmis}, c3[3] = {0, 0, 0};
    NAME(n1, "%s.coupling.misalignment");
    if ((rc = vtg_system_builder_add_spring_damper(b, n1, n3, s->motor_shaft_marker, k3, c3, NULL))) return rc;
  }
  NAME(n1, "%s.coupling");
  NAME(n2, "%s.rotor.rot");
  NAME(n3, "%s.pinion.rot");
  return vtg_system_builder_add_torsion(b, n1, n2, n3, cp->kc, cp->cc, s->coupling_preload);
}

/* Stiffness hints k_max h h^T (and c h h^T), h the DTE gradient over the component's DOFs at the nominal
 * state (eccentricities and transmission error left out), and the roll's k_max b^2/12 r r^T,
 * r = e_phi - seat roll row. */
static int add_hints(vtg_system_builder *b, vtg_context *ctx, const vtg__gear_mesh_comp *c, const vtg_gear_pair *p)
{
  const size_t nw = c->nw, n = 7 + nw;
  const double s = vtg__gear_mesh_s(c->mesh), tb = tan(p->beta_b) * vtg__gear_mesh_h(c->mesh);
  size_t *idx = vtg__calloc(ctx, n, sizeof *idx);
  double *h = vtg__calloc(ctx, 2 * n, sizeof *h), *r = h ? h + n : NULL;
  if (!idx || !h) {
    vtg__free(idx);
    vtg__free(h);
    return VTG_E_NOMEM;
  }
  /* pinion y, z, rot, phi; housing y, z, pitch (through the relative pinion coordinates: z cancels, the
   * pitch acts through s l_p and the mesh's own lever); seat DOFs: -tb, s, -rb2 on the seat rows */
  const size_t head[7] = {c->py, c->pz, c->prot, c->pphi, c->h[0], c->h[1], c->h[2]};
  const double gh[7] = {tb, -s, p->g[0].rb, 0.0, -tb, 0.0, -s * c->slp + vtg__gear_mesh_lp(c->mesh)};
  for (int i = 0; i < 7; ++i) {
    idx[i] = head[i];
    h[i] = gh[i];
    r[i] = i == 3 ? 1.0 : 0.0;
  }
  const double *m = c->map;
  for (size_t k = 0; k < nw; ++k) {
    idx[7 + k] = c->wdofs[k];
    h[7 + k] = -tb * m[SEAT_Y * nw + k] + s * m[SEAT_Z * nw + k] - p->g[1].rb * m[SEAT_ROT * nw + k];
    r[7 + k] = -m[SEAT_ROLL * nw + k];
  }
  int rc = VTG_OK;
  for (size_t j = 0; j < n && !rc; ++j)
    for (size_t k = 0; k < n && !rc; ++k) {
      if (idx[j] == NONE || idx[k] == NONE) continue;
      const double a = h[j] * h[k] + c->b2_12 * r[j] * r[k];
      if (a != 0.0) rc = vtg_system_builder_add_stiffness_hint(b, idx[j], idx[k], p->k_max * a, p->c_mesh * a);
    }
  vtg__free(idx);
  vtg__free(h);
  return rc;
}

static int add_mesh(vtg_system_builder *b, vtg_context *ctx, const vtg_gear_drive_spec *s, vtg_gear_mesh *mesh,
                    const size_t dof[5])
{
  vtg__gear_mesh_comp *c = vtg__calloc(ctx, 1, sizeof *c);
  if (!c) {
    vtg_gear_mesh_destroy(mesh);
    return VTG_E_NOMEM;
  }
  const vtg_gear_pair *p = vtg_gear_mesh_pair(mesh);
  c->mesh = mesh;
  c->py = dof[1];
  c->pz = dof[2];
  c->prot = dof[3];
  c->pphi = dof[4];
  memcpy(c->h, s->housing_dofs, sizeof c->h);
  c->slp = s->pinion_offset;
  c->omega_p = s->pinion_speed;
  c->omega_g = s->wheel_speed;
  c->b2_12 = p->b * p->b / 12.0;
  c->c_mesh = p->c_mesh;
  c->nw = s->n_wheel_dofs;
  c->wdofs = vtg__calloc(ctx, c->nw, sizeof *c->wdofs);
  c->map = vtg__calloc(ctx, SEAT_ROWS * c->nw, sizeof *c->map);
  if (!c->wdofs || !c->map) {
    mesh_destroy(c);
    return VTG_E_NOMEM;
  }
  memcpy(c->wdofs, s->wheel_dofs, c->nw * sizeof *c->wdofs);
  memcpy(c->map, s->wheel_map, SEAT_ROWS * c->nw * sizeof *c->map);
  snprintf(c->name, sizeof c->name, "%s.mesh", s->prefix);
  int rc = s->caller_hints ? VTG_OK : add_hints(b, ctx, c, p);
  if (rc) {
    mesh_destroy(c);
    return rc;
  }
  char o[N_OUT][VTG__GEAR_NAME_LEN];
  static const char *const sfx[N_OUT] = {"dmf_N", "dte_m", "stiffness_N_per_m", "contact", "axial_force_N", "roll_moment_N_m"};
  static const char *const un[N_OUT] = {"N", "m", "N/m", "1", "N", "N m"};
  const char *on[N_OUT];
  for (int i = 0; i < N_OUT; ++i) {
    snprintf(o[i], sizeof o[i], "%s.mesh.%s", s->prefix, sfx[i]);
    on[i] = o[i];
  }
  if (s->mesh) *s->mesh = mesh;
  const vtg_component_desc d = {c->name, &MESH_OPS, c, 0, NULL, 0.0, N_OUT, on, un};
  rc = vtg__builder_add_component(b, &d, NULL); /* c is destroyed by the builder on failure */
  if (rc && s->mesh) *s->mesh = NULL;
  return rc;
}

static int add_motor(vtg_system_builder *b, vtg_context *ctx, const vtg_gear_drive_spec *s, size_t rotor)
{
  vtg__gear_motor_comp *m = vtg__calloc(ctx, 1, sizeof *m);
  if (!m) return VTG_E_NOMEM;
  m->rotor = rotor;
  m->pitch = s->motor_pitch_dof;
  m->spin = s->pinion_speed;
  m->torque = s->motor_torque;
  char n1[VTG__GEAR_NAME_LEN], n2[VTG__GEAR_NAME_LEN];
  NAME(n1, "%s.motor");
  NAME(n2, "%s.motor.torque_N_m");
  const char *on[1] = {n2}, *un[1] = {"N m"};
  const vtg_component_desc d = {n1, &MOTOR_OPS, m, 0, NULL, 0.0, 1, on, un};
  return vtg__builder_add_component(b, &d, NULL);
}

int vtg_gear_transmission_add_drive(vtg_system_builder *b, const vtg_params *params, const vtg_gear_drive_spec *spec)
{
  static const char *fn = "vtg_gear_transmission_add_drive";
  if (!b) return VTG_E_INVALID_ARG;
  vtg_context *ctx = vtg__builder_context(b);
  chain_params cp;
  int rc = check_spec(b, ctx, params, spec, fn);
  if (!rc) rc = read_chain(ctx, params, fn, &cp);
  if (rc) return rc;
  if (spec->mesh) *spec->mesh = NULL;
  vtg_gear_mesh *mesh = NULL; /* also validates every gear.* key */
  if ((rc = vtg_gear_mesh_create(ctx, params, &mesh))) return rc;
  size_t dof[5];
  if ((rc = add_pinion_chain(b, spec, &cp, vtg_gear_mesh_pair(mesh), dof))) {
    vtg_gear_mesh_destroy(mesh);
    return rc;
  }
  if ((rc = add_mesh(b, ctx, spec, mesh, dof))) return rc; /* mesh is the component's from here on */
  return spec->motor ? add_motor(b, ctx, spec, dof[0]) : VTG_OK;
}
