/* The contact points of a flexible wheelset (src/wheelset, Wang et al. §2.3, eqs. 9-16) in the wheel-rail
 * coupling (docs/vehicle.md §5.2): their elastic motion for the contact element (eq. 13) and the wheel loads
 * back onto the wheelset's coordinates (generalized forces P^T F). */
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "wheelset/wheelset_elastic.h"
#include "vtgear/wheelset.h"

int vtg__flex_contact_init(vtg_context *ctx, vtg__flex_contact *fc, const vtg_wheelset *ws, double omega0, double cgy)
{
  memset(fc, 0, sizeof *fc);
  fc->ws = ws;
  fc->n = vtg_wheelset_dof_count(ws);
  fc->omega0 = omega0;
  fc->cgy = cgy;
  int rc = vtg_wheelset_point_position(ws, VTG_WHEELSET_CONTACT_LEFT, fc->pos[0]);
  if (!rc) rc = vtg_wheelset_point_position(ws, VTG_WHEELSET_CONTACT_RIGHT, fc->pos[1]);
  if (rc) return rc;
  fc->work = vtg__calloc(ctx, 2 * fc->n, sizeof *fc->work);
  return fc->work ? VTG_OK : VTG_E_NOMEM;
}

void vtg__flex_contact_free(vtg__flex_contact *fc)
{
  if (!fc) return;
  vtg__free(fc->work);
  fc->work = NULL;
}

/* the contact points' elastic displacement and velocity at (q, qd), the spin rate shifted by `spin` */
static int contact_motion(vtg__flex_contact *fc, const double *q, const double *qd, double spin, double du[6],
                          double extra[6])
{
  const size_t n = fc->n;
  double *qw = fc->work, *qdw = fc->work + n;
  memcpy(qw, q, n * sizeof *qw);
  memcpy(qdw, qd, n * sizeof *qdw);
  qdw[VTG_WHEELSET_BETA] += spin;
  for (int s = 0; s < 2; ++s) {
    const int pt = s == 0 ? VTG_WHEELSET_CONTACT_LEFT : VTG_WHEELSET_CONTACT_RIGHT;
    /* the full motion minus the rigid part, which the contact element computes itself (incl. the -Omega r0 psi
     * yaw term): one pass per point (docs/performance.md) */
    double d[3], v[3];
    int rc = vtg__wheelset_point_elastic(fc->ws, pt, qw, qdw, n, d, v);
    if (rc) return rc;
    for (int c = 0; c < 3; ++c) {
      du[3 * s + c] = d[c];
      extra[VTG_EXTRA_N * s + c] = v[c];
    }
  }
  return VTG_OK;
}

int vtg__flex_contact_state(vtg__flex_contact *fc, const double *q, const double *qd, double du[6], double extra[6])
{
  /* the running spin enters the convective terms of eq. 13 */
  return contact_motion(fc, q, qd, fc->omega0, du, extra);
}

int vtg__flex_contact_rate(vtg__flex_contact *fc, const double *q, const double *a, double extra[6])
{
  /* the elastic velocity is linear in the velocities at fixed q: with the accelerations in their place and no
   * running spin it is the Jacobian times a */
  double du[6];
  return contact_motion(fc, q, a, 0.0, du, extra);
}

int vtg__flex_contact_forces(const vtg__flex_contact *fc, const double load[12], double *f)
{
  const size_t n = fc->n;
  memset(f, 0, n * sizeof *f);
  for (int s = 0; s < 2; ++s) {
    const int pt = s == 0 ? VTG_WHEELSET_CONTACT_LEFT : VTG_WHEELSET_CONTACT_RIGHT;
    const double *F = load + 6 * s, *Mc = load + 6 * s + 3;
    /* moment about the nominal contact point: M_p = M_c - (r_p - r_c) x F, r_c = (0, -cgy, 0) */
    const double r[3] = {fc->pos[s][0], fc->pos[s][1] + fc->cgy, fc->pos[s][2]};
    const double l[6] = {F[0], F[1], F[2], Mc[0] - (r[1] * F[2] - r[2] * F[1]), Mc[1] - (r[2] * F[0] - r[0] * F[2]),
                         Mc[2] - (r[0] * F[1] - r[1] * F[0])};
    int rc = vtg_wheelset_add_point_load(fc->ws, pt, l, f, n);
    if (rc) return rc;
  }
  return VTG_OK;
}
