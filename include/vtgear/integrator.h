/**
 * @file integrator.h
 * @brief Fixed-step time integrators that advance a built ::vtg_system.
 *
 * - Zhai's explicit two-step method (Zhai, IJNME 39 (1996) 4199-4214; docs/solver.md, Integrators), psi and phi
 *   from `solver.zhai_psi`/`solver.zhai_phi` (0.5), self-starting first step with psi = phi = 0.
 *   Conditionally stable: undamped limit omega_max dt = 2 at psi = phi = 0.5.
 * - Newmark-beta (`solver.newmark_gamma` 1/2, `solver.newmark_beta` 1/4) with an iteration on the
 *   nonlinear forces: a Newton-like iteration with a constant effective matrix
 *   S = M + gamma dt C_ref + beta dt^2 K_ref (linear parts, linear elements, stiffness hints; LU
 *   factorised once, block by block: its connected blocks), the iterates combined by Anderson
 *   acceleration, stopped when |delta qdd| <= `solver.newmark_tol` |qdd| (max norm, plus an
 *   absolute floor), or when the correction has stopped shrinking below sqrt(tol) (the resolution of
 *   the forces), within `solver.newmark_max_iter` iterations.
 * - Classical fourth-order Runge-Kutta on (q, qd, s), as a reference.
 *
 * Internal first-order states are integrated along (Zhai: Adams-Bashforth form of the velocity
 * formula; Newmark: trapezoidal rule inside the iteration; RK4: exactly as the other states).
 * A step allocates nothing. See docs/solver.md.
 */
#ifndef VTGEAR_INTEGRATOR_H
#define VTGEAR_INTEGRATOR_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/params.h"
#include "vtgear/system.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Fixed-step integrator bound to one system (opaque). @since 0.1 */
typedef struct vtg_integrator vtg_integrator;

/** @name Integrator kinds (the order of the `solver.integrator` choices). @since 0.1 */
/** @{ */
#define VTG_INTEGRATOR_ZHAI 0
#define VTG_INTEGRATOR_NEWMARK 1
#define VTG_INTEGRATOR_RK4 2
/** @} */

/**
 * Create an integrator for @p sys from `solver.*` keys (integrator, dt, zhai_psi, zhai_phi,
 * newmark_gamma, newmark_beta, newmark_tol, newmark_max_iter, stability_check). For Zhai the step is
 * checked against the stable step of the system's highest frequency (vtg_system_frequency_estimate;
 * its power iteration runs only when the Gershgorin upper bound alone does not prove the step stable):
 * `solver.stability_check` = error fails with VTG_E_UNSTABLE, = warn logs a warning, = off skips.
 * The system must outlive the integrator; @p ctx must be the system's context.
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL, or another context), VTG_E_UNSTABLE (dt above the limit; the message gives
 *         omega_max, dt and the limit), VTG_E_NUMERIC (singular Newmark matrix), VTG_E_NOMEM.
 * @since 0.1
 */
VTG_API int vtg_integrator_create(vtg_context *ctx, const vtg_params *params, vtg_system *sys,
                                  vtg_integrator **out);

/** Destroy an integrator (NULL accepted). @since 0.1 */
VTG_API void vtg_integrator_destroy(vtg_integrator *it);

/** Kind (VTG_INTEGRATOR_*), -1 for NULL. @since 0.1 */
VTG_API int vtg_integrator_kind(const vtg_integrator *it);
/** Time step (s), NaN for NULL. @since 0.1 */
VTG_API double vtg_integrator_dt(const vtg_integrator *it);

/**
 * Stable-step limit of Zhai's method for the given psi, phi: the largest omega dt for which the
 * undamped single-DOF amplification matrix has spectral radius <= 1 (computed, 2 at 0.5/0.5).
 * @return the limit (rad), NaN when psi or phi is outside [0, 1].
 * @since 0.1
 */
VTG_API double vtg_integrator_zhai_limit(double psi, double phi);

/**
 * Advance one step. On a NaN/Inf the step stops with VTG_E_NONFINITE naming the time and the DOF
 * (the state is left at the last finite step).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_NONFINITE, VTG_E_NUMERIC (Newmark did not converge, or a
 *         component/callback failed; names time, iterations and residual).
 * @since 0.1
 */
VTG_API int vtg_integrator_step(vtg_integrator *it);

/**
 * Advance @p n_steps steps; after every @p decimation-th step the @p n_channels channels
 * (indices from vtg_system_find_channel) are sampled into row r of @p buf (row-major,
 * buf[r*n_channels + c]). Rows = n_steps / decimation (integer division); row r holds time
 * t_start + (r+1) decimation dt.
 * @param buf may be NULL when n_channels is 0.  @param buf_rows capacity of buf in rows.
 * @param[out] rows_written rows filled (may be NULL), also on failure.
 * @return as vtg_integrator_step, plus VTG_E_DIM (buffer too small: checked before any step; bad
 *         channel index), VTG_E_RANGE (decimation 0).
 * @since 0.1
 */
VTG_API int vtg_integrator_advance(vtg_integrator *it, size_t n_steps, size_t decimation, size_t n_channels,
                                   const size_t *channels, double *buf, size_t buf_rows, size_t *rows_written);

/** Forget the step history (the next Zhai step is the self-starting one). @since 0.1 */
VTG_API void vtg_integrator_restart(vtg_integrator *it);

/** Newmark iterations used by the last step (1 for the explicit methods, 0 before any step). @since 0.1 */
VTG_API size_t vtg_integrator_last_iterations(const vtg_integrator *it);
/** Largest Newmark iteration count of any step so far. @since 0.1 */
VTG_API size_t vtg_integrator_max_iterations(const vtg_integrator *it);
/** Number of steps taken. @since 0.1 */
VTG_API size_t vtg_integrator_step_count(const vtg_integrator *it);

#ifdef __cplusplus
}
#endif

#endif /* VTGEAR_INTEGRATOR_H */
