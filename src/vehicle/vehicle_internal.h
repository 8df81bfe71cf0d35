/* Private helpers of the vehicle subsystem. Never installed. */
#ifndef VTGEAR_SRC_VEHICLE_INTERNAL_H
#define VTGEAR_SRC_VEHICLE_INTERNAL_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/params.h"

/* Most points a damper law may have in the registry (keys <prefix>.v1 .. .v<N>). */
#define VTG_DAMPER_MAX_POINTS 8

/* Table size sufficient for a law of npts points: 2 npts + 1 (origin), + 4 for the saturation points. */
#define VTG_DAMPER_TABLE_SIZE(npts) (2 * (npts) + 5)

/* Build the antisymmetric piecewise-linear force-velocity table of a damper from its registry keys
 * <prefix>.v1..v<npts> (m/s, strictly increasing, > 0), <prefix>.f1..f<npts> (N, > 0, non-decreasing)
 * and <prefix>.f_max (N; 0 = no saturation, else >= f<npts>). The law is linear from the origin to the
 * first point. Without saturation the end segment's slope continues beyond the table (the convention
 * of vtg_system_builder_add_pwl_damper); with f_max it continues up to f_max and the law is flat
 * beyond (two points at f_max keep the end-slope extrapolation flat).
 * Writes *n <= cap points into v (increasing) and f; VTG_DAMPER_TABLE_SIZE(npts) always suffices.
 * Returns VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (npts 0 or too many, cap too small),
 * VTG_E_UNKNOWN_KEY, VTG_E_RANGE (non-monotonic points; the message names the key). */
int vtg__vehicle_damper_table(vtg_context *ctx, const vtg_params *p, const char *prefix, size_t npts, double *v,
                              double *f, size_t cap, size_t *n);

/* The same table made strictly increasing for a damper in series with a spring (the Maxwell element inverts the
 * law, de/dt = f^-1(F)): every flat (saturated) segment gets the slope <prefix>.saturated_slope (N s/m, > 0),
 * antisymmetrically. Returns as vtg__vehicle_damper_table, VTG_E_RANGE also for a slope <= 0. */
int vtg__vehicle_damper_table_invertible(vtg_context *ctx, const vtg_params *p, const char *prefix, size_t npts,
                                         double *v, double *f, size_t cap, size_t *n);

/* Quantities of the static load distribution that other subsystems own (wheelset.*, gear.*), handed in so
 * that the vehicle statics do not depend on their keys. Lengths in m, masses in kg. */
typedef struct vtg__vehicle_static_inputs {
  double wheelset_mass;     /* one wheelset including its gear wheel (paper Table 3: 1627 kg) */
  double wheelset_cg_y;     /* lateral CG offset of the wheelset (> 0 towards the gear, left) */
  double pinion_mass;       /* pinion, borne in the gearbox housing */
  double centre_distance;   /* gear pair centre distance a (pinion at x = a from the axle, horizontal) */
  double pinion_offset;     /* housing CG to pinion along x (gear.housing.pinion_offset) */
  double gear_y;            /* lateral position of the gear plane = gearbox link and bearings */
  double contact_semi_span; /* lateral semi-span of the wheel-rail contact points, b */
  const struct vtg_wheelset *flex; /* flexible wheelset model (borrowed), NULL: rigid 6-DOF wheelsets */
} vtg__vehicle_static_inputs;

/* Static loads (N, compression/tension magnitudes carried in the vertical direction under gravity) of one
 * axle unit; by the car's fore-aft symmetry every axle is the same. */
typedef struct vtg__vehicle_static_loads {
  double airspring;        /* per air spring (4 per car) */
  double primary_left;     /* per axle box spring on the left (gear) side */
  double primary_right;    /* per axle box spring on the right side */
  double motor_mount;      /* per motor mount point (2 per motor) */
  double gearbox_link;     /* suspension link of one gearbox (tension, the housing hangs from the frame) */
  double gearbox_bearing;  /* gearbox on its axle (both bearings together) */
  double wheel_left;       /* wheel-rail normal force of the left (gear-side) wheel */
  double wheel_right;      /* ... of the right wheel */
  double total_weight;     /* weight of the whole motor car (check: 4 (wheel_left + wheel_right)) */
} vtg__vehicle_static_loads;

/* Static equilibrium of the motor car on level track (docs/vehicle.md §2.5): car body on four air
 * springs; gearbox housing and pinion hung between the link and the axle (moments about the axle);
 * each bogie frame a rigid body on four equal primary springs (F_i = W/4 + M_x y_i / sum y^2, the
 * fore-aft loads being symmetric); each wheelset in vertical and roll balance on its two contacts.
 * Gravity is core.gravity. Returns VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY, VTG_E_RANGE
 * (non-physical input, e.g. the link at the axle centre or a negative mass; the message names it). */
int vtg__vehicle_statics(vtg_context *ctx, const vtg_params *p, const vtg__vehicle_static_inputs *in,
                         vtg__vehicle_static_loads *out);

struct vtg_system_builder;

/* First DOF index of every body the car registered, and its rest geometry. */
typedef struct vtg__vehicle_car {
  size_t carbody, bogie[2], motor[4], gearbox[4], wheelset[4];
  double wheelset_x[4];          /* rest x of the wheelset centres (car body CG at x = 0), m */
  double toward_centre[4];       /* +1 when the bogie centre (and the drive) lies at +x of the axle, else -1 */
  double gearbox_cg_x;           /* distance of the gearbox body CG from its axle towards the bogie centre, m */
  double box_point[4][3];        /* the left primary spring seat over axle j's box on its bogie frame, from the frame CG */
  double hanger_point[4][3];     /* the hanger (suspension link) of gearbox j, from the gearbox body CG */
  const struct vtg_wheelset *flex; /* the flexible wheelset model (borrowed from the inputs), NULL: rigid */
  size_t ws_n;                   /* coordinates per wheelset: 6, or 6 + N (modal block wheelset<j>.flex follows) */
  vtg__vehicle_static_loads statics; /* the preloads used */
} vtg__vehicle_car;

/* Add the motor car's rigid bodies and its suspension to a builder (src/vehicle/assembly.c,
 * docs/vehicle.md §5): car body, bogie1-2, wheelset1-4 (rigid, 6 DOF; pitch = spin perturbation),
 * motor1-4 and gearbox1-4 (X, Y, Z, pitch; the pinion mass is lumped into the gearbox unless
 * separate_pinion, when vtg__vehicle_add_transmission adds the pinion body), every
 * suspension element with its static preload. Wheelset 1 leads (x = l_c + l_t). The wheels are not
 * supported: the caller adds the wheel-rail interface (its static loads are car->statics.wheel_*).
 * Returns VTG_OK or the first failing builder/registry status (message names the key or element). */
int vtg__vehicle_add_car(vtg_context *ctx, const vtg_params *p, struct vtg_system_builder *b,
                         const vtg__vehicle_static_inputs *in, double wheel_radius, const double wheelset_inertia[3],
                         int separate_pinion, vtg__vehicle_car *car);

/* A marker on a rigid wheelset (first DOF ws_first, six coordinates) at (rx, ry, rz) from its CG that
 * follows its translations, roll and yaw but not its spin (axle boxes, contact points, bearings). */
int vtg__vehicle_axle_marker(struct vtg_system_builder *b, size_t ws_first, const char *name, double rx, double ry,
                             double rz);

/* A point of a rigid body for the run's point channels (src/vehicle/run_points.c): the channels of the body's
 * coordinate accelerations and the rows of a_P = a_G + alpha x r (small rotations, no centripetal term). */
struct vtg_system;
typedef struct vtg__vehicle_point {
  size_t n;       /* coordinates of the body (x, y, z, phi, beta, psi present) */
  size_t ch[6];   /* channel <body>.<coordinate>.acc of each */
  double g[6][3]; /* d a_P / d (coordinate acceleration) */
} vtg__vehicle_point;
/* Bind the point r (m, body frame, from the CG) of `body`, whose coordinates start at DOF first_dof. Returns VTG_OK,
 * VTG_E_STATE (no coordinate of that body there), VTG_E_UNKNOWN_KEY (a channel is missing). */
int vtg__vehicle_point_bind(vtg_context *ctx, const struct vtg_system *sys, size_t first_dof, const char *body,
                            const double r[3], vtg__vehicle_point *pt);
/* a (m/s^2, x y z) from acc, the sampled values of pt->ch. */
void vtg__vehicle_point_acc(const vtg__vehicle_point *pt, const double *acc, double a[3]);

/* The flexible wheelset in the car (src/vehicle/flex_wheelset.c, docs/vehicle.md §5.2); its contact points are
 * the wheel-rail coupling's (src/contact/coupling_flex.c). */
struct vtg_wheelset;
/* Rigid-body part of the wheelset DOFs, elastic modes and spin terms: the body, the modal block and the
 * markers are added by vtg__vehicle_add_car; this adds the spin-dependent forces of eq. 16 (gyroscopic,
 * centrifugal) with Omega = omega0 + beta', one callback per wheelset, channels wheelset<j>.axle_twist. */
typedef struct vtg__vehicle_flex_rotors vtg__vehicle_flex_rotors;
int vtg__vehicle_add_flex_rotors(vtg_context *ctx, struct vtg_system_builder *b, const vtg__vehicle_car *car,
                                 double omega0, vtg__vehicle_flex_rotors **out);
void vtg__vehicle_flex_rotors_destroy(vtg__vehicle_flex_rotors *r);
/* A wheelset marker at (rx, ry, rz) from the CG (body frame) following the rigid motion (not the spin) and
 * the elastic modes of interface point `point` (VTG_WHEELSET_*), linearised about that point. */
int vtg__vehicle_flex_marker(struct vtg_system_builder *b, const vtg__vehicle_car *car, int j, int point,
                             const char *name, double rx, double ry, double rz);

/* The car's four wheelsets on the track through the public wheel-rail coupling (include/vtgear/coupling.h):
 * wheelset<j> as element and channels wheel_rail<j>.<left|right>.<fx|fy|fz|normal> (N, forces on the wheelset),
 * static wheel loads car->statics.wheel_*, on the slab track "track" (track.* keys, its irregularity) when slab,
 * else on the rigid ideal track. The coupling must outlive the system; bind it after the build. */
struct vtg_wheel_rail_coupling;
int vtg__vehicle_add_coupling(vtg_context *ctx, const vtg_params *p, struct vtg_system_builder *b,
                              const vtg__vehicle_car *car, int slab, double speed, double wheel_radius, double cgy,
                              struct vtg_wheel_rail_coupling **out);

/* The traction transmission of the four axles (src/vehicle/transmission.c). */
struct vtg_gear_mesh;
typedef struct vtg__vehicle_drive {
  struct vtg_gear_mesh *mesh; /* mesh element of this axle's drive (owned by its component in the system) */
  double omega_p, omega_g;    /* nominal pinion and gear speeds (rad/s) */
  size_t dof_rotor, dof_pinion_y, dof_pinion_z, dof_pinion_rot, dof_pinion_phi;
} vtg__vehicle_drive;

typedef struct vtg__vehicle_transmission {
  vtg__vehicle_drive drive[4];
  double motor_torque;       /* T_m of the characteristic at the running speed (N m) */
  double axle_force;         /* T_m i / r: tractive force per axle through the lossless mesh (N) */
  double mesh_force;         /* T_m / r_b1: static mesh force (N) */
  double pinion_mass, pinion_inertia, base_radius_pinion, mesh_stiffness_mean, ratio;
} vtg__vehicle_transmission;

/* Add the drive of every axle to a car built with separate_pinion = 1 through the gear subsystem's public
 * vtg_gear_transmission_add_drive (prefix drive<j>: DOFs drive<j>.rotor.rot, drive<j>.pinion.y/.z/.rot/.phi,
 * rotations as perturbations of the nominal spin, positive about -y; channels drive<j>.mesh.dmf_N, .dte_m,
 * .contact, .roll_moment_N_m, ...), for constant-speed running at @p speed with the motor torque of the
 * traction characteristic (traction.*) at that speed and the equal resistance at each wheelset. The meshes
 * belong to the system's components. */
int vtg__vehicle_add_transmission(vtg_context *ctx, const vtg_params *p, struct vtg_system_builder *b,
                                  const vtg__vehicle_car *car, const vtg__vehicle_static_inputs *in, double speed,
                                  double wheel_radius, int constant_speed, vtg__vehicle_transmission **out);
void vtg__vehicle_transmission_destroy(vtg__vehicle_transmission *tr);
/* The meshes are solver components that record every accepted step: losses of contact
 * and entries into back-flank contact of axle j (0..3) since the build or the last reset. */
void vtg__vehicle_transmission_reset_counters(vtg__vehicle_transmission *tr);
int vtg__vehicle_transmission_counters(const vtg__vehicle_transmission *tr, int j, size_t *separations,
                                       size_t *back_contacts);
/* Put the static mesh deflection into the pinion rotations of the start state q (n DOFs). */
int vtg__vehicle_transmission_start(const vtg__vehicle_transmission *tr, double *q, size_t n);

/* The acceleration run (src/vehicle/acceleration.c). */
struct vtg_traction;
typedef struct vtg__vehicle_acceleration {
  struct vtg_traction *traction;   /* owned: T_m(V), R(V) */
  double speed0, r0, ratio;         /* reference speed (the frame moves at it), rolling radius, gear ratio */
  double m_effective, m_train;      /* m (1 + rho) of the share; the train.x DOF's mass (kg) */
  double acc0;                      /* acceleration of the share at speed0 (m/s^2), for the coupler preload */
  size_t dof_train, tq_dofs[9];
} vtg__vehicle_acceleration;

/* Add train.x, the coupler and the speed-dependent motor torques and resistance to a car whose transmission
 * was added with constant_speed = 0. The object must outlive the system. */
int vtg__vehicle_add_acceleration(vtg_context *ctx, const vtg_params *p, struct vtg_system_builder *b,
                                  const vtg__vehicle_car *car, const vtg__vehicle_transmission *tr, double speed0,
                                  double wheel_radius, double wheelset_iyy, vtg__vehicle_acceleration **out);
void vtg__vehicle_acceleration_destroy(vtg__vehicle_acceleration *a);

/* The system a run integrates (run.c): for white-box benchmarks (bench/vehicle/bench_components). */
struct vtg_vehicle_run;
struct vtg_system *vtg__vehicle_run_system(struct vtg_vehicle_run *r);

#endif
