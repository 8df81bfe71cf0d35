/**
 * @file traction.h
 * @brief The traction characteristic of a motor car: tractive force, motor torque, adhesion, running
 *        resistance and the longitudinal dynamics of the acceleration process (a subsystem of its own, below
 *        the gear transmission and the vehicle, both of which use it).
 *
 * A ::vtg_traction handle is made from the `traction.*` keys of a parameter set. It answers, for a
 * running speed V >= 0 (m/s, along +x of the track frame):
 * - the tractive force of the characteristic (constant force F up to the base speed P/F, then
 *   constant power P; or the three-region CRH2 form of `traction.model = s18`),
 *   per motor car and per driven axle, at the wheel rims;
 * - the wheel torque per axle and the motor torque (through the gear ratio and the drive efficiency);
 * - the adhesion coefficient and the adhesion-limited axle force;
 * - the Davis running resistance of the train share of one motor car, R = m g (a + b V + c V^2) plus
 *   the gradient;
 * - the longitudinal acceleration a = (F - R) / (m (1 + rho)) of that share, and the time, distance
 *   and speed history of an acceleration run from V0 to V1.
 *
 * Forces are positive in the running direction (traction) or opposing it (resistance, reported as a
 * positive magnitude). Torques are positive when they drive the train forward. SI units throughout.
 * None of these calls allocates (they may be called every time step). A handle reports its errors to
 * the context it was made from, so it is used by one thread at a time like every object of that
 * context (docs/threading.md).
 *
 * Equations: docs/vehicle.md; the sources of every default: docs/parameters.md.
 */
#ifndef VTGEAR_TRACTION_H
#define VTGEAR_TRACTION_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/params.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque traction/resistance characteristic of one motor car. @since 0.1 */
typedef struct vtg_traction vtg_traction;

/**
 * Create a traction characteristic from the `traction.*` keys of @p params (copied: the set may be
 * destroyed afterwards).
 * @param ctx    context that receives errors of this call and of every later call on the handle.
 * @param params parameter set (defaults: CRH380AL-derived values, docs/parameters.md).
 * @param[out] out receives the handle; NULL on failure.
 * @return VTG_OK; VTG_E_INVALID_ARG (NULL argument); VTG_E_RANGE (inconsistent values, e.g.
 *         `traction.s18.v2` <= `traction.s18.v1`, or a start force below the force power/v1 at the
 *         end of the s18 linear region); VTG_E_UNKNOWN_KEY; VTG_E_NOMEM.
 * @since 0.1
 */
VTG_API int vtg_traction_create(vtg_context *ctx, const vtg_params *params, vtg_traction **out);

/** Destroy a traction characteristic (NULL accepted). @since 0.1 */
VTG_API void vtg_traction_destroy(vtg_traction *tr);

/**
 * Tractive force of the characteristic for the whole motor car at the wheel rims, times
 * `traction.level` (no adhesion limit).
 * @param speed running speed V (m/s, 0 to 300 m/s: every speed query of the characteristic refuses more).
 * @param[out] force force (N, >= 0, forward).
 * @return VTG_OK; VTG_E_INVALID_ARG (NULL); VTG_E_NONFINITE (speed NaN/Inf); VTG_E_RANGE (speed < 0 or
 *         > 300 m/s).
 * @since 0.1
 */
VTG_API int vtg_traction_force(const vtg_traction *tr, double speed, double *force);

/**
 * Tractive force per driven axle: vtg_traction_force / `traction.driven_axles` (no adhesion limit).
 * @return as vtg_traction_force.
 * @since 0.1
 */
VTG_API int vtg_traction_axle_force(const vtg_traction *tr, double speed, double *force);

/**
 * Wheel torque per driven axle, T_w = F_axle * r (the torque the gear wheel applies to the axle in
 * steady running, positive driving forward).
 * @param wheel_radius rolling radius r (m, > 0), e.g. 0.46 m (paper Table 3).
 * @param[out] torque wheel torque (N m).
 * @return as vtg_traction_force, plus VTG_E_RANGE/VTG_E_NONFINITE for a bad radius.
 * @since 0.1
 */
VTG_API int vtg_traction_wheel_torque(const vtg_traction *tr, double speed, double wheel_radius, double *torque);

/**
 * Motor (rotor) angular speed for a running speed: omega_m = V / r * i (rolling without slip).
 * @param gear_ratio i = z_gear / z_pinion (> 0), e.g. 85/35 (paper Table 1).
 * @param[out] omega motor speed (rad/s, >= 0).
 * @return VTG_OK; VTG_E_INVALID_ARG; VTG_E_NONFINITE; VTG_E_RANGE (speed < 0, radius or ratio <= 0).
 * @since 0.1
 */
VTG_API int vtg_traction_motor_speed(const vtg_traction *tr, double speed, double wheel_radius, double gear_ratio,
                                     double *omega);

/**
 * Motor torque per drive that produces the axle's tractive force:
 * T_m = F_axle * r / (i * eta), eta = `traction.efficiency`.
 * @param[out] torque motor torque (N m, >= 0, driving).
 * @return as vtg_traction_motor_speed.
 * @since 0.1
 */
VTG_API int vtg_traction_motor_torque(const vtg_traction *tr, double speed, double wheel_radius, double gear_ratio,
                                      double *torque);

/**
 * Adhesion coefficient mu(V) of the law `traction.adhesion` (S18 dry/wet, constant); +INFINITY for
 * `none`.
 * @param[out] mu coefficient (ratio).
 * @return as vtg_traction_force.
 * @since 0.1
 */
VTG_API int vtg_traction_adhesion_coefficient(const vtg_traction *tr, double speed, double *mu);

/**
 * Tractive force of one axle limited by adhesion: min(F_axle, mu(V) * normal_load).
 * @param normal_load total wheel-rail normal force of the axle (N, >= 0); the coupled model passes
 *        the instantaneous contact forces, a standalone user the static axle load.
 * @param[out] force limited axle force (N).
 * @return as vtg_traction_force, plus VTG_E_RANGE/VTG_E_NONFINITE for a bad load.
 * @since 0.1
 */
VTG_API int vtg_traction_axle_force_limited(const vtg_traction *tr, double speed, double normal_load,
                                            double *force);

/**
 * Running resistance of the train share of one motor car (`traction.train_mass` m):
 * R = m g (a + b V + c V^2) + m g sin(atan(gradient)). g is `core.gravity`.
 * @param[out] force resistance (N, opposing the motion; negative only downhill).
 * @return as vtg_traction_force.
 * @since 0.1
 */
VTG_API int vtg_traction_resistance(const vtg_traction *tr, double speed, double *force);

/**
 * Longitudinal acceleration of the train share of one motor car:
 * a = (n * min(F_axle, mu m_axle g) - R) / (m (1 + rho)), with n driven axles, m_axle =
 * `traction.axle_load`, rho = `traction.rotating_mass_factor`.
 * @param[out] acceleration (m/s^2; negative above the balancing speed).
 * @return as vtg_traction_force.
 * @since 0.1
 */
VTG_API int vtg_traction_acceleration(const vtg_traction *tr, double speed, double *acceleration);

/**
 * Time and distance of the acceleration run from @p v0 to @p v1 under full characteristic:
 * t = int dV / a(V), s = int V dV / a(V), by Gauss-Legendre quadrature on panels split at the
 * characteristic's breakpoints (relative accuracy better than 1e-9 on smooth panels).
 * @param v0 start speed (m/s, >= 0); @param v1 end speed (m/s, > v0, <= 300).
 * @param[out] time_s time (s); @param[out] distance_m distance (m); either may be NULL.
 * @return VTG_OK; VTG_E_INVALID_ARG (tr NULL); VTG_E_NONFINITE; VTG_E_RANGE (v0 < 0, v1 <= v0, v1 > 300 m/s, or
 *         a(V) <= 0 somewhere in [v0, v1]: the balancing speed lies below v1; the message names it).
 * @since 0.1
 */
VTG_API int vtg_traction_accelerate(const vtg_traction *tr, double v0, double v1, double *time_s,
                                    double *distance_m);

/**
 * Speed and distance history of the acceleration run from @p v0, sampled every @p dt: classical
 * Runge-Kutta (order 4) on dV/dt = a(V), dx/dt = V, 16 substeps per sample.
 * @param v0 start speed (m/s, >= 0); @param dt sample interval (s, > 0); @param n number of samples
 *        (>= 1; sample 0 is t = 0).
 * @param[out] speed n speeds (m/s); @param[out] position n distances from the start (m), may be NULL.
 * @return VTG_OK; VTG_E_INVALID_ARG (NULL tr or speed); VTG_E_NONFINITE; VTG_E_RANGE (v0 < 0,
 *         dt <= 0, n == 0, or the speed would become negative: the message names the time).
 * @since 0.1
 */
VTG_API int vtg_traction_speed_history(const vtg_traction *tr, double v0, double dt, size_t n, double *speed,
                                       double *position);

/**
 * Balancing speed: the speed where the acceleration of vtg_traction_acceleration falls to zero
 * (traction = resistance), found by bisection to 1e-10 relative (a(V) never increases with V).
 * @param[out] speed (m/s); 0 when the train cannot start (a(0) <= 0).
 * @return VTG_OK; VTG_E_INVALID_ARG; VTG_E_RANGE (still accelerating at 300 m/s: no balancing speed).
 * @since 0.1
 */
VTG_API int vtg_traction_balance_speed(const vtg_traction *tr, double *speed);

/**
 * Base speed of the characteristic: where the constant-force region ends (force-power: P / F;
 * s18: `traction.s18.v1`).
 * @param[out] speed (m/s).
 * @return VTG_OK; VTG_E_INVALID_ARG.
 * @since 0.1
 */
VTG_API int vtg_traction_base_speed(const vtg_traction *tr, double *speed);


#ifdef __cplusplus
}
#endif

#endif /* VTGEAR_TRACTION_H */
