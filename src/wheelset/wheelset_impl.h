/* Private: the wheelset object (wheelset_object.c), built by wheelset.c (built-in model, runtime) and by
 * modes_io.c (file import/export); modes_io.c builds on the object only, wheelset.c on both. Never installed. */
#ifndef VTGEAR_SRC_WHEELSET_IMPL_H
#define VTGEAR_SRC_WHEELSET_IMPL_H

#include <stddef.h>
#include "vtgear/wheelset.h"

#define VTG__WS_TYPE_MAX 24
#define VTG__WS_DESC_MAX 112

struct vtg_wheelset {
  vtg_context *ctx;
  int rigid;
  size_t nm, n;            /* elastic modes, coordinates (6 + nm) */
  double mass_used[4];     /* m, Ixx, Iyy, Izz in the equations */
  double mass_model[5];    /* m, Ixx, Iyy, Izz, y_com of the FE model or file */
  double pos[VTG_WHEELSET_NPOINTS][3]; /* interface points relative to the centre of mass */
  double *mdiag;           /* n */
  double *kdiag, *ddiag;   /* n: omega^2 and 2 zeta omega (0 for the rigid coordinates) */
  double *freq;            /* nm, Hz */
  double *P;               /* [point][6][n]: point motion per unit coordinate */
  double *Cv;              /* [point][6][n]: convective velocity per unit coordinate and rad/s */
  double *G;               /* n x n gyroscopic per rad/s */
  double *Kc;              /* nm x nm (A - C) per (rad/s)^2, NULL when zero */
  double *cf;              /* nm, NULL when zero */
  char (*type)[VTG__WS_TYPE_MAX];
  char (*desc)[VTG__WS_DESC_MAX];
  char (*dofname)[32];
};

#define VTG__WS_P(ws, p, r, j) ((ws)->P[((size_t)(p) * 6 + (size_t)(r)) * (ws)->n + (size_t)(j)])
#define VTG__WS_C(ws, p, r, j) ((ws)->Cv[((size_t)(p) * 6 + (size_t)(r)) * (ws)->n + (size_t)(j)])

/* Allocate the arrays of a wheelset with nm modes (zeroed); names the DOFs. */
int vtg__ws_alloc(vtg_context *ctx, size_t nm, int want_kc, int want_c, vtg_wheelset **out);

/* Fill M, K, D diagonals from mass_used, freq and the damping ratio; set the rigid gyroscopic block
 * G[phi][psi] = -Iyy; compute the convective matrix from P and the point positions. */
void vtg__ws_finish(vtg_wheelset *ws, double zeta);

/* f += -Omega G qd - Omega^2 (A - C) q_e + Omega^2 c (Omega = qd[beta]); no checks, no allocation. */
void vtg__ws_add_spin_forces(const vtg_wheelset *ws, const double *q, const double *qd, double *f);

/* A deep copy (same context). */
int vtg__ws_clone(const vtg_wheelset *ws, vtg_wheelset **out);

#endif
