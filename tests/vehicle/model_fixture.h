/* The white-box vehicle tests' model: the motor car (paper Table 3 wheelset) on a rigid or slab track, with or
 * without its transmission, built through the private assembly functions. One definition for every test. */
#ifndef VTGEAR_TESTS_VEHICLE_MODEL_FIXTURE_H
#define VTGEAR_TESTS_VEHICLE_MODEL_FIXTURE_H

#include <stdio.h>
#include <string.h>
#include "vtgear/vtgear.h"
#include "contact/coupling_internal.h"
#include "vehicle/vehicle_internal.h"

enum { FIXTURE_RIGID_TRACK = 0, FIXTURE_SLAB_TRACK = 1 };

typedef struct {
  vtg_system *sys;
  vtg_wheel_rail_coupling *wr;  /* the wheelsets on the track (FIXTURE_*) */
  double z_static;              /* static contact approach of a wheelset on undeflected rails (m, < 0) */
  vtg__vehicle_transmission *tr; /* NULL without transmission */
  vtg__vehicle_car car;
} model;

/* The inputs owned by other subsystems: paper Table 3 wheelset (1627 kg) with the 110 kg gear wheel at the gear
 * plane y = 0.42 m, the 19.7 kg pinion, Table 1's 380 mm centre distance, the housing's pinion offset 0.19 m,
 * contact semi-span 0.7465 m. */
static const vtg__vehicle_static_inputs FIXTURE_INPUTS = {1627.0, 110.0 * 0.42 / 1627.0, 19.7, 0.38, 0.19, 0.42,
                                                         0.7465, NULL};

/* track: FIXTURE_*; transmission: add the drive train (motor torque of the characteristic at speed); in: the
 * static inputs (FIXTURE_INPUTS, or a variant such as a drive on the centre line). */
static int fixture_build_with(vtg_context *ctx, const vtg_params *p, double speed, int track, int transmission,
                              const vtg__vehicle_static_inputs *inputs, model *m)
{
  const double r0 = 0.46, inertia[3] = {825.0, 132.0, 830.0}; /* paper Table 3 */
  vtg__vehicle_static_inputs in = *inputs;
  vtg_system_builder *b = NULL;
  memset(m, 0, sizeof *m);
  int rc = vtg_system_builder_create(ctx, p, &b);
  if (!rc) rc = vtg__vehicle_add_car(ctx, p, b, &in, r0, inertia, transmission, &m->car);
  if (!rc)
    rc = vtg__vehicle_add_coupling(ctx, p, b, &m->car, track == FIXTURE_SLAB_TRACK, speed, r0, in.wheelset_cg_y, &m->wr);
  if (!rc)
    rc = vtg_wheel_rail_coupling_contact_approach(m->wr, 0, m->car.statics.wheel_left + m->car.statics.wheel_right,
                                                  &m->z_static);
  if (!rc && transmission) rc = vtg__vehicle_add_transmission(ctx, p, b, &m->car, &in, speed, r0, 1, &m->tr);
  if (!rc) rc = vtg_system_build(b, &m->sys);
  if (!rc) rc = vtg_wheel_rail_coupling_bind(m->wr, m->sys);
  vtg_system_builder_destroy(b);
  if (rc) printf("  build failed: %s\n", vtg_context_last_message(ctx));
  return rc;
}

static int fixture_build(vtg_context *ctx, const vtg_params *p, double speed, int track, int transmission, model *m)
{
  return fixture_build_with(ctx, p, speed, track, transmission, &FIXTURE_INPUTS, m);
}

/* Slab track: the track deflected under the static wheel loads and every vehicle body (the DOFs named *.z outside
 * the track) lowered onto the deflected rails: contact approach + rail deflection; the lowering in *dz. */
static inline int fixture_static_start(const model *m, double *q, double *dz)
{
  return vtg_wheel_rail_coupling_static_start(m->wr, m->sys, q, vtg_system_dof_count(m->sys), dz);
}

static void fixture_destroy(model *m)
{
  vtg_system_destroy(m->sys);
  vtg_wheel_rail_coupling_destroy(m->wr);
  vtg__vehicle_transmission_destroy(m->tr);
  memset(m, 0, sizeof *m);
}

#endif
