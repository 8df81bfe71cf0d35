/* Constant-speed runs of the coupled motor car-track model (include/vtgear/vehicle.h, docs/vehicle.md §6):
 * build (car, transmission, contact, track), static start, settle, record, summary statistics. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "core/internal.h"
#include "core/numerics.h"
#include "params/param_def.h"
#include "vehicle/vehicle_internal.h"
#include "vtgear/coupling.h"
#include "vtgear/gear.h"
#include "vtgear/integrator.h"
#include "vtgear/output.h"
#include "vtgear/vehicle.h"
#include "vtgear/wheelset.h"

/* Recorded columns of wheelset 1: name, system channel (NULL = computed), SI unit. Every further wheelset j of
 * vehicle.run.wheelsets adds COLS[2..] with the suffix _ws<j>, its bodies' digit 1 replaced (cols_build). */
static const struct {
  const char *name, *channel, *unit;
} COLS[] = {
  {"time_s", NULL, "s"},
  {"speed_m_s", "carbody.x.vel", "m/s"},
  {"dmf_N", "drive1.mesh.dmf_N", "N"},
  {"lcf_left_N", "wheel_rail1.left.fx", "N"},
  {"lcf_right_N", "wheel_rail1.right.fx", "N"},
  {"bogie_lat_acc_m_s2", "bogie1.y.acc", "m/s^2"},
  {"bogie_vert_acc_m_s2", "bogie1.z.acc", "m/s^2"},
  {"gearbox_lat_acc_m_s2", "gearbox1.y.acc", "m/s^2"},
  {"gearbox_vert_acc_m_s2", "gearbox1.z.acc", "m/s^2"},
  {"pinion_lat_acc_m_s2", "drive1.pinion.y.acc", "m/s^2"},
  {"pinion_vert_acc_m_s2", "drive1.pinion.z.acc", "m/s^2"},
  {"pinion_ang_acc_rad_s2", "drive1.pinion.rot.acc", "rad/s^2"},
  {"gear_ang_acc_rad_s2", "wheelset1.beta.acc", "rad/s^2"},
  {"wheel_left_ang_acc_rad_s2", "wheelset1.beta.acc", "rad/s^2"},  /* rigid wheelset: both wheels turn with the axle */
  {"wheel_right_ang_acc_rad_s2", "wheelset1.beta.acc", "rad/s^2"},
  {"wheel_left_long_force_N", "wheel_rail1.left.fx", "N"},
  {"wheel_left_lat_force_N", "wheel_rail1.left.fy", "N"},
  {"wheel_left_vert_force_N", "wheel_rail1.left.fz", "N"},
  {"wheel_right_long_force_N", "wheel_rail1.right.fx", "N"},
  {"wheel_right_lat_force_N", "wheel_rail1.right.fy", "N"},
  {"wheel_right_vert_force_N", "wheel_rail1.right.fz", "N"},
  {"bogie_box_lat_acc_m_s2", NULL, "m/s^2"},       /* bogie frame at the left primary spring seat over axle 1 */
  {"bogie_box_vert_acc_m_s2", NULL, "m/s^2"},
  {"gearbox_hanger_lat_acc_m_s2", NULL, "m/s^2"},  /* gearbox housing at its hanger (suspension link) */
  {"gearbox_hanger_vert_acc_m_s2", NULL, "m/s^2"},
  {"mesh_contact", "drive1.mesh.contact", "1"}, /* 1 drive flanks, 0 separated (inside the backlash), -1 back flanks */
};
enum { NCOL = sizeof COLS / sizeof COLS[0], NAME_LEN = 48, MAX_WS = 4 };
static int column(const char *name);
static int cols_build(vtg_vehicle_run *r);

/* Divergence bound of a recorded value, by the unit its column name ends in (docs/vehicle.md §6, "Divergence"):
 * far above anything a running train reaches (peak wheel-rail forces are a few 100 kN, axle-box accelerations a
 * few 100 g, mesh angular accelerations about 1e4 rad/s^2), far below the 1e290 an unstable explicit step reaches
 * within a few hundred steps. A value beyond it, or not finite, stops the run before the row is kept. */
static const struct {
  const char *suffix;
  double bound;
} DIVERGENCE[] = {
  {"_N", 1e8},          /* 100 MN: 1,400 static wheel loads */
  {"_m_s2", 1e5},       /* 10,000 g */
  {"_rad_s2", 1e7},
  {"_m_s", 1e3},        /* 3 x the speed of sound */
  {"mesh_contact", 1.0} /* -1, 0 or 1 */
};
static int row_check(const vtg_vehicle_run *r, const double *row, const char *func);

struct vtg_vehicle_run {
  vtg_context *ctx;
  vtg_params *params;
  vtg_system *sys;
  vtg_integrator *it;
  vtg__vehicle_car car;
  vtg__vehicle_transmission *tr;
  vtg_wheel_rail_coupling *wr;       /* the wheelsets on the track */
  int slab;                          /* 1: on the slab track, 0: the rigid track */
  vtg__vehicle_acceleration *acc;
  vtg_wheelset *flex;               /* flexible wheelset model (NULL: rigid wheelsets) */
  vtg__vehicle_flex_rotors *rotors; /* its spin terms */
  size_t nws, nflex, *fch;          /* recorded wheelsets; their coordinate accelerations (flexible): nws x nflex */
  double *frow, *fbuf;              /* 3 x nflex rows (gear seat, left, right wheel rotation) and nws x nflex samples */
  int ws[MAX_WS];                   /* recorded wheelsets, 0-based; ws[0] = 0 (wheelset 1) */
  size_t fcol[MAX_WS];              /* column of each recorded wheelset's gear_ang_acc (then left, right wheel) */
  size_t pcol[MAX_WS];              /* column of each recorded wheelset's bogie_box_lat_acc (then the 3 others) */
  vtg__vehicle_point pts[MAX_WS][2]; /* its frame point over the axle box and its gearbox hanger (run_points.c) */
  size_t ncol, *ch;                 /* recorded columns and their system channels (ch[0] unused: time) */
  char *names;                      /* ncol column names, NAME_LEN apart */
  double speed, dt, settle, duration, ecc_p, ecc_g;
  size_t decim, rows, cap;
  double *data;     /* rows x ncol */
  int done;
  double wall;
};

vtg_system *vtg__vehicle_run_system(vtg_vehicle_run *r) { return r ? r->sys : NULL; }

void vtg_vehicle_run_destroy(vtg_vehicle_run *r)
{
  if (!r) return;
  vtg_integrator_destroy(r->it);
  vtg_system_destroy(r->sys);
  vtg__vehicle_transmission_destroy(r->tr);
  vtg_wheel_rail_coupling_destroy(r->wr);
  vtg__vehicle_acceleration_destroy(r->acc);
  vtg__vehicle_flex_rotors_destroy(r->rotors);
  vtg_wheelset_destroy(r->flex);
  vtg__free(r->fch);
  vtg__free(r->frow);
  vtg__free(r->ch);
  vtg__free(r->names);
  vtg_params_destroy(r->params);
  vtg__free(r->data);
  vtg__free(r);
}

/* Mass, inertias and the CG offset of the wheelsets from the wheelset model, for both wheelset models
 * (wheelset.mass_properties: the FE model with its lumped parts, or the paper's Table 3), so rigid and flexible runs
 * are like for like; a flexible model is kept in r->flex (its modes enter the car). */
static int wheelset_inputs(vtg_vehicle_run *r, int flexible, vtg__vehicle_static_inputs *in, double inertia[3],
                           double *iyy)
{
  vtg_context *ctx = r->ctx;
  const vtg_params *p = r->params;
  int rc;
  double mprop[4], pl[3], pr[3];
  vtg_wheelset *ws = NULL;
  if ((rc = vtg_wheelset_create(ctx, p, &ws)) || (rc = vtg_wheelset_mass_properties(ws, mprop)) ||
      (rc = vtg_wheelset_point_position(ws, VTG_WHEELSET_CONTACT_LEFT, pl)) ||
      (rc = vtg_wheelset_point_position(ws, VTG_WHEELSET_CONTACT_RIGHT, pr))) {
    vtg_wheelset_destroy(ws);
    return rc;
  }
  in->wheelset_mass = mprop[0];
  in->wheelset_cg_y = -0.5 * (pl[1] + pr[1]); /* the contact circles lie symmetric about the geometric centre */
  for (int k = 0; k < 3; ++k) inertia[k] = mprop[1 + k];
  *iyy = mprop[2];
  if (flexible) {
    r->flex = ws;
    in->flex = r->flex;
  } else
    vtg_wheelset_destroy(ws);
  return VTG_OK;
}

/* Angular accelerations of the gear seat and the wheels of a flexible wheelset: rows of the wheelset model . qdd,
 * and the channels of each recorded wheelset's own coordinates. */
static int flex_rows(vtg_vehicle_run *r)
{
  static const char *func = "vtg_vehicle_run_create";
  vtg_context *ctx = r->ctx;
  int rc;
  r->nflex = vtg_wheelset_dof_count(r->flex);
  r->fch = vtg__calloc(ctx, r->nws * r->nflex, sizeof *r->fch);
  r->frow = vtg__calloc(ctx, (3 + r->nws) * r->nflex, sizeof *r->frow);
  if (!r->fch || !r->frow) return VTG_E_NOMEM;
  r->fbuf = r->frow + 3 * r->nflex;
  static const int pts[3] = {VTG_WHEELSET_GEAR, VTG_WHEELSET_CONTACT_LEFT, VTG_WHEELSET_CONTACT_RIGHT};
  for (int k = 0; k < 3; ++k)
    if ((rc = vtg_wheelset_point_row(r->flex, pts[k], 4, r->frow + (size_t)k * r->nflex, r->nflex))) return rc;
  for (size_t w = 0; w < r->nws; ++w) /* the same modal rows with wheelset j's own coordinates */
    for (size_t k = 0; k < r->nflex; ++k) {
      char nm[96], own[16];
      const char *dof = vtg_system_dof_name(r->sys, r->car.wheelset[r->ws[w]] + k);
      const int len = snprintf(own, sizeof own, "wheelset%d.", r->ws[w] + 1);
      if (!dof || strncmp(dof, own, (size_t)len)) /* the body's coordinates, then its modal block (assembly.c) */
        return vtg__fail(ctx, VTG_E_STATE, "%s: coordinate %zu of wheelset %d is '%s'", func, k, r->ws[w] + 1,
                         dof ? dof : "(none)");
      snprintf(nm, sizeof nm, "%s.acc", dof);
      if ((rc = vtg_system_find_channel(r->sys, nm, &r->fch[w * r->nflex + k]))) return rc;
    }
  return VTG_OK;
}

/* The points of the recorded wheelsets' bogie frame (over the axle box, left) and gearbox (hanger). */
static int points_bind(vtg_vehicle_run *r)
{
  int rc;
  for (size_t w = 0; w < r->nws; ++w) {
    const int j = r->ws[w];
    char bog[24], gb[24];
    snprintf(bog, sizeof bog, "bogie%d", j / 2 + 1);
    snprintf(gb, sizeof gb, "gearbox%d", j + 1);
    if ((rc = vtg__vehicle_point_bind(r->ctx, r->sys, r->car.bogie[j / 2], bog, r->car.box_point[j], &r->pts[w][0])) ||
        (rc = vtg__vehicle_point_bind(r->ctx, r->sys, r->car.gearbox[j], gb, r->car.hanger_point[j], &r->pts[w][1])))
      return rc;
  }
  return VTG_OK;
}

/* Lateral and vertical acceleration of the points into their columns of a row. */
static void points_sample(const vtg_vehicle_run *r, double *row)
{
  for (size_t w = 0; w < r->nws; ++w)
    for (int k = 0; k < 2; ++k) {
      const vtg__vehicle_point *pt = &r->pts[w][k];
      double acc[6], a[3];
      vtg_system_sample(r->sys, pt->n, pt->ch, acc);
      vtg__vehicle_point_acc(pt, acc, a);
      row[r->pcol[w] + 2 * (size_t)k] = a[1];
      row[r->pcol[w] + 2 * (size_t)k + 1] = a[2];
    }
}

/* The static start: the track deflected, every body lowered onto it, the mesh at its static deflection. */
static int static_start(vtg_vehicle_run *r)
{
  vtg_context *ctx = r->ctx;
  int rc;
  const size_t n = vtg_system_dof_count(r->sys);
  double *q = vtg__calloc(ctx, n, sizeof *q);
  if (!q) return VTG_E_NOMEM;
  if ((rc = vtg_wheel_rail_coupling_static_start(r->wr, r->sys, q, n, NULL))) {
    vtg__free(q);
    return rc;
  }
  vtg__vehicle_transmission_start(r->tr, q, n);
  rc = vtg_system_set_state(r->sys, 0.0, q, NULL);
  vtg__free(q);
  return rc;
}

int vtg_vehicle_run_create(vtg_context *ctx, const vtg_params *params, vtg_vehicle_run **out)
{
  static const char *func = "vtg_vehicle_run_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, params, func, "params");
  if (!rc) rc = vtg__check_ptr(ctx, out, func, "out");
  if (rc) return rc;
  if (!ctx) return VTG_E_INVALID_ARG;
  double mode = 0, wsmodel = 0, track = 0, rate = 0, r0 = 0, gy = 0, iyy = 0;
  struct { const char *key; double *v; } keys[] = {
    {"vehicle.run.mode", &mode}, {"wheelset.model", &wsmodel}, {"vehicle.run.track", &track},
    {"vehicle.run.sample_rate", &rate}, {"wheelset.wheel.radius", &r0}, {"wheelset.gear.position", &gy}};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i)
    if ((rc = vtg__param_get(params, keys[i].key, keys[i].v))) return vtg__fail(ctx, rc, "%s: cannot read '%s'", func, keys[i].key);
  const int accel = mode == 1.0; /* choice 1 = acceleration */
  vtg_vehicle_run *r = vtg__calloc(ctx, 1, sizeof *r);
  if (!r) return VTG_E_NOMEM;
  r->ctx = ctx;
  vtg_system_builder *b = NULL;
  if ((rc = vtg_params_copy(params, &r->params))) goto fail;
  const vtg_params *p = r->params;
  if ((rc = vtg__param_get(p, "vehicle.run.speed", &r->speed)) || (rc = vtg__param_get(p, "solver.dt", &r->dt)) ||
      (rc = vtg__param_get(p, "vehicle.run.settle", &r->settle)) ||
      (rc = vtg__param_get(p, "vehicle.run.duration", &r->duration)) ||
      (rc = vtg__param_get(p, "gear.pinion.eccentricity", &r->ecc_p)) ||
      (rc = vtg__param_get(p, "gear.wheel.eccentricity", &r->ecc_g)))
    goto fail;
  double centre = 0, poff = 0;
  if ((rc = vtg__param_get(p, "gear.centre_distance", &centre)) ||
      (rc = vtg__param_get(p, "gear.housing.pinion_offset", &poff)))
    goto fail;
  /* pinion mass as the gear pair derives it (the gear wheel is part of the wheelset model) */
  double mp = 0;
  {
    vtg_gear_pair *pair = NULL;
    if ((rc = vtg_gear_pair_create(ctx, p, &pair))) goto fail;
    rc = vtg_gear_pair_get(pair, "mass_pinion", &mp);
    vtg_gear_pair_destroy(pair);
    if (rc) goto fail;
  }
  double semi = 0;
  if ((rc = vtg__param_get(p, "wheelset.contact.semi_span", &semi))) goto fail;
  vtg__vehicle_static_inputs in = {0, 0, mp, centre, poff, gy, semi, NULL};
  double inertia[3] = {0, 0, 0};
  if ((rc = wheelset_inputs(r, wsmodel == 0.0 /* choice 0 = flexible */, &in, inertia, &iyy))) goto fail;
  if ((rc = vtg_system_builder_create(ctx, p, &b))) goto fail;
  if ((rc = vtg__vehicle_add_car(ctx, p, b, &in, r0, inertia, 1, &r->car))) goto fail;
  if (r->flex && (rc = vtg__vehicle_add_flex_rotors(ctx, b, &r->car, r->speed / r0, &r->rotors))) goto fail;
  r->slab = track == 0.0; /* choice 0 = slab */
  if ((rc = vtg__vehicle_add_coupling(ctx, p, b, &r->car, r->slab, r->speed, r0, in.wheelset_cg_y, &r->wr))) goto fail;
  if ((rc = vtg__vehicle_add_transmission(ctx, p, b, &r->car, &in, r->speed, r0, !accel, &r->tr))) goto fail;
  if (accel && (rc = vtg__vehicle_add_acceleration(ctx, p, b, &r->car, r->tr, r->speed, r0, iyy, &r->acc))) goto fail;
  if ((rc = vtg_system_build(b, &r->sys))) goto fail;
  vtg_system_builder_destroy(b);
  b = NULL;
  if ((rc = vtg_wheel_rail_coupling_bind(r->wr, r->sys))) goto fail;
  if ((rc = cols_build(r)) || (rc = points_bind(r))) goto fail;
  if (r->flex && (rc = flex_rows(r))) goto fail;
  if ((rc = static_start(r))) goto fail;
  if (r->slab) { /* creep-damping step limit; vehicle.run.dt_policy = creep_limit may lower dt (docs/timestep.md) */
    double dt_use = r->dt, policy = 0.0;
    vtg_creep_step_policy pol = {0, 1.0, rate};
    if ((rc = vtg__param_get(p, "vehicle.run.dt_policy", &policy)) ||
        (rc = vtg__param_get(p, "vehicle.run.dt_margin", &pol.margin)))
      goto fail;
    pol.adapt = policy == 1.0; /* choice 1 = creep_limit */
    if ((rc = vtg_wheel_rail_coupling_creep_check(r->wr, r->sys, p, &pol, &dt_use))) goto fail;
    if (dt_use != r->dt && (rc = vtg_params_set(r->params, "solver.dt", dt_use))) goto fail;
    r->dt = dt_use; /* the integrator reads solver.dt; summary dt_s reports it */
  }
  if ((rc = vtg_integrator_create(ctx, p, r->sys, &r->it))) goto fail;
  r->decim = (size_t)floor(1.0 / (rate * r->dt) + 0.5);
  if (r->decim < 1) r->decim = 1;
  r->cap = (size_t)(r->duration / (r->dt * r->decim)) + 2;
  r->data = vtg__calloc(ctx, r->cap * r->ncol, sizeof *r->data);
  if (!r->data) {
    rc = VTG_E_NOMEM;
    goto fail;
  }
  *out = r;
  return VTG_OK;
fail:
  vtg_system_builder_destroy(b);
  vtg_vehicle_run_destroy(r);
  return rc;
}

int vtg_vehicle_run_execute(vtg_vehicle_run *r, vtg_vehicle_progress_fn progress, void *user)
{
  static const char *func = "vtg_vehicle_run_execute";
  if (!r) return VTG_E_INVALID_ARG;
  if (r->done) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the run was executed already", func);
  r->done = 1;
  const size_t chunk = 200; /* the track window is checked between chunks */
  const size_t n_settle = (size_t)floor(r->settle / r->dt + 0.5);
  const size_t n_rec = (r->cap - 2) * r->decim, n_total = n_settle + n_rec;
  const double t_total = n_total * r->dt;
  struct timespec w0, w1;
  timespec_get(&w0, TIME_UTC);
  size_t k = 0;
  int rc = VTG_OK;
  if (n_settle == 0) vtg__vehicle_transmission_reset_counters(r->tr); /* the summary counts the recorded window */
  while (k < n_total) {
    if ((rc = vtg_wheel_rail_coupling_follow(r->wr, r->sys, NULL))) break;
    size_t m = n_total - k < chunk ? n_total - k : chunk;
    /* One BLAS-thread section per chunk: the per-step sections inside nest (a depth count), so OpenBLAS's
     * thread count is set once per 200 steps, not twice per step (src/core/blas.c). */
    vtg__blas_serial_begin();
    for (size_t s = 0; s < m; ++s, ++k) {
      if ((rc = vtg_integrator_step(r->it))) break;
      if (k + 1 == n_settle) vtg__vehicle_transmission_reset_counters(r->tr);
      if (k + 1 > n_settle && (k + 1 - n_settle) % r->decim == 0 && r->rows < r->cap) {
        double *row = r->data + r->rows * r->ncol;
        vtg_system_sample(r->sys, r->ncol - 1, r->ch + 1, row + 1);
        row[0] = vtg_system_time(r->sys) - r->settle;
        row[1] += r->speed; /* car body's perturbation velocity on top of the running speed */
        points_sample(r, row);
        if (r->flex) { /* flexible wheelset: each wheel and the gear seat turn with the axle's torsion */
          vtg_system_sample(r->sys, r->nws * r->nflex, r->fch, r->fbuf);
          for (size_t j = 0; j < r->nws; ++j)
            for (int w = 0; w < 3; ++w) {
              double a = 0.0;
              for (size_t i = 0; i < r->nflex; ++i) a += r->frow[(size_t)w * r->nflex + i] * r->fbuf[j * r->nflex + i];
              row[r->fcol[j] + (size_t)w] = a;
            }
        }
        if ((rc = row_check(r, row, func))) break; /* the row is not kept: the last one is the last good sample */
        ++r->rows;
      }
    }
    vtg__blas_serial_end();
    if (rc) break;
    if (progress && progress(user, k * r->dt, t_total)) {
      rc = vtg__fail(r->ctx, VTG_E_STATE, "%s: stopped by the progress callback at t = %g s", func, k * r->dt);
      break;
    }
  }
  timespec_get(&w1, TIME_UTC);
  r->wall = (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec);
  return rc;
}

static double divergence_bound(const char *name)
{
  size_t len = strlen(name);
  if (len > 4 && strncmp(name + len - 4, "_ws", 3) == 0) len -= 4; /* wheelsets 2-4: "<column>_ws<j>" */
  for (size_t i = 0; i < sizeof DIVERGENCE / sizeof DIVERGENCE[0]; ++i) {
    const size_t n = strlen(DIVERGENCE[i].suffix);
    if (len >= n && strncmp(name + len - n, DIVERGENCE[i].suffix, n) == 0) return DIVERGENCE[i].bound;
  }
  return INFINITY;
}

/* The first value of a new row that is not finite or beyond its divergence bound stops the run: time, column,
 * system channel (the DOF or element it reads) and cause in the message. */
static int row_check(const vtg_vehicle_run *r, const double *row, const char *func)
{
  for (size_t c = 1; c < r->ncol; ++c) {
    const double v = row[c], bound = divergence_bound(r->names + c * NAME_LEN);
    if (isfinite(v) && fabs(v) <= bound) continue;
    const char *src = vtg_system_channel_name(r->sys, r->ch[c]);
    if (!isfinite(v))
      return vtg__fail(r->ctx, VTG_E_NONFINITE, "%s: the integration diverged at t = %.9g s: %s (%s) is %g; "
                       "reduce solver.dt (solver.stability_check = error finds the stability limit)", func, row[0],
                       r->names + c * NAME_LEN, src ? src : "?", v);
    return vtg__fail(r->ctx, VTG_E_UNSTABLE, "%s: the integration diverged at t = %.9g s: %s (%s) = %.6g beyond the "
                     "divergence bound %g (docs/vehicle.md); reduce solver.dt (solver.stability_check = error finds "
                     "the stability limit)", func, row[0], r->names + c * NAME_LEN,
                     src ? src : "?", v, bound);
  }
  return VTG_OK;
}

size_t vtg_vehicle_run_channel_count(const vtg_vehicle_run *r) { return r ? r->ncol : 0; }

const char *vtg_vehicle_run_channel_name(const vtg_vehicle_run *r, size_t i)
{
  return r && i < r->ncol ? r->names + i * NAME_LEN : NULL;
}

const char *vtg_vehicle_run_channel_unit(const vtg_vehicle_run *r, size_t i)
{
  if (!r || i >= r->ncol) return NULL;
  return i < NCOL ? COLS[i].unit : COLS[2 + (i - NCOL) % (NCOL - 2)].unit; /* wheelset j repeats COLS[2..] */
}

size_t vtg_vehicle_run_rows(const vtg_vehicle_run *r) { return r ? r->rows : 0; }

int vtg_vehicle_run_channels(const vtg_vehicle_run *r, double *data, size_t size)
{
  static const char *func = "vtg_vehicle_run_channels";
  if (!r) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(r->ctx, data, func, "data");
  if (rc) return rc;
  if (!r->done) return vtg__fail(r->ctx, VTG_E_STATE, "%s: the run has not been executed", func);
  if (size < r->rows * r->ncol)
    return vtg__fail(r->ctx, VTG_E_DIM, "%s: size %zu < rows x channels = %zu", func, size, r->rows * r->ncol);
  memcpy(data, r->data, r->rows * r->ncol * sizeof *data);
  return VTG_OK;
}

static int column(const char *name)
{
  for (int c = 0; c < NCOL; ++c)
    if (strcmp(COLS[c].name, name) == 0) return c;
  return -1;
}

/* vehicle.run.wheelsets: comma-separated numbers 1-4, each at most once; sets r->ws (wheelset 1 first, the others
 * ascending) and r->nws. Junk, 0, 5, duplicates and empty items give VTG_E_RANGE naming key and value. */
static int wheelsets_parse(vtg_vehicle_run *r)
{
  static const char *key = "vehicle.run.wheelsets";
  const char *text = vtg__param_text(r->params, key);
  if (!text) return vtg__fail(r->ctx, VTG_E_UNKNOWN_KEY, "vtg_vehicle_run_create: cannot read '%s'", key);
  unsigned mask = 0;
  const char *s = text;
  for (;;) {
    while (*s == ' ') ++s;
    if (*s < '1' || *s > '4' || (s[1] >= '0' && s[1] <= '9'))
      return vtg__fail(r->ctx, VTG_E_RANGE, "vtg_vehicle_run_create: %s = '%s': expected wheelset numbers 1-4 "
                       "separated by commas", key, text);
    const unsigned bit = 1u << (*s - '1');
    if (mask & bit)
      return vtg__fail(r->ctx, VTG_E_RANGE, "vtg_vehicle_run_create: %s = '%s': wheelset %c listed twice", key, text,
                       *s);
    mask |= bit;
    ++s;
    while (*s == ' ') ++s;
    if (*s == '\0') break;
    if (*s++ != ',')
      return vtg__fail(r->ctx, VTG_E_RANGE, "vtg_vehicle_run_create: %s = '%s': expected wheelset numbers 1-4 "
                       "separated by commas", key, text);
  }
  r->ws[0] = 0;
  r->nws = 1;
  for (int j = 1; j < MAX_WS; ++j)
    if (mask & (1u << j)) r->ws[r->nws++] = j;
  return VTG_OK;
}

/* Column names and system channels of the recorded wheelsets: wheelset 1 as COLS, wheelset j the channels of
 * mesh<j>, wheel_rail<j>, gearbox<j>, pinion<j>, wheelset<j> and of its bogie frame (wheelsets 1-2 run in bogie1,
 * 3-4 in bogie2: assembly.c). */
static int cols_build(vtg_vehicle_run *r)
{
  int rc = wheelsets_parse(r);
  if (rc) return rc;
  r->ncol = NCOL + (r->nws - 1) * (NCOL - 2);
  r->names = vtg__calloc(r->ctx, r->ncol, NAME_LEN);
  r->ch = vtg__calloc(r->ctx, r->ncol, sizeof *r->ch);
  if (!r->names || !r->ch) return VTG_E_NOMEM;
  size_t col = 0;
  const int gear_col = column("gear_ang_acc_rad_s2"); /* then wheel_left_..., wheel_right_ang_acc_rad_s2 */
  const int point_col = column("bogie_box_lat_acc_m_s2"); /* then bogie_box_vert_, gearbox_hanger_lat_, _vert_ */
  for (size_t w = 0; w < r->nws; ++w)
    for (int c = w ? 2 : 0; c < NCOL; ++c, ++col) {
      char *nm = r->names + col * NAME_LEN;
      if (c == gear_col) r->fcol[w] = col;
      if (c == point_col) r->pcol[w] = col;
      if (w == 0) snprintf(nm, NAME_LEN, "%s", COLS[c].name);
      else snprintf(nm, NAME_LEN, "%s_ws%d", COLS[c].name, r->ws[w] + 1);
      if (!COLS[c].channel) continue;
      char chn[64];
      snprintf(chn, sizeof chn, "%s", COLS[c].channel);
      char *dot = strchr(chn, '.'); /* the body's number precedes the first dot: "drive1.mesh.dmf_N", "bogie1.y.acc" */
      const int bogie = strncmp(chn, "bogie", 5) == 0;
      if (dot && dot > chn && dot[-1] == '1') dot[-1] = (char)('1' + (bogie ? r->ws[w] / 2 : r->ws[w]));
      if ((rc = vtg_system_find_channel(r->sys, chn, &r->ch[col]))) return rc;
    }
  return VTG_OK;
}

/* RMS and maximum of column c over the recorded rows (NaN without rows) */
static vtg__stats col_stats(const vtg_vehicle_run *r, int c)
{
  vtg__stats st;
  vtg__stats_strided(r->data + c, r->rows, r->ncol, &st);
  return st;
}

static double col_rms(const vtg_vehicle_run *r, int c)
{
  vtg__stats st = col_stats(r, c);
  return vtg__stats_rms(&st);
}

static double col_max(const vtg_vehicle_run *r, int c)
{
  vtg__stats st = col_stats(r, c);
  return r->rows ? st.max : NAN;
}

/* share of the recorded samples at which column c equals `level` (the mesh contact state is 1, 0 or -1) */
static double col_fraction(const vtg_vehicle_run *r, int c, double level)
{
  size_t k = 0;
  for (size_t i = 0; i < r->rows; ++i)
    if (r->data[i * r->ncol + c] == level) ++k;
  return r->rows ? (double)k / (double)r->rows : NAN;
}

int vtg_vehicle_run_summary(const vtg_vehicle_run *r, const char *name, double *value)
{
  static const char *func = "vtg_vehicle_run_summary";
  if (!r) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(r->ctx, name, func, "name");
  if (!rc) rc = vtg__check_ptr(r->ctx, value, func, "value");
  if (rc) return rc;
  static const struct {
    const char *name, *col;
    int kind; /* 0 rms, 1 max, 2 rms in g, 3 fraction of samples at 0 (tooth separation), 4 ... at -1 */
  } S[] = {
    {"bogie_lat_acc_rms_g", "bogie_lat_acc_m_s2", 2}, {"bogie_vert_acc_rms_g", "bogie_vert_acc_m_s2", 2},
    {"gearbox_lat_acc_rms_g", "gearbox_lat_acc_m_s2", 2}, {"gearbox_vert_acc_rms_g", "gearbox_vert_acc_m_s2", 2},
    {"bogie_box_lat_acc_rms_g", "bogie_box_lat_acc_m_s2", 2}, {"bogie_box_vert_acc_rms_g", "bogie_box_vert_acc_m_s2", 2},
    {"gearbox_hanger_lat_acc_rms_g", "gearbox_hanger_lat_acc_m_s2", 2},
    {"gearbox_hanger_vert_acc_rms_g", "gearbox_hanger_vert_acc_m_s2", 2},
    {"dmf_rms_N", "dmf_N", 0}, {"dmf_max_N", "dmf_N", 1}, {"lcf_left_rms_N", "lcf_left_N", 0},
    {"lcf_right_rms_N", "lcf_right_N", 0}, {"lcf_left_max_N", "lcf_left_N", 1}, {"lcf_right_max_N", "lcf_right_N", 1},
    {"pinion_ang_acc_rms_rad_s2", "pinion_ang_acc_rad_s2", 0}, {"gear_ang_acc_rms_rad_s2", "gear_ang_acc_rad_s2", 0},
    {"wheel_left_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rad_s2", 0},
    {"wheel_right_ang_acc_rms_rad_s2", "wheel_right_ang_acc_rad_s2", 0},
    {"mesh_separation_fraction", "mesh_contact", 3}, {"mesh_back_contact_fraction", "mesh_contact", 4}};
  if (strcmp(name, "speed_kmh") == 0) return *value = r->speed * 3.6, VTG_OK;
  if (strcmp(name, "pinion_eccentricity_m") == 0) return *value = r->ecc_p, VTG_OK;
  if (strcmp(name, "gear_eccentricity_m") == 0) return *value = r->ecc_g, VTG_OK;
  if (strcmp(name, "duration_s") == 0) return *value = r->duration, VTG_OK;
  if (strcmp(name, "dt_s") == 0) return *value = r->dt, VTG_OK;
  if (!r->done) return vtg__fail(r->ctx, VTG_E_STATE, "%s: '%s' needs an executed run", func, name);
  if (strcmp(name, "wall_time_s") == 0) return *value = r->wall, VTG_OK;
  if (strcmp(name, "mesh_separations") == 0 || strcmp(name, "mesh_back_contacts") == 0) {
    size_t sep = 0, back = 0; /* mesh 1, every accepted step of the recorded window */
    vtg__vehicle_transmission_counters(r->tr, 0, &sep, &back);
    *value = (double)(strcmp(name, "mesh_separations") == 0 ? sep : back);
    return VTG_OK;
  }
  if (strcmp(name, "acceleration_m_s2") == 0) { /* least-squares slope of the speed over the recorded window */
    double st = 0, sv = 0, stt = 0, stv = 0, nn = (double)r->rows;
    for (size_t i = 0; i < r->rows; ++i) {
      double t = r->data[i * r->ncol], v = r->data[i * r->ncol + 1];
      st += t;
      sv += v;
      stt += t * t;
      stv += t * v;
    }
    double den = nn * stt - st * st;
    *value = r->rows > 1 && den > 0 ? (nn * stv - st * sv) / den : NAN;
    return VTG_OK;
  }
  if (strcmp(name, "realtime_factor") == 0) {
    *value = r->wall > 0 ? (r->settle + r->rows * r->decim * r->dt) / r->wall : INFINITY;
    return VTG_OK;
  }
  for (size_t i = 0; i < sizeof S / sizeof S[0]; ++i)
    if (strcmp(name, S[i].name) == 0) {
      int c = column(S[i].col);
      double v = S[i].kind == 1 ? col_max(r, c) : S[i].kind >= 3 ? col_fraction(r, c, S[i].kind == 3 ? 0.0 : -1.0)
                                                                 : col_rms(r, c);
      double g = 9.81;
      if (S[i].kind == 2 && vtg__param_get(r->params, "core.gravity", &g) == VTG_OK) v /= g;
      *value = v;
      return VTG_OK;
    }
  return vtg__fail(r->ctx, VTG_E_UNKNOWN_KEY, "%s: unknown summary figure '%s'", func, name);
}
