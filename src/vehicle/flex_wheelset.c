/* The flexible wheelset (src/wheelset, Wang et al. §2.3, eqs. 9-16) inside the motor car (docs/vehicle.md
 * §5.2): interface markers that follow the elastic modes, and the spin-dependent terms of eq. 16 with the
 * running spin Omega = V / r0 + beta' (the system's beta is the perturbation of the nominal spin, as for the
 * rigid wheelsets). The contact points' elastic motion and loads are the wheel-rail coupling's
 * (src/contact/coupling_flex.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"
#include "vehicle/vehicle_internal.h"
#include "vtgear/elements.h"
#include "vtgear/wheelset.h"

int vtg__vehicle_flex_marker(vtg_system_builder *b, const vtg__vehicle_car *car, int j, int point, const char *name,
                             double rx, double ry, double rz)
{
  const vtg_wheelset *ws = car->flex;
  const size_t n = car->ws_n;
  if (!ws || n > 6 + 256) return VTG_E_INVALID_ARG;
  size_t dofs[6 + 256];
  double g[3 * (6 + 256)], row[6][6 + 256], pos[3];
  int rc = vtg_wheelset_point_position(ws, point, pos);
  for (int c = 0; !rc && c < 6; ++c) rc = vtg_wheelset_point_row(ws, point, c, row[c], n);
  if (rc) return rc;
  const double d[3] = {rx - pos[0], ry - pos[1], rz - pos[2]}; /* marker relative to the interface point */
  size_t m = 0;
  for (size_t k = 0; k < n; ++k) {
    if (k == VTG_WHEELSET_BETA) continue; /* the spin moves no spatial point */
    const double th[3] = {row[3][k], row[4][k], row[5][k]};
    dofs[m] = car->wheelset[j] + k;
    g[3 * m + 0] = row[0][k] + th[1] * d[2] - th[2] * d[1];
    g[3 * m + 1] = row[1][k] + th[2] * d[0] - th[0] * d[2];
    g[3 * m + 2] = row[2][k] + th[0] * d[1] - th[1] * d[0];
    ++m;
  }
  return vtg_system_builder_add_linear_marker(b, name, m, dofs, g);
}

/* ---- spin terms of eq. 16 */
typedef struct {
  const vtg_wheelset *ws;
  size_t n;
  double omega0;
  double *kd, *dd, *qdt, *ft, *rl, *rr; /* n each */
} flex_rotor;

struct vtg__vehicle_flex_rotors {
  flex_rotor r[4];
  size_t *dofs;
};

static int rotor_cb(void *user, double t, size_t n, const double *q, const double *qd, double *force, size_t n_out,
                    double *out)
{
  (void)t;
  flex_rotor *r = user;
  memcpy(r->qdt, qd, n * sizeof *qd);
  r->qdt[VTG_WHEELSET_BETA] += r->omega0;
  /* f_int(q, qd) + K q + D qd = -Omega G qd - Omega^2 Kc q + Omega^2 c: K and D are the modal block's */
  int rc = vtg_wheelset_internal_forces(r->ws, q, r->qdt, n, r->ft);
  if (rc) return rc;
  double tw = 0.0;
  for (size_t i = 0; i < n; ++i) {
    force[i] = r->ft[i] + r->kd[i] * q[i] + r->dd[i] * r->qdt[i];
    tw += (r->rl[i] - r->rr[i]) * q[i];
  }
  if (n_out >= 1) out[0] = tw;
  return 0;
}

void vtg__vehicle_flex_rotors_destroy(vtg__vehicle_flex_rotors *fr)
{
  if (!fr) return;
  for (int j = 0; j < 4; ++j) {
    vtg__free(fr->r[j].kd);
  }
  vtg__free(fr->dofs);
  vtg__free(fr);
}

int vtg__vehicle_add_flex_rotors(vtg_context *ctx, vtg_system_builder *b, const vtg__vehicle_car *car, double omega0,
                                 vtg__vehicle_flex_rotors **out)
{
  static const char *func = "vtg__vehicle_add_flex_rotors";
  *out = NULL;
  if (!car->flex) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: the car has rigid wheelsets", func);
  const size_t n = car->ws_n;
  vtg__vehicle_flex_rotors *fr = vtg__calloc(ctx, 1, sizeof *fr);
  if (!fr) return VTG_E_NOMEM;
  double *K = vtg__calloc(ctx, 2 * n * n, sizeof *K);
  fr->dofs = vtg__calloc(ctx, 4 * n, sizeof *fr->dofs);
  int rc = (!K || !fr->dofs) ? VTG_E_NOMEM : VTG_OK;
  if (!rc) rc = vtg_wheelset_matrices(car->flex, K, K + n * n, NULL, NULL, n);
  for (int j = 0; !rc && j < 4; ++j) {
    flex_rotor *r = &fr->r[j];
    r->ws = car->flex;
    r->n = n;
    r->omega0 = omega0;
    r->kd = vtg__calloc(ctx, 6 * n, sizeof *r->kd);
    if (!r->kd) {
      rc = VTG_E_NOMEM;
      break;
    }
    r->dd = r->kd + n;
    r->qdt = r->kd + 2 * n;
    r->ft = r->kd + 3 * n;
    r->rl = r->kd + 4 * n;
    r->rr = r->kd + 5 * n;
    for (size_t i = 0; i < n; ++i) {
      r->kd[i] = K[i * n + i];
      r->dd[i] = K[n * n + i * n + i];
      fr->dofs[(size_t)j * n + i] = car->wheelset[j] + i;
    }
    if ((rc = vtg_wheelset_point_row(car->flex, VTG_WHEELSET_CONTACT_LEFT, 4, r->rl, n)) ||
        (rc = vtg_wheelset_point_row(car->flex, VTG_WHEELSET_CONTACT_RIGHT, 4, r->rr, n)))
      break;
    char el[48], ch[48];
    snprintf(el, sizeof el, "wheelset%d.rotor", j + 1);
    snprintf(ch, sizeof ch, "wheelset%d.axle_twist", j + 1);
    const char *np[1] = {ch}, *up[1] = {"rad"};
    rc = vtg_system_builder_add_callback(b, el, n, fr->dofs + (size_t)j * n, 1, np, up, rotor_cb, r);
  }
  vtg__free(K);
  if (rc) {
    vtg__vehicle_flex_rotors_destroy(fr);
    return rc;
  }
  *out = fr;
  return VTG_OK;
}
