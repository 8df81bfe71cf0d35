/* Private plugin interface of the coupling assembler: how a library subsystem (gear mesh, wheel-rail
 * contact, modal track, flexible wheelset, ...) adds a "component" to a system. Never installed.
 *
 * A component
 *   - reads (and usually owns) DOF ranges: it registers its DOFs through the public builder API
 *     (vtg_system_builder_add_body / _add_dof / _add_modal_block) or looks up DOFs of other
 *     subsystems with vtg_system_builder_find_dof; DOF indices are fixed at registration, so a
 *     component can store them at add time;
 *   - may put its linear parts (e.g. a track's fastener coupling between its own modal DOFs) into the
 *     system's K_lin/C_lin with vtg_system_builder_add_linear/_add_linear_block (evaluated by the
 *     assembler with BLAS), or compute them itself in eval;
 *   - declares how stiff its nonlinear forces can get with vtg_system_builder_add_stiffness_hint
 *     (entries of a linearised stiffness/damping: they enter the Newmark effective matrix and the
 *     stable-step estimate, not the forces) and, for internal states, state_rate_max;
 *   - may have first-order internal states s (n_states) that the integrators advance with q, qd;
 *   - computes in eval() the generalized forces it exerts, ADDED into the full force vector f, its
 *     state derivatives sdot and its output channel values, from (t, q, qd, s).
 *
 * eval() must be a pure function of its inputs (Newmark and RK4 call it at trial states; Zhai once per
 * step). It must not allocate: allocate every workspace when the component is created. An optional
 * commit() is called once after every accepted step with the final state, for caches only (e.g. the
 * last contact point as the start of the next search); it must not change what eval() returns for a
 * given input, or RK4/Newmark lose their order.
 *
 * Errors: eval() returns VTG_OK or a VTG_E_* code after recording a message with vtg__fail(ctx, ...)
 * naming the component and the time; the integrator stops the step and returns that code.
 *
 * Ownership: from the call to vtg__builder_add_component on, @c self belongs to the builder (also when
 * the call fails: ops->destroy(self) is then called at once). vtg_system_build hands it to the system,
 * which calls ops->destroy(self) in vtg_system_destroy.
 *
 * Example (a modal track adapter):
 *
 *   size_t first;
 *   vtg_system_builder_add_modal_block(b, "track.rail.left", n, omega, zeta, &first);
 *   tr->first = first;                              // stored for eval
 *   const char *names[] = {"track.rail.left.fastener_force_N"}, *units[] = {"N"};
 *   vtg_component_desc d = {"track", &track_ops, tr, 0, NULL, 0.0, 1, names, units};
 *   rc = vtg__builder_add_component(b, &d, NULL);
 */
#ifndef VTGEAR_SRC_SOLVER_COMPONENT_H
#define VTGEAR_SRC_SOLVER_COMPONENT_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/system.h"

/* Everything eval() sees. The pointers are valid during the call only. */
typedef struct vtg_component_eval {
  double t;          /* time, s */
  size_t n_dof;      /* length of q, qd, f */
  const double *q;   /* full displacement vector of the system */
  const double *qd;  /* full velocity vector */
  const double *s;   /* this component's internal states (n_states; NULL when none) */
  double *f;         /* full generalized force vector: ADD the component's forces (never overwrite) */
  double *sdot;      /* this component's state derivatives: WRITE all n_states (NULL when none) */
  double *out;       /* this component's output channel values: WRITE all n_outputs (NULL when none) */
} vtg_component_eval;

typedef struct vtg_component_ops {
  /* Kind text reported by vtg_system_element_kind ("gear_mesh", "wheel_rail_contact", ...). */
  const char *kind;
  /* Forces, state derivatives and outputs; see above. Required. */
  int (*eval)(void *self, vtg_context *ctx, const vtg_component_eval *ev);
  /* Optional (NULL): called after each accepted step with the final state; ev->f, ev->sdot are NULL,
   * ev->out is the component's output slice (already holding the values of the last eval). */
  int (*commit)(void *self, vtg_context *ctx, const vtg_component_eval *ev);
  /* Optional (NULL): free self. */
  void (*destroy)(void *self);
} vtg_component_ops;

typedef struct vtg_component_desc {
  const char *name;                 /* unique element name (copied) */
  const vtg_component_ops *ops;     /* must outlive the system (normally a static const table) */
  void *self;                       /* the component's own data; ownership passes to the builder */
  size_t n_states;                  /* number of first-order internal states */
  const double *s0;                 /* their initial values (copied; NULL = zeros) */
  double state_rate_max;            /* 1/s: bound on |d sdot / d s| (explicit stability); 0 = none */
  size_t n_outputs;                 /* number of output channels */
  const char *const *output_names;  /* full channel names, used as given, unique in the system (copied) */
  const char *const *output_units;  /* SI units (copied; NULL = all "") */
} vtg_component_desc;

/* Add a component. On success *index (may be NULL) receives its element index.
 * Returns VTG_OK, VTG_E_INVALID_ARG (NULL desc/ops/eval, empty or duplicate name or channel name),
 * VTG_E_STATE (already built), VTG_E_RANGE (negative or NaN state_rate_max), VTG_E_NOMEM. */
int vtg__builder_add_component(vtg_system_builder *b, const vtg_component_desc *desc, size_t *index);

/* Optional for a component: a linearly-implicit correction of the accelerations for stiff damping inside it (e.g.
 * the wheel-rail creep forces on the rail head's modal mass, docs/timestep.md §8). Zhai's method calls fn right
 * after every evaluation at the same (t, q, qd): ev->f, ev->sdot are NULL, ev->out is the component's output
 * slice (fn may correct it). fn ADDS M^-1 B^T dF into qdd (inv_mass: 1 / the diagonal mass of every DOF); dt is the
 * step. index: from vtg__builder_add_component.
 * Returns VTG_OK, VTG_E_INVALID_ARG (NULL builder, fn or not a component), VTG_E_STATE (already built). */
typedef int (*vtg_component_implicit_fn)(void *self, vtg_context *ctx, const vtg_component_eval *ev,
                                         const double *inv_mass, double dt, double *qdd);
int vtg__builder_component_implicit(vtg_system_builder *b, size_t index, vtg_component_implicit_fn fn);

/* The builder's context and parameter set (for adapters that read their own keys). */
vtg_context *vtg__builder_context(const vtg_system_builder *b);

/* The self pointer of a component of a built system by element name, NULL if there is none (or the
 * element is not a component). For subsystem queries after build (e.g. the mesh's parameters). */
void *vtg__system_component(const vtg_system *sys, const char *name);

/* The component's current internal states of a built system (read-only view), NULL if none. */
const double *vtg__system_component_states(const vtg_system *sys, const char *name);

#endif /* VTGEAR_SRC_SOLVER_COMPONENT_H */
