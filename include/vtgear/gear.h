/**
 * @file gear.h
 * @brief Gear transmission: pair geometry (ISO 21771), time-varying mesh stiffness (potential-energy
 *        method, sliced helical pair), the mesh force element (backlash, eccentricity, damping) and
 *        the motor-coupling-pinion-gear test rig.
 *
 * Three handles, each usable on its own:
 * - ::vtg_gear_pair: geometry and the mesh stiffness over one mesh cycle, built from the `gear.*`
 *   keys of a parameter set (defaults: the pair of Wang et al., Table 1).
 * - ::vtg_gear_mesh: state in, forces out. Dynamic transmission error along the line of action from
 *   the pinion, wheel and gearbox-housing coordinates (Wang et al., eqs. 1-2), eccentricities and
 *   static transmission error, backlash dead zone, damping acting only in contact; the eccentric
 *   inertia forces of eq. 3.
 * - ::vtg_gear_rig: motor rotor -> flexible coupling -> pinion on bearings -> gear wheel and
 *   wheelset inertia with a resisting torque, integrated at a steady operating point.
 * - vtg_gear_transmission_add(): the same chain as components of a coupled ::vtg_system.
 *
 * Frames and signs follow docs/conventions.md: the wheel turns about +y with the axle, the pinion
 * about -y; positive angles of both advance the mesh. The line of action is vertical (z), as in
 * eq. 2 of the paper. The dynamic mesh force (DMF) is the force along the transverse line of
 * action: >= 0 on the drive flanks, < 0 on the back flanks, 0 inside the backlash.
 *
 * Objects made from one context are used by one thread at a time.
 */
#ifndef VTGEAR_GEAR_H
#define VTGEAR_GEAR_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/params.h"
#include "vtgear/system.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------------ */
/** @name Gear pair: geometry and mesh stiffness */
/** @{ */

/** Geometry and tabulated mesh stiffness of one gear pair. @since 0.1 */
typedef struct vtg_gear_pair vtg_gear_pair;

/**
 * Build the pair from the `gear.*` keys of @p params: geometry (ISO 21771), then the mesh
 * stiffness over one mesh cycle by the model `gear.mesh_stiffness_model`
 * (potential-energy | constant | fourier | table), tabulated at `gear.mesh_stiffness.samples` points.
 * @param ctx    context receiving errors
 * @param params parameter set (read, not kept)
 * @param[out] out the new pair; NULL on failure
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL), VTG_E_RANGE (inconsistent geometry: no contact,
 *         interference, pointed teeth, profile shifts that do not fit the centre distance),
 *         VTG_E_NUMERIC (helix angle not found), VTG_E_IO / VTG_E_PARSE (stiffness table file),
 *         VTG_E_NOMEM.
 * @since 0.1
 */
VTG_API int vtg_gear_pair_create(vtg_context *ctx, const vtg_params *params, vtg_gear_pair **out);

/** Destroy a pair (NULL accepted). @since 0.1 */
VTG_API void vtg_gear_pair_destroy(vtg_gear_pair *pair);

/**
 * Read one derived quantity by name (SI units: m, rad, ratio, N/m, Hz per rad/s of pinion speed).
 * Names: `helix_angle`, `base_helix_angle`, `transverse_module`, `transverse_pressure_angle`,
 * `working_pressure_angle`, `reference_radius_pinion|wheel`, `base_radius_pinion|wheel`,
 * `tip_radius_pinion|wheel`, `root_radius_pinion|wheel`, `transverse_base_pitch`,
 * `length_of_contact`, `contact_ratio_transverse`, `contact_ratio_overlap`, `contact_ratio_total`,
 * `ratio` (z_wheel / z_pinion), `mesh_stiffness_mean`, `mesh_stiffness_min`, `mesh_stiffness_max`
 * (N/m, along the transverse line of action), `mesh_stiffness_iso6336` (ISO 6336-1 method B,
 * c_gamma_alpha * b, N/m), `single_stiffness_iso6336` (c' * b, N/m), `mass_pinion|wheel` (kg),
 * `inertia_pinion|wheel` (kg m^2), `equivalent_mass` (I1 I2 / (I1 rb2^2 + I2 rb1^2), kg),
 * `mesh_damping` (N s/m, 2 zeta sqrt(k_mean m_e)), `backlash` (m), `teeth_pinion|wheel`.
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL), VTG_E_UNKNOWN_KEY (unknown name).
 * @since 0.1
 */
VTG_API int vtg_gear_pair_get(const vtg_gear_pair *pair, const char *name, double *value);

/**
 * Mesh frequency for a pinion speed: f_m = z_pinion * omega_pinion / (2 pi).
 * @param omega_pinion pinion angular speed, rad/s
 * @param[out] f_mesh mesh frequency, Hz
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_pair_mesh_frequency(const vtg_gear_pair *pair, double omega_pinion, double *f_mesh);

/**
 * Mesh stiffness at a pinion rotation angle (periodic with one mesh cycle, 2 pi / z_pinion),
 * interpolated in the table made at create time (no allocation).
 * @param pinion_angle pinion rotation, rad (any value; reduced to one mesh cycle)
 * @param[out] k mesh stiffness along the transverse line of action, N/m
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_pair_mesh_stiffness(const vtg_gear_pair *pair, double pinion_angle, double *k);

/**
 * The stiffness table over one mesh cycle: angle[i] = i * (2 pi / z_pinion) / n, k[i] in N/m.
 * @param angle caller buffer of @p size entries (may be NULL when size is 0)
 * @param k caller buffer of @p size entries (may be NULL when size is 0)
 * @param[out] needed number of table entries (may be NULL)
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (size smaller than needed; *needed set).
 * @since 0.1
 */
VTG_API int vtg_gear_pair_stiffness_table(const vtg_gear_pair *pair, double angle[], double k[], size_t size,
                                          size_t *needed);

/**
 * Geometric contact at a pinion angle (rigid kinematics): the number of tooth pairs in contact in
 * the transverse section at the face-width centre, and the total length of the contact lines.
 * @param[out] pairs pairs in contact at mid face width (may be NULL)
 * @param[out] contact_length total contact-line length over the face width, m (may be NULL)
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_pair_contact(const vtg_gear_pair *pair, double pinion_angle, size_t *pairs,
                                  double *contact_length);

/**
 * Single-tooth-pair stiffness per unit face width of a spur slice at a point of the path of
 * contact, by the potential-energy method, and its parts (compliances, m/N for a 1 m slice).
 * @param s position along the active line of action from its start (pinion root side), m, 0..g_alpha
 * @param[out] k_pair pair stiffness per unit face width, N/m per m
 * @param[out] parts 9 compliances per unit width (may be NULL): Hertz, pinion bending, shear,
 *        axial, fillet-foundation, wheel bending, shear, axial, fillet-foundation
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_RANGE (s outside the path of contact).
 * @since 0.1
 */
VTG_API int vtg_gear_pair_tooth_pair_stiffness(const vtg_gear_pair *pair, double s, double *k_pair, double parts[9]);
/** @} */

/* ------------------------------------------------------------------------------------------ */
/** @name Mesh force element */
/** @{ */

/** Mesh force element of one gear pair (owns a copy of the pair). @since 0.1 */
typedef struct vtg_gear_mesh vtg_gear_mesh;

/** @name Coordinates of the mesh element (indices into q[] and qdot[]) @since 0.1 */
/** @{ */
#define VTG_GEAR_Q_PINION_Y 0     /**< pinion lateral displacement relative to the housing, m */
#define VTG_GEAR_Q_PINION_Z 1     /**< pinion vertical displacement relative to the housing, m */
#define VTG_GEAR_Q_PINION_ROT 2   /**< pinion total rotation angle, rad, positive about -y */
#define VTG_GEAR_Q_WHEEL_Y 3      /**< gear wheel lateral displacement, m (track frame) */
#define VTG_GEAR_Q_WHEEL_Z 4      /**< gear wheel vertical displacement, m (track frame) */
#define VTG_GEAR_Q_WHEEL_ROT 5    /**< gear wheel total rotation angle, rad, positive about +y */
#define VTG_GEAR_Q_HOUSING_Z 6    /**< gearbox housing vertical displacement, m */
#define VTG_GEAR_Q_HOUSING_PITCH 7/**< gearbox housing pitch, rad, about +y */
#define VTG_GEAR_NQ 8             /**< number of coordinates */
/** @} */

/** @name Outputs of vtg_gear_mesh_evaluate (indices into out[]) @since 0.1 */
/** @{ */
#define VTG_GEAR_OUT_DMF 0        /**< dynamic mesh force along the transverse line of action, N */
#define VTG_GEAR_OUT_DTE 1        /**< dynamic transmission error along the line of action, m */
#define VTG_GEAR_OUT_STIFFNESS 2  /**< mesh stiffness at this pinion angle, N/m */
#define VTG_GEAR_OUT_CONTACT 3    /**< 1 drive flanks, 0 separated (inside backlash), -1 back flanks */
#define VTG_GEAR_OUT_AXIAL 4      /**< axial (y) force on the pinion, N */
#define VTG_GEAR_OUT_DTE_RATE 5   /**< rate of the transmission error, m/s */
#define VTG_GEAR_NOUT 6           /**< number of outputs */
/** @} */

/**
 * Build the mesh element from the `gear.*` keys (geometry, stiffness model, backlash, damping
 * ratio, eccentricities and phases, static transmission error, housing offset).
 * @return as vtg_gear_pair_create.
 * @since 0.1
 */
VTG_API int vtg_gear_mesh_create(vtg_context *ctx, const vtg_params *params, vtg_gear_mesh **out);

/** Destroy (NULL accepted). @since 0.1 */
VTG_API void vtg_gear_mesh_destroy(vtg_gear_mesh *mesh);

/** The pair the element uses (owned by the element, valid while it lives). @since 0.1 */
VTG_API const vtg_gear_pair *vtg_gear_mesh_pair(const vtg_gear_mesh *mesh);

/**
 * Mesh forces for a state (pure: does not change the element; allocates nothing).
 * DTE (m) = r_b1 theta_p - r_b2 theta_g - s (z_p,abs + e_p sin(theta_p + phi_p) - z_g
 *           - e_g sin(theta_g + phi_g)) + tan(beta_b) h (y_p - y_g) - e_ste(theta_p),
 * with z_p,abs = z_p + z_housing - l_p s beta_housing, s = +1 when the pinion is ahead of the
 * wheel (gear.pinion_position) and h = +1 for a right-hand pinion. The DMF is k(theta_p) times the
 * deflection beyond the dead zone [-backlash, 0] plus c times the DTE rate, in contact only, and
 * never pulls (clamped at 0).
 * @param q  VTG_GEAR_NQ coordinates (VTG_GEAR_Q_*)
 * @param qd their rates
 * @param[out] gen_force VTG_GEAR_NQ generalized forces on those coordinates (N, N m), may be NULL
 * @param[out] out VTG_GEAR_NOUT outputs (VTG_GEAR_OUT_*), may be NULL
 * @return VTG_OK, VTG_E_INVALID_ARG (mesh, q or qd NULL), VTG_E_NONFINITE (a NaN/Inf input; the
 *         message names the coordinate).
 * @since 0.1
 */
VTG_API int vtg_gear_mesh_evaluate(const vtg_gear_mesh *mesh, const double q[], const double qd[],
                                   double gen_force[], double out[]);

/**
 * Record an accepted state: updates the contact state and counts separations (a change from
 * contact on either flank to no contact). Call once per accepted time step.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_mesh_accept(vtg_gear_mesh *mesh, const double q[], const double qd[]);

/**
 * Counters since creation or the last reset.
 * @param[out] separations losses of contact (may be NULL)
 * @param[out] back_contacts entries into back-flank contact (may be NULL)
 * @return VTG_OK, VTG_E_INVALID_ARG.
 * @since 0.1
 */
VTG_API int vtg_gear_mesh_counters(const vtg_gear_mesh *mesh, size_t *separations, size_t *back_contacts);

/** Reset the counters and the recorded contact state (to drive-flank contact). @since 0.1 */
VTG_API int vtg_gear_mesh_reset(vtg_gear_mesh *mesh);

/**
 * Eccentric inertia forces (Wang et al., eq. 3, derived from the centre-of-mass motion
 * z_c = e sin(theta + phi)): W = m e (theta_dot^2 sin(theta + phi) - theta_ddot cos(theta + phi)),
 * the vertical force that the rotating eccentric mass of the pinion (w[0]) and the gear wheel
 * (w[1]) exerts on its own centre, N, +z. Uses the masses and eccentricities of the element.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_mesh_eccentric_inertia(const vtg_gear_mesh *mesh, double theta_p, double omega_p,
                                            double alpha_p, double theta_g, double omega_g, double alpha_g,
                                            double w[2]);
/** @} */

/* ------------------------------------------------------------------------------------------ */
/** @name Gear rig: motor -> coupling -> gear pair -> wheelset inertia */
/** @{ */

/** Stand-alone transmission rig at a steady operating point. @since 0.1 */
typedef struct vtg_gear_rig vtg_gear_rig;

/**
 * Motor torque callback: torque on the rotor (N m, driving positive) at time @p t (s) and rotor
 * speed @p omega (rad/s). Must not fail; return a finite value.
 * @since 0.1
 */
typedef double (*vtg_gear_torque_fn)(void *user, double t, double omega);

/**
 * Build the rig from the `gear.*` keys: the pair and mesh, motor rotor inertia, coupling,
 * pinion bearings, the wheelset (`wheelset.inertia_yy` plus the gear wheel's inertia), the train
 * speed `gear.rig.speed` (m/s on wheels of radius `wheelset.wheel.radius`) and the motor torque:
 * `gear.rig.motor_torque` when > 0, else the vehicle's traction characteristic
 * (vtg_traction_motor_torque, `traction.*` keys, include/vtgear/vehicle.h). The resisting torque on
 * the wheelset balances it at the operating speed (lossless mesh: T_m z2/z1) with the slope
 * `gear.rig.load_damping`. The state starts at the static equilibrium.
 * @return as vtg_gear_mesh_create and vtg_traction_create, plus VTG_E_UNSTABLE (time step above the
 *         RK4 stability limit) and VTG_E_RANGE (duration shorter than one sample).
 * @since 0.1
 */
VTG_API int vtg_gear_rig_create(vtg_context *ctx, const vtg_params *params, vtg_gear_rig **out);

/** Destroy (NULL accepted). @since 0.1 */
VTG_API void vtg_gear_rig_destroy(vtg_gear_rig *rig);

/**
 * Replace the motor torque by a table against rotor speed (copied; linear interpolation, held
 * constant outside). The resisting torque keeps balancing the torque at the operating speed.
 * @param omega rotor speeds, rad/s, strictly increasing; @param torque N m; @param n >= 2
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (n < 2), VTG_E_NONFINITE, VTG_E_RANGE (not increasing),
 *         VTG_E_NOMEM, VTG_E_STATE (after the run started).
 * @since 0.1
 */
VTG_API int vtg_gear_rig_set_motor_torque_table(vtg_gear_rig *rig, const double omega[], const double torque[],
                                                size_t n);

/**
 * Replace the motor torque by a callback (NULL restores the default torque).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_STATE (after the run started).
 * @since 0.1
 */
VTG_API int vtg_gear_rig_set_motor_torque_callback(vtg_gear_rig *rig, vtg_gear_torque_fn fn, void *user);

/** @name Rig output channels (columns of vtg_gear_rig_run output) @since 0.1 */
/** @{ */
#define VTG_GEAR_RIG_TIME 0           /**< time_s */
#define VTG_GEAR_RIG_DMF 1            /**< dmf_N */
#define VTG_GEAR_RIG_DTE 2            /**< dte_m */
#define VTG_GEAR_RIG_STIFFNESS 3      /**< mesh_stiffness_N_per_m */
#define VTG_GEAR_RIG_CONTACT 4        /**< contact_state (1, 0, -1) */
#define VTG_GEAR_RIG_MOTOR_ACC 5      /**< motor_ang_acc_rad_s2 */
#define VTG_GEAR_RIG_PINION_ACC 6     /**< pinion_ang_acc_rad_s2 (about -y) */
#define VTG_GEAR_RIG_GEAR_ACC 7       /**< gear_ang_acc_rad_s2 (about +y) */
#define VTG_GEAR_RIG_PINION_SPEED 8   /**< pinion_speed_rad_s */
#define VTG_GEAR_RIG_GEAR_SPEED 9     /**< gear_speed_rad_s */
#define VTG_GEAR_RIG_PINION_Y 10      /**< pinion_y_m */
#define VTG_GEAR_RIG_PINION_Z 11      /**< pinion_z_m */
#define VTG_GEAR_RIG_PINION_ACC_Y 12  /**< pinion_acc_y_m_s2 */
#define VTG_GEAR_RIG_PINION_ACC_Z 13  /**< pinion_acc_z_m_s2 */
#define VTG_GEAR_RIG_COUPLING_TORQUE 14 /**< coupling_torque_N_m */
#define VTG_GEAR_RIG_NCHAN 15         /**< number of channels */
/** @} */

/** Name of rig channel @p i (the CSV column header), NULL when out of range. @since 0.1 */
VTG_API const char *vtg_gear_rig_channel_name(size_t i);
/** SI unit of rig channel @p i ("s", "N", "m", "N/m", "rad/s^2", ...; "1" for contact_state), NULL when out of
 * range. @since 0.1 */
VTG_API const char *vtg_gear_rig_channel_unit(size_t i);

/**
 * Number of output rows a run will produce: samples at `gear.rig.sample_rate` from the settling
 * time `gear.rig.settle` to `gear.rig.settle + gear.rig.duration`.
 * @return VTG_OK, VTG_E_INVALID_ARG.
 * @since 0.1
 */
VTG_API int vtg_gear_rig_rows(const vtg_gear_rig *rig, size_t *rows);

/**
 * Integrate the rig (classical 4th-order Runge-Kutta, fixed step `gear.rig.time_step`) from the
 * equilibrium start through the settling time, and fill @p data row by row (rows x
 * VTG_GEAR_RIG_NCHAN, row-major). The run allocates nothing. A rig runs once; create another to rerun.
 * @param data caller buffer of @p size doubles; @param size >= rows * VTG_GEAR_RIG_NCHAN
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (buffer too small), VTG_E_STATE (already run),
 *         VTG_E_NONFINITE (state became NaN/Inf: the message names the time and DOF).
 * @since 0.1
 */
VTG_API int vtg_gear_rig_run(vtg_gear_rig *rig, double data[], size_t size);

/**
 * Scalar results of the rig by name: `motor_torque` (N m), `wheel_torque` (N m), `pinion_speed`,
 * `gear_speed` (rad/s), `pinion_rotation_frequency`, `gear_rotation_frequency`, `mesh_frequency`
 * (Hz), `static_mesh_force` (N), and after a run `separations`, `back_contacts` (counts over the
 * recorded window).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY.
 * @since 0.1
 */
VTG_API int vtg_gear_rig_get(const vtg_gear_rig *rig, const char *name, double *value);

/** The mesh element of the rig (owned by the rig). @since 0.1 */
VTG_API const vtg_gear_mesh *vtg_gear_rig_mesh(const vtg_gear_rig *rig);
/** @} */

/* ------------------------------------------------------------------------------------------ */
/** @name Transmission chain as components of a coupled system (include/vtgear/system.h)
 *
 * vtg_gear_transmission_add_drive() (and its two short forms vtg_gear_transmission_add() and
 * vtg_gear_transmission_add_mapped()) registers, under a name prefix `P`, in this order:
 * - DOF `P.rotor.rot`: motor rotor spin, rad, positive about -y like the pinion (inertia
 *   `gear.motor.rotor_inertia`);
 * - the pinion's coordinates of the paper's Table 2: DOFs `P.pinion.y`, `P.pinion.z` (m, mass of
 *   `gear.pinion.*`), `P.pinion.rot` (rotation about -y) and `P.pinion.phi` (roll, the pinion as a disc
 *   of its reference radius and the face width about a diameter); marker `P.pinion.centre`; with
 *   vtg_gear_drive_spec::gravity the pinion's weight as a load on `P.pinion.z`;
 * - torsion `P.pinion.roll_bearings` on the pinion roll (bearing pair `gear.pinion.bearing_span`
 *   apart, k_b s^2/4; the housing has no roll DOF, so the roll is held against the ground);
 * - spring-damper `P.pinion.bearings` between the pinion centre and the caller's pinion-seat marker
 *   on the gearbox housing (`gear.pinion.bearing_*`, lateral and vertical; the pinion has no X DOF),
 *   preloaded with the pinion's weight when gravity is given;
 * - spring `P.coupling.misalignment` between the pinion centre and the caller's motor shaft-end
 *   marker (`gear.coupling.misalignment_stiffness`, lateral and vertical) and torsion `P.coupling`
 *   between rotor and pinion (`gear.coupling.torsional_*`, preload vtg_gear_drive_spec::coupling_preload);
 * - component `P.mesh` (kind "gear_mesh", the one mesh component of the library): the mesh force of
 *   vtg_gear_mesh_evaluate() between the pinion and the gear wheel carried by the axle (the caller's
 *   gear-seat rows over wheelset DOFs), the centripetal part of the eccentric inertia forces of eq. 3
 *   on the pinion and wheel z, and the roll moment of the load distribution across the face width;
 *   channels `P.mesh.dmf_N`, `P.mesh.dte_m`, `P.mesh.stiffness_N_per_m`, `P.mesh.contact`,
 *   `P.mesh.axial_force_N`, `P.mesh.roll_moment_N_m`;
 * - optionally component `P.motor` (kind "motor_torque"): the motor torque on the rotor and its
 *   reaction on the motor body pitch (caller's DOF, optional); channel `P.motor.torque_N_m`.
 *
 * The pinion coordinates are absolute (track frame) for a fixed housing; with housing DOFs
 * (vtg_gear_drive_spec::housing_dofs) they are relative to the housing, and the mesh sees the housing
 * motion (eq. 2: Z_p + Z_gh, the pitch through the pinion offset). The gear wheel's mass and inertia
 * (`vtg_gear_pair_get`: mass_wheel, inertia_wheel) belong to the wheelset and must be included in it by
 * the caller. The mesh counts its losses of contact once per accepted step (vtg_gear_transmission_counters);
 * it evaluates the mesh once per step (the commit reuses the evaluation at the accepted state).
 */
/** @{ */

/**
 * Add the transmission chain to a builder (see the file description for what is registered).
 * @param b builder; @param params parameter set (gear.* keys; read, not kept)
 * @param prefix name prefix of every DOF, body, marker, element and channel (e.g. "drive1")
 * @param motor_shaft_marker marker on the motor body at the coupling's motor end (NULL: ground)
 * @param motor_pitch_dof DOF receiving the reaction of the motor torque (motor body pitch), or NULL
 * @param pinion_seat_marker marker on the gearbox housing at the pinion centre (NULL: ground)
 * @param wheel_rot_dof axle spin DOF carrying the gear wheel (rad, positive about +y); required
 * @param wheel_y_dof, wheel_z_dof gear-seat lateral and vertical DOFs of the axle, or NULL (held 0)
 * @param motor_torque constant motor torque, N m (drive positive); see vtg_gear_transmission_set_torque*
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL b, params, prefix or wheel_rot_dof), VTG_E_UNKNOWN_KEY (a
 *         marker or DOF name not registered), VTG_E_NONFINITE (torque), the codes of
 *         vtg_gear_mesh_create and of the builder (duplicate names, VTG_E_STATE after build).
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_add(vtg_system_builder *b, const vtg_params *params, const char *prefix,
                                      const char *motor_shaft_marker, const char *motor_pitch_dof,
                                      const char *pinion_seat_marker, const char *wheel_rot_dof,
                                      const char *wheel_y_dof, const char *wheel_z_dof, double motor_torque);

/**
 * As vtg_gear_transmission_add() (a fixed housing, absolute angles, the P.motor component), with the
 * gear-wheel side of the mesh given as linear maps of system DOFs, for a flexible wheelset (rows from vtg_wheelset_point_row() at VTG_WHEELSET_GEAR:
 * component 1 (y), 2 (z) and 4 (rotation about y) over the wheelset's rigid and modal coordinates):
 * wheel_y = sum_j wheel_map[0 n + j] q[wheel_dofs[j]], wheel_z = row 1, wheel rotation = row 2. The
 * mesh forces reach the DOFs by virtual work (the transposed map).
 * @param n_wheel_dofs number of DOFs (>= 1); @param wheel_dofs their indices (copied)
 * @param wheel_map 3 x n_wheel_dofs, row-major (copied)
 * @return as vtg_gear_transmission_add, plus VTG_E_DIM (n_wheel_dofs 0, unregistered DOF index) and
 *         VTG_E_NONFINITE (map entry).
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_add_mapped(vtg_system_builder *b, const vtg_params *params, const char *prefix,
                                             const char *motor_shaft_marker, const char *motor_pitch_dof,
                                             const char *pinion_seat_marker, size_t n_wheel_dofs,
                                             const size_t wheel_dofs[], const double wheel_map[], double motor_torque);

/** "No DOF" in vtg_gear_drive_spec. @since 0.1 */
#define VTG_GEAR_NO_DOF ((size_t)-1)

/**
 * One drive for vtg_gear_transmission_add_drive(): which DOFs and markers of the caller's system the
 * transmission couples, and how it starts. Zero-initialise, then set what applies (index fields that do
 * not apply must be VTG_GEAR_NO_DOF). @since 0.1
 */
typedef struct vtg_gear_drive_spec {
  const char *prefix;             /**< name prefix `P` of everything registered (required, 1..200 characters) */
  const char *motor_shaft_marker; /**< marker at the coupling's motor end (NULL: ground) */
  const char *pinion_seat_marker; /**< marker on the gearbox housing at the pinion centre (NULL: ground) */
  size_t motor_pitch_dof;         /**< motor body pitch: reaction of the `P.motor` torque, or VTG_GEAR_NO_DOF */
  size_t housing_dofs[3];         /**< housing y, z, pitch (rad) DOFs, or all VTG_GEAR_NO_DOF for a fixed housing */
  double pinion_offset;           /**< signed x of the pinion centre from the housing CG (m): pitch lever s l_p */
  size_t n_wheel_dofs;            /**< wheelset DOFs the gear seat follows (>= 1) */
  const size_t *wheel_dofs;       /**< their indices (copied) */
  const double *wheel_map;        /**< 4 x n_wheel_dofs row-major (copied): gear-seat y, z, rotation about +y
                                       and roll about +x as linear maps of those DOFs (vtg_wheelset_point_row
                                       components 1, 2, 4, 3 for a flexible wheelset) */
  double pinion_speed;            /**< nominal pinion speed (rad/s): rotations are perturbations of the spin
                                       pinion_speed t (0: absolute angles) */
  double wheel_speed;             /**< nominal gear speed (rad/s), likewise for the gear seat rotation */
  double gravity;                 /**< m/s^2: the pinion's weight as a load carried by preloaded bearings (0: none) */
  double coupling_preload;        /**< preload moment of `P.coupling` on the rotor (N m; -T for a start untwisted
                                       at motor torque T) */
  int motor;                      /**< 1: add the `P.motor` component with motor_torque; 0: the caller applies it */
  double motor_torque;            /**< N m, drive positive (used when motor = 1) */
  int caller_hints;               /**< 1: the caller declares the mesh's stiffness hints; 0: k_max h h^T along the
                                       DTE gradient h (and the roll's k_max b^2/12) are added */
  vtg_gear_mesh **mesh;           /**< out (may be NULL): the mesh element, owned by the component (valid while
                                       the builder or the system built from it lives) */
} vtg_gear_drive_spec;

/**
 * Add one transmission chain described by @p spec (see the group description for what is registered).
 * @param params parameter set of the mesh and chain (gear.* keys; read, not kept)
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL b, params, spec, prefix, wheel_dofs or wheel_map), VTG_E_DIM
 *         (n_wheel_dofs 0, unregistered DOF index), VTG_E_NONFINITE (map entry, speeds, torque, offset),
 *         VTG_E_UNKNOWN_KEY (marker not registered), the codes of vtg_gear_mesh_create and of the builder.
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_add_drive(vtg_system_builder *b, const vtg_params *params,
                                            const vtg_gear_drive_spec *spec);

/**
 * Set a constant motor torque of a built system's transmission @p prefix (N m).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY (no transmission of that prefix), VTG_E_NONFINITE.
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_set_torque(vtg_system *sys, const char *prefix, double torque);

/**
 * Motor torque against rotor speed (copied; linear, held outside): omega rad/s strictly increasing,
 * torque N m, n >= 2. The table's memory is allocated here, never in a step.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY, VTG_E_DIM (n < 2), VTG_E_RANGE (not increasing),
 *         VTG_E_NONFINITE, VTG_E_NOMEM.
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_set_torque_table(vtg_system *sys, const char *prefix, const double omega[],
                                                   const double torque[], size_t n);

/**
 * Motor torque from a callback (C/C++ users; NULL restores the constant torque).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY.
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_set_torque_callback(vtg_system *sys, const char *prefix, vtg_gear_torque_fn fn,
                                                      void *user);

/**
 * Contact counters of the transmission's mesh since build (counted once per accepted step).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY.
 * @since 0.1
 */
VTG_API int vtg_gear_transmission_counters(const vtg_system *sys, const char *prefix, size_t *separations,
                                           size_t *back_contacts);
/** @} */

#ifdef __cplusplus
}
#endif

#endif /* VTGEAR_GEAR_H */
