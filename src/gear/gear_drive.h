/* Private side of the transmission components (src/gear/gear_drive.c): the lookups behind the public
 * vtg_gear_transmission_* calls of a built system and the gear rig. Never installed. */
#ifndef VTGEAR_SRC_GEAR_DRIVE_H
#define VTGEAR_SRC_GEAR_DRIVE_H

#include <stddef.h>
#include "vtgear/gear.h"
#include "vtgear/system.h"

#define VTG__GEAR_NAME_LEN 256

typedef struct vtg__gear_mesh_comp vtg__gear_mesh_comp;
typedef struct vtg__gear_motor_comp vtg__gear_motor_comp;

/* The components of transmission @p prefix of a built system, NULL when there is none (no message). */
vtg__gear_mesh_comp *vtg__gear_find_mesh_comp(const vtg_system *sys, const char *prefix);
vtg__gear_motor_comp *vtg__gear_find_motor_comp(const vtg_system *sys, const char *prefix);
vtg_gear_mesh *vtg__gear_mesh_comp_mesh(vtg__gear_mesh_comp *c);

/* The motor torque law: constant, table over the rotor speed (copied; checks in the message of fn), callback
 * (NULL: constant); the torque at time t and rotor speed w (rad/s, total). */
void vtg__gear_motor_set_constant(vtg__gear_motor_comp *m, double torque);
int vtg__gear_motor_set_table(vtg_context *ctx, const char *fn, vtg__gear_motor_comp *m, const double w[],
                              const double t[], size_t n);
void vtg__gear_motor_set_callback(vtg__gear_motor_comp *m, vtg_gear_torque_fn f, void *user);
double vtg__gear_motor_torque_at(const vtg__gear_motor_comp *m, double t, double w);

#endif
