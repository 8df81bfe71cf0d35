/* Private parts of the wheel-rail coupling (include/vtgear/coupling.h). Never installed. */
#ifndef VTGEAR_SRC_CONTACT_COUPLING_INTERNAL_H
#define VTGEAR_SRC_CONTACT_COUPLING_INTERNAL_H

#include <stddef.h>
#include "vtgear/contact.h"
#include "vtgear/coupling.h"

struct vtg_track;
struct vtg_irregularity;
struct vtg_wheelset;

enum { VTG__COUPLING_MAX_WS = 16, VTG__COUPLING_MAX_WS_DOFS = 6 + 256, VTG__COUPLING_NAME = 48 };

/* Which track the wheelsets run on. */
enum { VTG__RAIL_NONE = 0, VTG__RAIL_RIGID, VTG__RAIL_SLAB, VTG__RAIL_USER };

/* Elastic motion of the two nominal contact points of a flexible wheelset (src/contact/coupling_flex.c). */
typedef struct vtg__flex_contact {
  const struct vtg_wheelset *ws; /* borrowed; NULL: rigid wheelset */
  size_t n;                      /* 6 + N */
  double omega0;                 /* nominal spin V / r0 (the system's beta is its perturbation) */
  double cgy;                    /* lateral CG offset (geometric centre at y = -cgy from the CG) */
  double pos[2][3];              /* contact points relative to the CG */
  double *work;                  /* 2 n (owned) */
} vtg__flex_contact;

int vtg__flex_contact_init(vtg_context *ctx, vtg__flex_contact *fc, const struct vtg_wheelset *ws, double omega0,
                           double cgy);
void vtg__flex_contact_free(vtg__flex_contact *fc);
/* Elastic displacement du (left xyz, right xyz; m) and elastic velocity extra (VTG_EXTRA_N per side; m/s) of the
 * contact points: the point kinematics of Wang et al. eq. 13 minus their rigid-body part. No allocation. */
int vtg__flex_contact_state(vtg__flex_contact *fc, const double *q, const double *qd, double du[6], double extra[6]);
/* The rate of the contact points' elastic velocity for the accelerations a at fixed q (the Jacobian of extra in
 * the velocities times a: the implicit creep update's slip accelerations, coupling_implicit.c). */
int vtg__flex_contact_rate(vtg__flex_contact *fc, const double *q, const double *a, double extra[6]);
/* f (n values, overwritten) = generalized forces of the wheel loads load[12] of vtg_wheel_rail_evaluate (about
 * the geometric centre) applied at the nominal contact points. No allocation. */
int vtg__flex_contact_forces(const vtg__flex_contact *fc, const double load[12], double *f);

struct vtg_wheel_rail_coupling;

/* One wheelset of the coupling. */
typedef struct vtg__coupling_ws {
  struct vtg_wheel_rail_coupling *c; /* back pointer (callback elements) */
  char name[VTG__COUPLING_NAME];
  size_t first, n;                   /* first DOF, coordinates (6 rigid, 6 + N flexible) */
  double x0, cgy, load[2];           /* start x, lateral CG offset, static wheel loads (left, right) */
  int absolute_spin;                 /* 1: .beta is the absolute axle angle, else the spin perturbation */
  vtg_wheel_rail *e;                 /* contact element (owned) */
  vtg__flex_contact flex;            /* flexible wheelset (flex.ws NULL: rigid) */
} vtg__coupling_ws;

struct vtg_wheel_rail_coupling {
  vtg_context *ctx;
  double speed, r0;
  size_t nws;
  vtg__coupling_ws ws[VTG__COUPLING_MAX_WS];
  int rail_kind;                     /* VTG__RAIL_* */
  vtg_rail_interface rail;           /* the rail's state and loads (slab: src/contact/coupling_slab.c) */
  /* slab track */
  struct vtg_track *track;           /* the system's track (borrowed, set by vtg_wheel_rail_coupling_bind) */
  struct vtg_irregularity *irr;      /* owned, NULL for none */
  int irr_off;                       /* 1: evaluate on the design geometry (the creep rate probe) */
  char track_name[64];
  size_t ws_n_max;                   /* most coordinates of one wheelset */
  double *wf;                        /* ws_n_max: generalized contact forces of one wheelset (workspace) */
  char *names;                       /* output channel names, VTG__COUPLING_NAME apart */
  /* the linearly-implicit creep update on the slab track (coupling_implicit.c): workspaces, the rails' point
   * mobility under each wheelset (left Y, Z, roll, then right) and where it was taken */
  double *tw;                        /* rail.n */
  double mob[VTG__COUPLING_MAX_WS][6], mob_x[VTG__COUPLING_MAX_WS];
  int mob_ok[VTG__COUPLING_MAX_WS], rail_unit; /* rail_unit: 1 / mass = 1 over the rail block (-1: not yet known) */
};

/* Contact element input for a wheelset: the geometric axle centre lies at -cgy (lateral) from the CG. */
void vtg__coupling_ws_input(const vtg_wheel_rail_coupling *c, const vtg__coupling_ws *w, const double *q,
                            const double *qd, double ws[VTG_WS_N]);
/* Generalized forces g on (x, y, z, phi, beta, psi) of the CG from the loads about the axle centre
 * (src/contact/coupling_ws.c); _add_forces ADDS them into force. */
void vtg__coupling_ws_forces(const vtg__coupling_ws *w, const double load[12], double g[6]);
void vtg__coupling_ws_add_forces(const vtg__coupling_ws *w, const double load[12], double *force);
/* The generalized forces of wheelset w from a contact load (load[12] of vtg_wheel_rail_evaluate) into c->wf
 * (overwritten, w->n values): the flexible wheelset's contact points, or the rigid body's CG. */
int vtg__coupling_ws_load_forces(vtg_wheel_rail_coupling *c, const vtg__coupling_ws *w, const double load[12]);
/* Output channels of a wheelset (8 values) after an evaluation of its element. */
void vtg__coupling_ws_outputs(const vtg__coupling_ws *w, const double load[12], double *out);

/* The slab track as a rail interface (src/contact/coupling_slab.c); c->track must be bound. */
int vtg__coupling_slab_state(void *user, double t, double x, const double *q, const double *qd, size_t n,
                             double rail[2 * VTG_RS_N]);
int vtg__coupling_slab_load(void *user, double t, double x, const double fy[2], const double fz[2], const double mx[2],
                            double *f, size_t n);

/* The coupling elements on the builder (src/contact/coupling_eval.c): one component for a rail with DOFs, one
 * callback element per wheelset with stiffness hints for a rail without. */
int vtg__coupling_add_component(vtg_wheel_rail_coupling *c, vtg_system_builder *b);
int vtg__coupling_add_callbacks(vtg_wheel_rail_coupling *c, vtg_system_builder *b);
/* The slab coupling's linearly-implicit creep update (src/solver/component.h, vtg__builder_component_implicit;
 * src/contact/coupling_implicit.c). */
struct vtg_component_eval;
int vtg__coupling_slab_implicit(void *self, vtg_context *ctx, const struct vtg_component_eval *ev,
                                const double *inv_mass, double dt, double *qdd);

#endif
