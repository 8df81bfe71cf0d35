/* The wheelset object itself: allocation, the diagonal matrices and convective terms once the modes are known,
 * copy and release. Shared by the built-in model (wheelset.c) and the modal file import (modes_io.c), which both
 * build on this file and not on each other. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "core/internal.h"
#include "wheelset/wheelset_impl.h"

#ifndef M_PI /* strict C11 <math.h> does not define it */
#define M_PI 3.14159265358979323846
#endif

static const char *const point_names[VTG_WHEELSET_NPOINTS] = {"contact_left", "contact_right", "gear",
                                                              "bearing_left", "bearing_right"};
static const char *const rigid_names[6] = {"x", "y", "z", "phi", "beta", "psi"};

const char *vtg_wheelset_point_name(int point)
{
  return point >= 0 && point < VTG_WHEELSET_NPOINTS ? point_names[point] : NULL;
}

void vtg_wheelset_destroy(vtg_wheelset *ws)
{
  if (!ws) return;
  vtg__free(ws->mdiag);
  vtg__free(ws->kdiag);
  vtg__free(ws->ddiag);
  vtg__free(ws->freq);
  vtg__free(ws->P);
  vtg__free(ws->Cv);
  vtg__free(ws->G);
  vtg__free(ws->Kc);
  vtg__free(ws->cf);
  vtg__free(ws->type);
  vtg__free(ws->desc);
  vtg__free(ws->dofname);
  vtg__free(ws);
}

int vtg__ws_alloc(vtg_context *ctx, size_t nm, int want_kc, int want_c, vtg_wheelset **out)
{
  vtg_wheelset *ws = vtg__calloc(ctx, 1, sizeof *ws);
  if (!ws) return VTG_E_NOMEM;
  size_t n = 6 + nm, m1 = nm ? nm : 1;
  ws->ctx = ctx;
  ws->nm = nm;
  ws->n = n;
  ws->mdiag = vtg__calloc(ctx, n, sizeof(double));
  ws->kdiag = vtg__calloc(ctx, n, sizeof(double));
  ws->ddiag = vtg__calloc(ctx, n, sizeof(double));
  ws->freq = vtg__calloc(ctx, m1, sizeof(double));
  ws->P = vtg__calloc(ctx, VTG_WHEELSET_NPOINTS * 6 * n, sizeof(double));
  ws->Cv = vtg__calloc(ctx, VTG_WHEELSET_NPOINTS * 6 * n, sizeof(double));
  ws->G = vtg__calloc(ctx, n * n, sizeof(double));
  ws->type = vtg__calloc(ctx, m1, sizeof *ws->type);
  ws->desc = vtg__calloc(ctx, m1, sizeof *ws->desc);
  ws->dofname = vtg__calloc(ctx, n, sizeof *ws->dofname);
  if (want_kc) ws->Kc = vtg__calloc(ctx, m1 * m1, sizeof(double));
  if (want_c) ws->cf = vtg__calloc(ctx, m1, sizeof(double));
  if (!ws->mdiag || !ws->kdiag || !ws->ddiag || !ws->freq || !ws->P || !ws->Cv || !ws->G || !ws->type || !ws->desc ||
      !ws->dofname || (want_kc && !ws->Kc) || (want_c && !ws->cf)) {
    vtg_wheelset_destroy(ws);
    return VTG_E_NOMEM;
  }
  for (size_t i = 0; i < n; ++i) {
    if (i < 6) snprintf(ws->dofname[i], sizeof ws->dofname[i], "%s", rigid_names[i]);
    else snprintf(ws->dofname[i], sizeof ws->dofname[i], "mode%zu", i - 6);
  }
  *out = ws;
  return VTG_OK;
}

void vtg__ws_finish(vtg_wheelset *ws, double zeta)
{
  size_t n = ws->n;
  for (int i = 0; i < 3; ++i) ws->mdiag[i] = ws->mass_used[0];
  for (int i = 0; i < 3; ++i) ws->mdiag[3 + i] = ws->mass_used[1 + i];
  for (size_t k = 0; k < ws->nm; ++k) {
    double w = 2 * M_PI * ws->freq[k];
    ws->mdiag[6 + k] = 1.0;
    ws->kdiag[6 + k] = w * w;
    ws->ddiag[6 + k] = 2 * zeta * w;
  }
  /* rigid gyroscopic coupling of roll and yaw: Ixx phi'' - Iyy Omega psi' = Mx, Izz psi'' + Iyy Omega phi' = Mz */
  ws->G[3 * n + 5] = -ws->mass_used[2];
  ws->G[5 * n + 3] = ws->mass_used[2];
  ws->G[3 * n + 3] = ws->G[5 * n + 5] = 0.0;
  /* convective velocity (eq. 13, last term) of the small rotations theta at a point on a rigid ring:
   * Omega (u~ . grad) w = Omega theta x (y^ x r_perp), r_perp the radial offset of the point */
  for (int p = 0; p < VTG_WHEELSET_NPOINTS; ++p) {
    double ax = ws->pos[p][2], az = -ws->pos[p][0]; /* y^ x (rx, 0, rz) = (rz, 0, -rx) */
    for (size_t j = 0; j < n; ++j) {
      for (int r = 0; r < 6; ++r) VTG__WS_C(ws, p, r, j) = 0.0;
      if (j < 6 && j != VTG_WHEELSET_PHI && j != VTG_WHEELSET_PSI) continue;
      double tx = VTG__WS_P(ws, p, 3, j), ty = VTG__WS_P(ws, p, 4, j), tz = VTG__WS_P(ws, p, 5, j);
      VTG__WS_C(ws, p, 0, j) = ty * az;
      VTG__WS_C(ws, p, 1, j) = tz * ax - tx * az;
      VTG__WS_C(ws, p, 2, j) = -ty * ax;
    }
  }
}

int vtg__ws_clone(const vtg_wheelset *ws, vtg_wheelset **out)
{
  vtg_wheelset *c = NULL;
  int rc = vtg__ws_alloc(ws->ctx, ws->nm, ws->Kc != NULL, ws->cf != NULL, &c);
  if (rc) return rc;
  size_t n = ws->n, nm = ws->nm, m1 = nm ? nm : 1;
  c->rigid = ws->rigid;
  memcpy(c->mass_used, ws->mass_used, sizeof c->mass_used);
  memcpy(c->mass_model, ws->mass_model, sizeof c->mass_model);
  memcpy(c->pos, ws->pos, sizeof c->pos);
  memcpy(c->mdiag, ws->mdiag, n * sizeof(double));
  memcpy(c->kdiag, ws->kdiag, n * sizeof(double));
  memcpy(c->ddiag, ws->ddiag, n * sizeof(double));
  memcpy(c->freq, ws->freq, m1 * sizeof(double));
  memcpy(c->P, ws->P, VTG_WHEELSET_NPOINTS * 6 * n * sizeof(double));
  memcpy(c->Cv, ws->Cv, VTG_WHEELSET_NPOINTS * 6 * n * sizeof(double));
  memcpy(c->G, ws->G, n * n * sizeof(double));
  if (ws->Kc) memcpy(c->Kc, ws->Kc, m1 * m1 * sizeof(double));
  if (ws->cf) memcpy(c->cf, ws->cf, m1 * sizeof(double));
  memcpy(c->type, ws->type, m1 * sizeof *c->type);
  memcpy(c->desc, ws->desc, m1 * sizeof *c->desc);
  *out = c;
  return VTG_OK;
}
