/* The linearly-implicit creep correction of one contact (src/contact/creep_implicit.c, docs/timestep.md §8) on a
 * closed form: a wheel on a rail head of mass m with the linear creep damper c along the lateral tangent
 * (D = -c I, rail mobility 1/m laterally, contact at the torsion centre). Then
 *   lambda = c / m,   h = dt / target - 1 / lambda,   dF = -h c a / (1 + h lambda)
 * for a lateral slip acceleration a, no correction when lambda dt <= target, and Zhai's velocity update of the
 * corrected rate v' = -lambda v - dF / m decays at a step where the explicit one grows (per-step factor: the larger
 * root of z^2 - (1 - (1 + phi) r) z - phi r = 0 with r = lambda_eff dt = target). */
#include <math.h>
#include <stdio.h>

#include "contact/contact_internal.h"
#include "harness.h"

static double root(double r, double phi)
{
  const double b = 1.0 - (1.0 + phi) * r, d = sqrt(b * b + 4.0 * phi * r);
  return fmax(fabs(0.5 * (b + d)), fabs(0.5 * (b - d)));
}

int main(void)
{
  const double c = 1e5, m = 2.0, lambda = c / m, target = 0.5, phi = 0.5;
  vtg__creep_lin l = {1, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.0, 0.0, {0.0, 1.0, 0.0}, {-c, 0.0, 0.0, -c}};
  const double R[3] = {1.0 / m, 0.0, 0.0}, a_s[2] = {0.0, 3.0};
  double f[3], mo[3], rail[3];
  /* 1. the closed form at lambda dt = 5 */
  const double dt = 5.0 / lambda, h = dt / target - 1.0 / lambda;
  vtg__creep_lin_correct(&l, dt, target, a_s, R, f, mo, rail);
  CHECK_REL(f[1], -h * c * a_s[1] / (1.0 + h * lambda), 1e-12, "dF = -h c a / (1 + h lambda)");
  CHECK(f[0] == 0.0 && f[2] == 0.0, "no longitudinal or vertical part (%g, %g)", f[0], f[2]);
  CHECK_REL(rail[0], -f[1], 1e-15, "the rail takes the opposite force");
  /* 2. below the target nothing changes */
  vtg__creep_lin_correct(&l, 0.9 * target / lambda, target, a_s, R, f, mo, rail);
  CHECK(f[1] == 0.0, "lambda dt = 0.9 x target: no correction (%g)", f[1]);
  /* 3. Zhai's velocity update of the slip velocity of the rail head (wheel fixed) at lambda dt = 5 */
  double v = 1.0, a_prev = 0.0, vp = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double a = -lambda * v; /* explicit acceleration of the slip */
    const double as[2] = {0.0, a};
    vtg__creep_lin_correct(&l, dt, target, as, R, f, mo, rail);
    const double at = a + f[1] / m; /* the corrected acceleration */
    v += k ? ((1.0 + phi) * at - phi * a_prev) * dt : at * dt;
    a_prev = at;
    if (k == 299) vp = v;
  }
  const double g = pow(fabs(v / vp), 0.01);
  CHECK_REL(g, root(target, phi), 1e-9, "per-step factor of the corrected update at lambda dt = 5 = root at rate x dt = target");
  CHECK(g < 1.0 && root(5.0, phi) > 1.0, "decays (%.5f) where the explicit update grows (%.5f)", g, root(5.0, phi));
  return vtg_test_done();
}
