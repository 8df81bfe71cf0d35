/* Hertz normal contact from the relative principal curvatures (docs/contact.md, Normal contact).
 * The ellipse follows from the complete elliptic integrals K(e), E(e) (GSL), solving
 * B/A = [E/(1-e^2) - K]/(K - E) (A < B) for the eccentricity (Timoshenko & Goodier, Theory of Elasticity,
 * §140; the same relation as CONTACT m_hertz.f90). */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include "core/internal.h"
#include "contact/contact_internal.h"

/* ratio(g) = [E/(1-e^2) - K]/(K - E), e^2 = 1 - g^2, g = minor/major axis ratio in (0, 1). This is the
 * ratio larger/smaller curvature (>= 1): the usual statement writes it as A/B for A < B, which is inverted
 * (the expression tends to 1 for e -> 0 and to infinity for e -> 1). */
static int ratio_of_g(double g, double *q, double *K, double *E)
{
  double e = sqrt(1.0 - g * g);
  gsl_sf_result rk, re;
  if (gsl_sf_ellint_Kcomp_e(e, GSL_PREC_DOUBLE, &rk) != GSL_SUCCESS) return VTG_E_NUMERIC;
  if (gsl_sf_ellint_Ecomp_e(e, GSL_PREC_DOUBLE, &re) != GSL_SUCCESS) return VTG_E_NUMERIC;
  *K = rk.val;
  *E = re.val;
  *q = (re.val / (g * g) - rk.val) / (rk.val - re.val);
  return VTG_OK;
}

int vtg__hertz_coeffs(double A, double B, double *mx, double *ny, double *r)
{
  double small = A < B ? A : B, large = A < B ? B : A;
  double q = large / small; /* >= 1 */
  double m, n, K, E;
  if (q < 1.0 + 1e-7) {
    m = n = 1.0; /* circle (m - 1 < 1e-8 here) */
    K = E = M_PI / 2.0;
  } else {
    /* root of f(t) = log ratio(exp t) - log q on t = log g in [log 1e-8, log(1 - 1e-9)]: ratio(g) = B/A
     * (a the major axis along x) falls monotonically from infinity (g -> 0) to 1 (g -> 1); in these
     * variables f is nearly linear, so the Illinois method (bracketing regula falsi) needs ~8 evaluations. */
    double t0 = log(1e-8), t1 = log(1.0 - 1e-9), qv, lq = log(q);
    if (ratio_of_g(exp(t0), &qv, &K, &E)) return VTG_E_NUMERIC;
    double f0 = log(qv) - lq;
    if (ratio_of_g(exp(t1), &qv, &K, &E)) return VTG_E_NUMERIC;
    double f1 = log(qv) - lq;
    if (!(f0 > 0.0 && f1 < 0.0)) return VTG_E_NUMERIC;
    double t = t1;
    int side = 0;
    for (int it = 0; it < 100; ++it) {
      t = (t0 * f1 - t1 * f0) / (f1 - f0);
      if (ratio_of_g(exp(t), &qv, &K, &E)) return VTG_E_NUMERIC;
      double f = log(qv) - lq;
      if (fabs(f) < 1e-14 || t1 - t0 < 1e-14) break;
      if (f > 0.0) {
        t0 = t;
        f0 = f;
        if (side == 1) f1 *= 0.5;
        side = 1;
      } else {
        t1 = t;
        f1 = f;
        if (side == -1) f0 *= 0.5;
        side = -1;
      }
    }
    double g = exp(t);
    if (ratio_of_g(g, &qv, &K, &E)) return VTG_E_NUMERIC;
    m = cbrt(2.0 * E / (M_PI * g * g));
    n = m * g;
  }
  /* the major semi-axis lies along the direction of the smaller curvature */
  if (A <= B) {
    *mx = m;
    *ny = n;
  } else {
    *mx = n;
    *ny = m;
  }
  *r = n * n * K / E;
  return VTG_OK;
}

static int check_curv(vtg_context *ctx, const char *fn, double A, double B)
{
  int rc = vtg__check_positive(ctx, A, fn, "curvature_x");
  if (rc) return rc;
  return vtg__check_positive(ctx, B, fn, "curvature_y");
}

static int check_material(vtg_context *ctx, const char *fn, double young, double poisson)
{
  int rc = vtg__check_positive(ctx, young, fn, "young");
  if (rc) return rc;
  rc = vtg__check_finite(ctx, poisson, fn, "poisson");
  if (rc) return rc;
  if (poisson < 0.0 || poisson >= 0.5)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: 'poisson' must be in [0, 0.5) (got %g)", fn, poisson);
  return VTG_OK;
}

int vtg_hertz_coefficients(vtg_context *ctx, double A, double B, double *m, double *n, double *r)
{
  const char *fn = "vtg_hertz_coefficients";
  VTG__REQUIRE_CTX(ctx);
  if (!m || !n || !r) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL output pointer", fn);
  int rc = check_curv(ctx, fn, A, B);
  if (rc) return rc;
  double mx, ny;
  vtg__gsl_quiet();
  if (vtg__hertz_coeffs(A, B, &mx, &ny, r))
    return vtg__fail(ctx, VTG_E_NUMERIC, "%s: elliptic solve failed for A = %g, B = %g", fn, A, B);
  *m = mx > ny ? mx : ny;
  *n = mx > ny ? ny : mx;
  return VTG_OK;
}

/* Largest semi-axis / relative radius of curvature accepted by vtg_hertz_solve. */
#define HERTZ_SIZE_LIMIT 0.1

int vtg_hertz_solve(vtg_context *ctx, double A, double B, double load, double young, double poisson, double *a,
                    double *b, double *penetration, double *p0)
{
  const char *fn = "vtg_hertz_solve";
  VTG__REQUIRE_CTX(ctx);
  if (!a || !b || !penetration || !p0) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL output pointer", fn);
  int rc = check_curv(ctx, fn, A, B);
  if (!rc) rc = vtg__check_nonnegative(ctx, load, fn, "load");
  if (!rc) rc = check_material(ctx, fn, young, poisson);
  if (rc) return rc;
  double mx, ny, r;
  vtg__gsl_quiet();
  if (vtg__hertz_coeffs(A, B, &mx, &ny, &r))
    return vtg__fail(ctx, VTG_E_NUMERIC, "%s: elliptic solve failed for A = %g, B = %g", fn, A, B);
  double ksum = 2.0 * (1.0 - poisson * poisson) / (M_PI * young); /* k1 + k2 */
  double c = cbrt(3.0 * M_PI * load * ksum / (4.0 * (A + B)));
  *a = mx * c;
  *b = ny * c;
  *penetration = r * pow(3.0 * M_PI * load * ksum / 4.0, 2.0 / 3.0) * cbrt(A + B);
  *p0 = load > 0.0 ? 3.0 * load / (2.0 * M_PI * (*a) * (*b)) : 0.0;
  /* Hertz's half-space assumption: each semi-axis small against the relative radius of curvature along it,
   * 1/(2A) and 1/(2B) (Johnson, Contact Mechanics (1985), §4.1); refused beyond a tenth of it. */
  if (!isfinite(*a) || !isfinite(*b) || !isfinite(*penetration) || !isfinite(*p0) ||
      2.0 * A * (*a) > HERTZ_SIZE_LIMIT || 2.0 * B * (*b) > HERTZ_SIZE_LIMIT)
    return vtg__fail(ctx, VTG_E_RANGE,
                     "%s: load %g N too large for Hertz theory with A = %g, B = %g 1/m: semi-axes a = %g m, b = %g m "
                     "exceed %g of the relative radii of curvature 1/(2A), 1/(2B)",
                     fn, load, A, B, *a, *b, HERTZ_SIZE_LIMIT);
  return VTG_OK;
}

int vtg_hertz_stiffness(vtg_context *ctx, double A, double B, double young, double poisson, double *k)
{
  const char *fn = "vtg_hertz_stiffness";
  VTG__REQUIRE_CTX(ctx);
  if (!k) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL output pointer", fn);
  int rc = check_curv(ctx, fn, A, B);
  if (!rc) rc = check_material(ctx, fn, young, poisson);
  if (rc) return rc;
  double mx, ny, r;
  vtg__gsl_quiet();
  if (vtg__hertz_coeffs(A, B, &mx, &ny, &r))
    return vtg__fail(ctx, VTG_E_NUMERIC, "%s: elliptic solve failed for A = %g, B = %g", fn, A, B);
  double ksum = 2.0 * (1.0 - poisson * poisson) / (M_PI * young);
  /* delta = r (3 pi ksum / 4)^(2/3) (A+B)^(1/3) N^(2/3)  =>  N = k delta^(3/2) */
  *k = 1.0 / (pow(r, 1.5) * (3.0 * M_PI * ksum / 4.0) * sqrt(A + B));
  return VTG_OK;
}

int vtg_hertz_zhai_constant(vtg_context *ctx, double R, int tread, double *G)
{
  const char *fn = "vtg_hertz_zhai_constant";
  VTG__REQUIRE_CTX(ctx);
  if (!G) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: NULL output pointer", fn);
  int rc = vtg__check_positive(ctx, R, fn, "wheel_radius");
  if (rc) return rc;
  if (tread == VTG_ZHAI_TREAD_CONICAL) *G = VTG__ZHAI_CONICAL_A * pow(R, VTG__ZHAI_CONICAL_B);
  else if (tread == VTG_ZHAI_TREAD_WORN) *G = VTG__ZHAI_WORN_A * pow(R, VTG__ZHAI_WORN_B);
  else return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: unknown tread type %d (0 conical, 1 worn)", fn, tread);
  return VTG_OK;
}
