/* Private structures of the gear subsystem. Never installed. */
#ifndef VTGEAR_SRC_GEAR_INTERNAL_H
#define VTGEAR_SRC_GEAR_INTERNAL_H

#include <stddef.h>
#include "vtgear/gear.h"

/* One gear of the pair (transverse-plane quantities, SI). */
typedef struct {
  int z;
  double x;          /* profile shift coefficient */
  double r;          /* reference radius */
  double rb;         /* base radius */
  double ra;         /* tip radius */
  double rf;         /* root radius */
  double rint;       /* body inner radius (fillet-foundation) */
  double psi_ref;    /* half angular tooth thickness at the reference circle */
  double mass, inertia;
} vtg__gear_wheel;

#define VTG__GEAR_KGRID 401 /* points of the single-pair stiffness over the path of contact */

struct vtg_gear_pair {
  vtg_context *ctx;
  /* design data */
  double mn, alpha_n, b, a, ha, hf, E, nu, rho;
  double beta, beta_b, mt, alpha_t, alpha_wt;
  vtg__gear_wheel g[2]; /* 0 pinion, 1 wheel */
  /* path of contact */
  double pbt;     /* transverse base pitch */
  double T1T2;    /* a sin(alpha_wt): length between the tangent points */
  double T1A;     /* from the pinion tangent point to the start of active contact */
  double g_alpha; /* length of the path of contact */
  double eps_alpha, eps_beta, eps_gamma;
  /* single-pair stiffness per unit width along the path of contact */
  double kgrid[VTG__GEAR_KGRID];
  size_t nslices;
  /* mesh stiffness table over one mesh cycle */
  int model; /* 0 PE, 1 constant, 2 fourier, 3 table */
  size_t ntab;
  double *ktab;
  double k_mean, k_min, k_max;
  double k_iso, c_single_iso;
  double backlash, zeta, m_e, c_mesh;
};

/* Geometry (gear_geometry.c) */
int vtg__gear_geometry(vtg_gear_pair *p, const vtg_params *params);
/* Half angular tooth thickness of gear i at radius r (transverse section). */
double vtg__gear_psi(const vtg__gear_wheel *w, double alpha_t, double r);
/* ISO 6336-1 method B mesh stiffness c_gamma_alpha * b and single stiffness c' * b, N/m. */
void vtg__gear_iso6336(const vtg_gear_pair *p, double *k_mesh, double *k_single);

/* Stiffness (gear_stiffness.c) */
int vtg__gear_pair_stiffness_unit(const vtg_gear_pair *p, double s, double *k, double parts[9]);
int vtg__gear_build_stiffness(vtg_gear_pair *p, const vtg_params *params);
double vtg__gear_k_at(const vtg_gear_pair *p, double pinion_angle);

/* Pair creation without the public wrapper's checks (used by mesh and rig). */
int vtg__gear_pair_make(vtg_context *ctx, const vtg_params *params, vtg_gear_pair **out);

/* Mesh internals (gear_mesh.c): the force law without argument checks (returns the contact state),
 * and the contact bookkeeping of an accepted step. */
int vtg__gear_mesh_force(const vtg_gear_mesh *m, const double q[], const double qd[], double gf[], double out[]);
void vtg__gear_mesh_record(vtg_gear_mesh *m, int contact);
double vtg__gear_mesh_s(const vtg_gear_mesh *m);
double vtg__gear_mesh_h(const vtg_gear_mesh *m);
double vtg__gear_mesh_lp(const vtg_gear_mesh *m); /* housing CG to pinion centre (m) */

#endif
