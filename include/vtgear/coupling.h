/**
 * @file coupling.h
 * @brief Wheel-rail coupling: wheelsets of a coupled system (rigid or flexible) on a track (the slab track of
 *        track.h, a rigid ideal track, or a user's rail), with the contact element of contact.h.
 *
 * The coupling is the seam between a vehicle and its track (docs/architecture.md, docs/vehicle.md §5.1). It
 * carries, per wheelset, one ::vtg_wheel_rail element (profiles, contact geometry, Hertz, creep: Wang et al.
 * §2.4, eqs. 10-11), and joins it to
 *  - the slab track (Wang et al. §2.2, eqs. 5-8): the track's modal block is added to the builder, one
 *    component evaluates every wheelset on the deflected, irregular rails and adds the reactions into the
 *    rails' modal forces; the calculation window follows the wheelsets (vtg_wheel_rail_coupling_follow);
 *  - a rigid, ideal tangent track: one callback element per wheelset with the linearised contact stiffness
 *    and creep damping as stiffness hints (any integrator);
 *  - a user's rail through ::vtg_rail_interface (rail state at a point, point loads back on the rail).
 *
 * Use (a custom system; the motor car of vehicle.h is built the same way):
 *
 *     vtg_wheel_rail_coupling *c;
 *     vtg_wheel_rail_coupling_create(ctx, params, speed, wheel_radius, &c);      // contact.* keys
 *     vtg_coupling_wheelset w = {"wheel_rail1", "wheelset", 0.0, 0.0, 70e3, 70e3, NULL, 0};
 *     vtg_wheel_rail_coupling_add_wheelset(c, b, &w);                            // after the body
 *     vtg_wheel_rail_coupling_add_slab_track(c, b, params, "track");             // track.* keys
 *     vtg_system_build(b, &sys);
 *     vtg_wheel_rail_coupling_bind(c, sys);
 *     vtg_wheel_rail_coupling_static_loads(c, sys, q, n, NULL); // optional: the wheel loads from the system
 *     vtg_wheel_rail_coupling_static_start(c, sys, q, n, NULL); // track deflected, bodies lowered onto it
 *     vtg_system_set_state(sys, 0.0, q, NULL);
 *     ... between steps: vtg_wheel_rail_coupling_follow(c, sys, NULL);
 *
 * The coupling must outlive the system (destroy it after vtg_system_destroy). Output channels per wheelset
 * `<name>.<left|right>.<fx|fy|fz|normal>` (N; forces on the wheelset from that wheel, normal force summed over
 * its contact points).
 *
 * Thread safety: as every object, one thread at a time per context (docs/threading.md).
 */
#ifndef VTGEAR_COUPLING_H
#define VTGEAR_COUPLING_H

#include <stddef.h>
#include "vtgear/contact.h"
#include "vtgear/core.h"
#include "vtgear/params.h"
#include "vtgear/system.h"

#ifdef __cplusplus
extern "C" {
#endif

struct vtg_wheelset;

/** The coupling of a set of wheelsets to one track (opaque). @since 0.1 */
typedef struct vtg_wheel_rail_coupling vtg_wheel_rail_coupling;

/** One wheelset of the coupling. @since 0.1 */
typedef struct vtg_coupling_wheelset {
  const char *name;  /**< element name and channel prefix, e.g. "wheel_rail1" (copied) */
  const char *body;  /**< the wheelset body: DOFs <body>.x, .y, .z, .phi, .beta (spin perturbation), .psi */
  double x0;         /**< track coordinate of the wheelset centre at t = 0 (m); it moves at the running speed */
  double cgy;        /**< lateral offset of the CG from the geometric axle centre (m, + left): the centre lies at
                          y = -cgy from the CG */
  double load_left;  /**< static normal load of the left wheel (N, > 0): static start and stiffness hints */
  double load_right; /**< ... of the right wheel */
  /** flexible wheelset model (borrowed; its modal block follows the body, coordinates as
   *  vtg_wheelset_dof_count), NULL: a rigid wheelset (6 DOFs) */
  const struct vtg_wheelset *flex;
  /** 0: .beta is the perturbation of the rolling spin (the spin is V / r0 + d beta / dt; start at beta' = 0);
   *  1: .beta is the absolute axle rotation (start at beta' = V / r0), e.g. when a gear transmission of gear.h
   *  drives it (its mesh phase follows the axle angle) */
  int absolute_spin;
} vtg_coupling_wheelset;

/**
 * A user's rail under the wheels. The coupling calls @c state for each wheelset at its track position x and
 * @c load with the reactions on the rails at the same x. @p q, @p qd, @p f are the rail's own DOF block of the
 * system (first .. first + n - 1; NULL when n = 0). No allocation inside; errors are VTG_E_* codes.
 * @since 0.1
 */
typedef struct vtg_rail_interface {
  /** rail[2 * VTG_RS_N] (left then right, VTG_RS_*): displacement and velocity of the rail head at x (m, s). */
  int (*state)(void *user, double t, double x, const double *q, const double *qd, size_t n,
               double rail[2 * VTG_RS_N]);
  /** Add the loads on the rails at x (fy, fz, mx per rail: N, N, N m; track frame) into f (n values); NULL
   *  when the rail takes no load (prescribed motion, n = 0). */
  int (*load)(void *user, double t, double x, const double fy[2], const double fz[2], const double mx[2], double *f,
              size_t n);
  void *user;   /**< passed through (never freed) */
  size_t first; /**< first DOF of the rail's block in the system */
  size_t n;     /**< number of rail DOFs (0: a prescribed rail, then @c load may be NULL) */
} vtg_rail_interface;

/**
 * Create a coupling for constant running speed: reads contact.wheel.profile and contact.rail.profile (a
 * standard name or a file path), contact.* (tables, normal and creep models) and builds the contact table once;
 * the wheelsets get copies of it.
 * @param speed running speed V (m/s, > 0) @param wheel_radius nominal rolling radius r0 (m, > 0): the spin of
 *        the wheelsets' .beta is the perturbation of V / r0
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_RANGE, VTG_E_UNKNOWN_KEY, the statuses of vtg_wheel_rail_create.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_create(vtg_context *ctx, const vtg_params *params, double speed,
                                           double wheel_radius, vtg_wheel_rail_coupling **out);

/** Destroy (NULL accepted); after the system it served. @since 0.1 */
VTG_API void vtg_wheel_rail_coupling_destroy(vtg_wheel_rail_coupling *c);

/**
 * Add a wheelset (its body, and modal block when flexible, already in @p b). Before the track call.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY (no DOF <body>.x), VTG_E_RANGE (loads, more than 16
 *         wheelsets), VTG_E_STATE (track already added), VTG_E_NOMEM.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_add_wheelset(vtg_wheel_rail_coupling *c, vtg_system_builder *b,
                                                 const vtg_coupling_wheelset *w);

/**
 * Put the wheelsets on the slab track: adds the track (track.* keys, vtg_track_add_to_system under @p name)
 * and its irregularity (track.irregularity.*, track.roughness.*; none when both spectra are 0) and one coupling
 * component for all wheelsets. No stiffness hints over the track modes: Zhai's method with solver.dt of the
 * track's cut-off (docs/solver.md), and vtg_wheel_rail_coupling_creep_check.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_STATE (no wheelset, or a track already), the statuses of the track.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_add_slab_track(vtg_wheel_rail_coupling *c, vtg_system_builder *b,
                                                   const vtg_params *params, const char *name);

/**
 * Put the wheelsets on a rigid, ideal tangent track: one callback element per wheelset (named as the
 * wheelset), with the linearised contact stiffness and creep damping at the static contact as stiffness hints.
 * @return as vtg_wheel_rail_coupling_add_slab_track.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_add_rigid_track(vtg_wheel_rail_coupling *c, vtg_system_builder *b);

/**
 * Put the wheelsets on a user's rail (copied). With rail DOFs (n > 0) one component evaluates all wheelsets,
 * as on the slab track; without (a prescribed rail) one callback element per wheelset with stiffness hints, as
 * on the rigid track.
 * @return as vtg_wheel_rail_coupling_add_slab_track, VTG_E_DIM (the block beyond the builder's DOFs).
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_add_rail(vtg_wheel_rail_coupling *c, vtg_system_builder *b,
                                             const vtg_rail_interface *rail);

/** After vtg_system_build: find the system's slab track (needed before the first evaluation; a no-op for the
 *  other tracks). @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY. @since 0.1 */
VTG_API int vtg_wheel_rail_coupling_bind(vtg_wheel_rail_coupling *c, vtg_system *sys);

/**
 * Static equilibrium of the wheel-rail interface in a start state q (n = vtg_system_dof_count values, the
 * bodies' spring preloads being the caller's): the slab track deflected under the wheelsets' static loads
 * (vtg_track_static_solve, track block of q), and every z coordinate outside the rail block (DOFs named *.z)
 * set to the mean static rail deflection under the wheels plus the static contact approach of the first
 * wheelset at its load. Exact for wheelsets of equal static loads (a symmetric vehicle); a user's rail
 * counts as undeflected.
 * @param[out] dz the common lowering (m, < 0; may be NULL)
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_STATE (not bound), VTG_E_DIM, the statuses of the track.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_static_start(vtg_wheel_rail_coupling *c, vtg_system *sys, double *q, size_t n,
                                                 double *dz);

/**
 * The static wheel loads that the system puts on the wheelsets, from the system itself (the static load
 * distribution of docs/vehicle.md §2.5 for any vehicle): every z coordinate outside the rail block of the rest
 * state q (n values; the bodies at their rest positions with the suspension's preloads) is raised by 10 mm so that
 * no wheel touches, the system is evaluated, and each wheelset's unbalanced vertical force and roll moment
 * (generalized mass times acceleration) is carried by its two wheels at the lateral positions of their static
 * contact points. Exact when the suspension's preloads hold every other body in equilibrium at q (as the motor
 * car's do, vehicle.h); what they leave unbalanced above the wheelsets is not passed down. The result replaces the
 * loads given to vtg_wheel_rail_coupling_add_wheelset for the static start (not the rigid track's stiffness hints,
 * fixed at the build). The system's state is restored.
 * @param[out] loads 2 per wheelset (left, right; N), may be NULL
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_STATE (no track), VTG_E_DIM, VTG_E_RANGE (a wheel would lift off:
 *         the message names it), VTG_E_NOMEM, the system's.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_static_loads(vtg_wheel_rail_coupling *c, vtg_system *sys, const double *q,
                                                 size_t n, double *loads);

/** Axle height (m, < 0: an approach) at which a wheelset of the coupling centred on undeflected rails carries
 *  @p load (N) on its two wheels. @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_RANGE (index), the element's. @since 0.1 */
VTG_API int vtg_wheel_rail_coupling_contact_approach(vtg_wheel_rail_coupling *c, size_t wheelset, double load,
                                                     double *z);

/** Slab track: move the calculation window with the wheelsets when needed, between steps (state transformed in
 *  place, the integrator restarts; vtg_track_system_follow). A no-op for the other tracks.
 *  @return VTG_OK, VTG_E_INVALID_ARG, the statuses of vtg_track_system_follow. @since 0.1 */
VTG_API int vtg_wheel_rail_coupling_follow(vtg_wheel_rail_coupling *c, vtg_system *sys, int *shifted);

/**
 * The fast damping rate that the creep forces of the wheels on the rail modes give the built system (1/s,
 * docs/timestep.md): the dominant eigenvalue of d qdd / d qd at the system's current (static) state, at npos
 * wheel positions over one fastener bay (track.fastener.spacing of @p params), on the design geometry. The
 * state is restored. Slab track only.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_STATE (not on a bound slab track), VTG_E_NOMEM, the system's.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_creep_rate(vtg_wheel_rail_coupling *c, vtg_system *sys, const vtg_params *params,
                                               double rate[], size_t npos);

/** What the creep step check does besides checking (vtg_wheel_rail_coupling_creep_check). @since 0.1 */
typedef struct vtg_creep_step_policy {
  int adapt;          /**< 1: lower the step to at most margin x the limit, else keep solver.dt */
  double margin;      /**< fraction of the limit (0, 1] */
  double sample_rate; /**< Hz: the lowered step is a whole number of steps per sample of this rate */
} vtg_creep_step_policy;

/**
 * For Zhai runs on the slab track (solver.integrator = zhai): the largest creep damping rate times solver.dt
 * against Zhai's limit 2 / (1 + 2 solver.zhai_phi); above it VTG_E_UNSTABLE (the message names dt, the rates
 * and the limit) or a warning with solver.stability_check = warn; off skips the check. The step to use goes to
 * *dt_use: solver.dt, or with policy->adapt the lowered one (then checked, unless off). A no-op (dt_use =
 * solver.dt) for the other tracks and integrators.
 * @param policy NULL: keep solver.dt
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY, VTG_E_UNSTABLE, the statuses of the rate.
 * @since 0.1
 */
VTG_API int vtg_wheel_rail_coupling_creep_check(vtg_wheel_rail_coupling *c, vtg_system *sys, const vtg_params *params,
                                                const vtg_creep_step_policy *policy, double *dt_use);

#ifdef __cplusplus
}
#endif

#endif /* VTGEAR_COUPLING_H */
