/* Private layout of the builder and the built system. Never installed. */
#ifndef VTGEAR_SRC_SOLVER_SYSTEM_IMPL_H
#define VTGEAR_SRC_SOLVER_SYSTEM_IMPL_H

#include <stddef.h>
#include <stdint.h>
#include "vtgear/system.h"
#include "vtgear/elements.h"
#include "solver/component.h"

#define VTG__NONE ((size_t)-1)

/* element kinds */
enum {
  VTG__EL_SPRING_DAMPER = 0,
  VTG__EL_MAXWELL,
  VTG__EL_PWL_DAMPER,
  VTG__EL_PWL_SPRING,
  VTG__EL_BUMP_STOP,
  VTG__EL_TORSION,
  VTG__EL_CALLBACK,
  VTG__EL_COMPONENT,
  VTG__EL_MAXWELL_PWL
};

/* A marker: u_dir = sum_m g[3m+dir] q[dof[m]] (n = 0: a ground point). */
typedef struct vtg__marker {
  char *name;
  size_t n;
  size_t *dof;
  double *g;
} vtg__marker;

typedef struct vtg__body {
  char *name;
  size_t dof[6]; /* index per coordinate x y z phi beta psi, VTG__NONE when absent */
} vtg__body;

typedef struct vtg__block {
  char *name;
  size_t first, n;
} vtg__block;

typedef struct vtg__triplet {
  size_t i, j;
  double k, c;
} vtg__triplet;

typedef struct vtg__dense {
  size_t row0, col0, rows, cols;
  double *k, *c; /* row-major, NULL when absent */
} vtg__dense;

typedef struct vtg__element {
  char *name;
  int kind;
  size_t ma, mb;        /* marker indices (mb VTG__NONE = ground) */
  int dir;              /* single-direction elements */
  double k[3], c[3], f0[3];
  double ks, cd;        /* Maxwell series stiffness and damping */
  size_t n_tab;
  double *tx, *tf;      /* piecewise-linear table */
  double gap;           /* bump stop */
  size_t dof_a, dof_b;  /* torsion (dof_b VTG__NONE = ground) */
  size_t state0, n_states; /* offset into s */
  size_t out0, n_out;   /* offset into the output values */
  char **out_names, **out_units; /* callback / component output names (n_out) */
  /* callback */
  vtg_element_fn fn;
  void *user;
  size_t n_dofs;
  size_t *dofs;
  double *wq, *wqd, *wf; /* workspaces n_dofs */
  /* component */
  const vtg_component_ops *ops;
  void *self;
  double rate_max;
  /* optional linearly-implicit correction (component.h, vtg__builder_component_implicit) */
  int (*implicit)(void *self, vtg_context *ctx, const struct vtg_component_eval *ev, const double *inv_mass, double dt,
                  double *qdd);
} vtg__element;

/* Everything the builder collects; moved into the system at build. */
typedef struct vtg__model {
  vtg_context *ctx;
  double gravity;
  size_t n_dof;
  char **dof_name;
  char **dof_unit;
  double *mass;
  double *load;
  size_t cap_dof;
  vtg__body *bodies;
  size_t n_bodies, cap_bodies;
  vtg__block *blocks;
  size_t n_blocks, cap_blocks;
  vtg__marker *markers;
  size_t n_markers, cap_markers;
  vtg__triplet *lin;
  size_t n_lin, cap_lin;
  vtg__triplet *hint;
  size_t n_hint, cap_hint;
  vtg__dense *dense;
  size_t n_dense, cap_dense;
  vtg__element *el;
  size_t n_el, cap_el;
  size_t n_states;
  double *s0;
  size_t cap_s0;
  size_t n_out;
} vtg__model;

struct vtg_system_builder {
  vtg__model m;
  int built;
};

/* compressed sparse rows holding K and C values of the same pattern */
typedef struct vtg__csr {
  size_t n, nnz;
  size_t *rowptr, *col;
  double *k, *c;
} vtg__csr;

/* rank-1 term k g g^T (+ c g g^T) of the reference matrices, g stored at r1_idx/r1_g[off .. off+len) */
typedef struct vtg__rank1 {
  size_t off, len;
  double k, c;
} vtg__rank1;

typedef struct vtg__channel {
  char *name;
  const char *unit; /* points into owned strings */
  int kind;         /* 0 q, 1 qd, 2 qdd, 3 element output */
  size_t index;
} vtg__channel;

struct vtg_system {
  vtg__model m;
  vtg__csr lin;  /* K_lin, C_lin (triplets incl. modal diagonal) */
  /* hot-path split of lin (docs/performance.md): diagonal k, c per DOF, the off-diagonal entries of the rows
   * that have any (lin_rows), and 1/mass */
  double *lin_kd, *lin_cd, *inv_mass;
  size_t *lin_rows, n_lin_rows;
  vtg__csr lin_off; /* rows = lin_rows[0 .. n_lin_rows) */
  /* DOF runs [lo, hi) of the diagonal pass: plain = no load, no diagonal damping, unit mass (the track's rail
   * modes), where f = -k q and qdd = f need neither load, damping, velocity nor 1/mass (docs/performance.md) */
  struct vtg__dof_run {
    size_t lo, hi;
    int plain;
  } *runs;
  size_t n_runs;
  vtg__csr ref;  /* K_ref, C_ref sparse part: lin + hints */
  vtg__rank1 *r1; /* K_ref, C_ref element part: linear elements and bounds of nonlinear elements */
  size_t n_r1, cap_r1;
  size_t *r1_idx;
  double *r1_g;
  size_t n_r1_pool, cap_r1_pool, cap_r1_g;
  double t;
  double *q, *qd, *qdd, *s, *sdot, *out;
  double *f; /* force workspace */
  double *w1, *w2; /* estimate workspaces */
  uint64_t state_version;
  int freq_cached;  /* the reference matrices never change after build: estimate once */
  int bound_cached; /* the same for the Gershgorin bound and the rate alone */
  double freq_est, freq_bound, rate_bound;
  int evaluated;
  vtg__channel *ch;
  size_t n_ch;
  char **ch_strings; /* owned names of DOF/element channels */
  size_t n_ch_strings;
  size_t *ch_sorted;  /* channel indices sorted by name (binary search, duplicate check) */
  size_t *dof_sorted; /* DOF indices sorted by name */
  /* profile.h: seconds per element (evaluate, implicit, commit: 3 n_el), then the whole right-hand side and the
   * elements' loop; NULL until first enabled */
  int prof_on;
  double *prof;
};

/* builder helpers (builder.c) */
int vtg__model_grow(vtg_context *ctx, void **arr, size_t *cap, size_t need, size_t size);
void vtg__model_free(vtg__model *m);
size_t vtg__model_find_dof(const vtg__model *m, const char *name);
size_t vtg__model_find_marker(const vtg__model *m, const char *name);
size_t vtg__model_find_element(const vtg__model *m, const char *name);
int vtg__builder_check(vtg_system_builder *b, const char *fn, const char *name, const char *what);
/* forces of every element added into f, sdot of their states, outputs into out (elements.c) */
int vtg__elements_eval(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                       double *sdot, const char *func);
/* strain energy of the linear springs (elements.c) */
double vtg__elements_energy(const vtg_system *sys, const double *q);
/* stiffness/damping (or their upper bounds) of the elements for K_ref/C_ref as rank-1 terms
 * k g g^T, c g g^T with a sparse g (n entries at idx): calls add(user, n, idx, g, k, c) (elements.c) */
int vtg__elements_reference(const vtg__model *m,
                            int (*add)(void *, size_t, const size_t *, const double *, double, double), void *user);

/* The Gershgorin bound of the highest frequency (rad/s) and the largest relaxation rate (1/s) of
 * vtg_system_frequency_estimate without its power iteration (which costs about 0.15 s on the default case) */
void vtg__system_frequency_bound(vtg_system *sys, double *omega_bound, double *rate_max);
/* Right-hand side at (t, q, qd, s): accelerations qdd, state derivatives sdot, element outputs into
 * sys->out. Allocates nothing. Errors name the time, DOF or element. */
int vtg__system_rhs(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *qdd,
                    double *sdot, const char *func);
/* Total generalized force (no division by the mass) at the given state into f, sdot as above. */
int vtg__system_force(vtg_system *sys, double t, const double *q, const double *qd, const double *s, double *f,
                      double *sdot, const char *func);
/* channel index by name (binary search), VTG__NONE when absent (system.c) */
size_t vtg__system_find_channel_index(const vtg_system *sys, const char *name);
/* Zhai's method, right after vtg__system_rhs at (t, q, qd): the components' linearly-implicit corrections added
 * into qdd (dt: the step; velocity_implicit.c). */
int vtg__system_implicit(vtg_system *sys, double t, const double *q, const double *qd, double dt, double *qdd,
                         const char *func);
/* After an accepted step: call the components' commit hooks. */
int vtg__system_commit(vtg_system *sys, const char *func);
/* y += alpha * (rank-1 element part of K_ref (which 0) or C_ref (1)) x */
void vtg__rank1_mul_add(const vtg_system *sys, int which, const double *x, double *y, double alpha);
/* y += K x (which = 0) or C x (which = 1) for a CSR matrix */
void vtg__csr_mul_add(const vtg__csr *a, int which, const double *x, double *y, double alpha);

#endif
