/* The linearly-implicit creep update of one wheel-rail contact (docs/timestep.md §8).
 *
 * The creep forces are viscous in the slip velocity s = v_wheel - v_rail at the contact (Kalker's linear theory
 * behind Wang et al. eq. 11: F = -f22 s / V), and on the rail side they act on the rail head's small modal mass, so
 * Zhai's explicit update (Zhai 1996, IJNME 39, eq. 2) is stable only for lambda dt < 2 / (1 + 2 phi) with
 * lambda = f22 / (V m_rail). The update here treats that damping implicitly, one contact at a time: a
 * Rosenbrock (linearly-implicit Euler) step in the slip velocity with the local effective mobility of the contact,
 *   (M - h B^T D B) A~ = F   ->   A~ = A + M^-1 B^T dF,   dF = (I - h D W)^-1 h D (B A),   W = B M^-1 B^T
 * (Woodbury identity), where B maps the generalized velocities to the contact's slip velocities, D = dF/ds is the
 * creep law's Jacobian and A = M^-1 F the explicit accelerations. On the fast mode v' = -lambda v this turns the
 * rate into lambda / (1 + lambda h); h is chosen per contact and step so that the rate times dt becomes
 * contact.creep.implicit_target (0.5, half of Zhai's limit for phi = 0.5, the rest left to the pads' damping),
 * h = dt / target - 1 / lambda, and no correction where lambda dt is below the target already. The fixed points are
 * those of the explicit update (dF = 0 when the slip acceleration vanishes), so the quasi-static creep forces are
 * unchanged; the fast relaxation of the slip (time constant 1/lambda, a few microseconds) is slowed to
 * 1/lambda + h, which costs an error of the lateral figures that grows with h, measured about like dt^2 at the
 * default target (docs/timestep.md §8, §9).
 * W keeps the rail side along the lateral tangent only: the rail has no longitudinal coordinate, and the wheelset's
 * own mobility (1/m ~ 5e-4 1/kg against the rail head's 0.1-0.5 1/kg) changes the rate by < 1 %. */
#include <math.h>
#include "contact/contact_internal.h"

void vtg__creep_lin_jacobian(vtg__creep_lin *l, int model, double a, double b, double N, double mu, double G,
                             const double C[4], double xi, double eta, double phi, int nx, int ny, double vref)
{
  /* central differences: the linear law is reproduced exactly, Shen-Hedrick-Elkins' factor is C1 */
  const double d = fmax(1e-8, 1e-3 * hypot(xi, eta));
  double fp[3], fm[3];
  for (int j = 0; j < 2; ++j) {
    vtg__creep(model, a, b, N, mu, G, C, xi + (j == 0 ? d : 0.0), eta + (j == 1 ? d : 0.0), phi, nx, ny, fp);
    vtg__creep(model, a, b, N, mu, G, C, xi - (j == 0 ? d : 0.0), eta - (j == 1 ? d : 0.0), phi, nx, ny, fm);
    l->D[j] = (fp[0] - fm[0]) / (2.0 * d * vref);
    l->D[2 + j] = (fp[1] - fm[1]) / (2.0 * d * vref);
  }
}

void vtg__creep_lin_slip(const vtg__creep_lin *l, const double *ws, const double *rs, const double *ex, double s[2])
{
  const double *r = l->r, *ax = l->axle;
  const double Om = ws[VTG_WS_SPIN];
  const double wx = ws[VTG_WS_ROLL_RATE] + Om * ax[0], wy = Om * ax[1], wz = ws[VTG_WS_YAW_RATE] + Om * ax[2];
  double vw[3] = {ws[VTG_WS_SPEED] + wy * r[2] - wz * r[1], ws[VTG_WS_VY] + wz * r[0] - wx * r[2],
                  ws[VTG_WS_VZ] + wx * r[1] - wy * r[0]};
  if (ex)
    for (int k = 0; k < 3; ++k) vw[k] += ex[k];
  const double wr = rs[VTG_RS_ROLL_RATE];
  const double vr1 = rs[VTG_RS_VY] - wr * l->cz, vr2 = rs[VTG_RS_VZ] + wr * l->cy;
  s[0] = vw[0];
  s[1] = (vw[1] - vr1) * l->e2[1] + (vw[2] - vr2) * l->e2[2];
}

void vtg__creep_lin_correct(const vtg__creep_lin *l, double dt, double target, const double a_s[2], const double R[3],
                            double f[3], double m[3], double rail[3])
{
  for (int k = 0; k < 3; ++k) f[k] = m[k] = rail[k] = 0.0;
  if (!l->active) return;
  const double *D = l->D, *e2 = l->e2, *r = l->r;
  const double g[3] = {e2[1], e2[2], l->cy * e2[2] - l->cz * e2[1]};
  const double w = R[0] * g[0] * g[0] + R[1] * g[1] * g[1] + R[2] * g[2] * g[2];
  /* only as implicit as needed: the contact's rate lambda = -D22 w becomes lambda / (1 + lambda h) <= target / dt */
  const double lambda = -D[3] * w;
  if (!(lambda * dt > target)) return;
  const double h = dt / target - 1.0 / lambda;
  /* (I - h D W) x = h D a_s with W = diag(0, w): upper triangular */
  const double b0 = h * (D[0] * a_s[0] + D[1] * a_s[1]), b1 = h * (D[2] * a_s[0] + D[3] * a_s[1]);
  const double x1 = b1 / (1.0 - h * D[3] * w), x0 = b0 + h * D[1] * w * x1;
  f[0] = x0;
  f[1] = x1 * e2[1];
  f[2] = x1 * e2[2];
  m[0] = r[1] * f[2] - r[2] * f[1];
  m[1] = r[2] * f[0] - r[0] * f[2];
  m[2] = r[0] * f[1] - r[1] * f[0];
  rail[0] = -f[1];
  rail[1] = -f[2];
  rail[2] = l->cy * rail[1] - l->cz * rail[0];
}
