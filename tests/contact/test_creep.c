/* Creep: Kalker coefficients (Table E.3 points, interpolation, asymptotes), Shen-Hedrick-Elkins
 * properties, FASTSIM against Kalker's linear theory and against full slip, signs, error paths. */
#include <math.h>
#include <stdio.h>
#include "harness.h"
#include "vtgear/vtgear.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int main(void)
{
  vtg_context *ctx;
  vtg_context_create(&ctx);
  double c[4];
  char what[128];

  /* tabulated points of Kalker's Table E.3 (docs/contact.md, Creep): {a/b, nu, C11, C22, C23} */
  static const double pts[][5] = {
    {0.1, 0.0, 2.51, 2.51, 0.334}, {0.1, 0.5, 4.85, 2.53, 0.731}, {0.5, 0.25, 3.62, 3.01, 0.929},
    {0.8, 0.25, 3.91, 3.41, 1.25}, /* the corrected entry (1.15 in usetab_table.f90 is a typo) */
    {1.0, 0.0, 3.40, 3.40, 1.33}, {1.0, 0.25, 4.12, 3.67, 1.47}, {1.0, 0.5, 5.20, 3.98, 1.63},
    {2.0, 0.25, 5.10, 4.90, 2.62}, /* b/a = 0.5 */
    {1.0 / 0.3, 0.5, 7.34, 7.51, 5.01}, {10.0, 0.0, 10.7, 10.7, 12.2}, {10.0, 0.25, 11.7, 12.8, 14.6}};
  for (size_t i = 0; i < sizeof pts / sizeof pts[0]; ++i) {
    CHECK_STATUS(vtg_kalker_coefficients(ctx, pts[i][0], pts[i][1], c), VTG_OK, ctx, "kalker");
    for (int k = 0; k < 3; ++k) {
      snprintf(what, sizeof what, "Table E.3 a/b = %.4g, nu = %.2g: C%s", pts[i][0], pts[i][1],
               k == 0 ? "11" : k == 1 ? "22" : "23");
      CHECK_REL(c[k], pts[i][2 + k], 1e-9, what);
    }
  }
  /* between points: linear in g = a/b (documented choice): a/b = 0.45, nu = 0 */
  vtg_kalker_coefficients(ctx, 0.45, 0.0, c);
  CHECK_REL(c[0], 0.5 * (2.78 + 2.88), 1e-9, "a/b = 0.45: C11 midway between the rows");
  CHECK_REL(c[2], 0.5 * (0.720 + 0.827), 1e-9, "a/b = 0.45: C23 midway between the rows");
  /* between Poisson ratios: nu = 0.3 against the independent Zhai-style table at nu ~ 0.3 that
   * interpolates Table E.3 linearly in nu (docs/contact.md, Creep): the two interpolations differ most where C
   * depends strongly on nu (C11, C23 at a/b = 0.1: 2.5 %); agreement within 3 % */
  static const double z3[][4] = {{0.1, 3.618, 2.522, 0.5246}, {0.5, 3.862, 3.036, 0.9572}, {1.0, 4.336, 3.732, 1.502},
                                 {2.0, 5.302, 5.032, 2.688}, {10.0, 11.94, 13.44, 15.28}};
  for (size_t i = 0; i < sizeof z3 / sizeof z3[0]; ++i) {
    vtg_kalker_coefficients(ctx, z3[i][0], 0.3, c);
    for (int k = 0; k < 3; ++k) {
      snprintf(what, sizeof what, "nu = 0.3, a/b = %.3g: C%s vs the linear-in-nu table", z3[i][0],
               k == 0 ? "11" : k == 1 ? "22" : "23");
      CHECK_REL(c[k], z3[i][1 + k], 0.03, what);
    }
  }
  /* 1/C quadratic in nu: exact at the nodes, and 1/C(0.125) follows the Lagrange parabola */
  double c0[4], c25[4], c50[4], c125[4];
  vtg_kalker_coefficients(ctx, 0.7, 0.0, c0);
  vtg_kalker_coefficients(ctx, 0.7, 0.25, c25);
  vtg_kalker_coefficients(ctx, 0.7, 0.5, c50);
  vtg_kalker_coefficients(ctx, 0.7, 0.125, c125);
  CHECK_REL(1.0 / c125[0], 0.375 / c0[0] + 0.75 / c25[0] - 0.125 / c50[0], 1e-12, "1/C11 quadratic in nu");
  /* Kalker's asymptotic formulas for a slender ellipse (Kalker 1967, Kalker 1990 §E; as coded in CONTACT; docs/contact.md, Creep): at
   * g = 1e-3 the coefficients are the asymptote plus the table's offset at g = 0.1 faded linearly in g, so the
   * residual is about 1 % of that offset (achieved 1.7e-8 ... 2.4e-3; bounds about 4x) */
  double nu = 0.25;
  vtg_kalker_coefficients(ctx, 1e-3, nu, c);
  CHECK_REL(c[0], M_PI * M_PI / (4 * (1 - nu)), 0.0003, "a/b -> 0: C11 -> pi^2/(4(1-nu))");
  CHECK_REL(c[1], M_PI * M_PI / 4, 0.001, "a/b -> 0: C22 -> pi^2/4");
  double g = 1e-3;
  CHECK_REL(c[2], M_PI * sqrt(g) / (3 * (1 - nu)) * (1 + nu * (log(16 / g) - 5)), 0.01, "a/b -> 0: C23 asymptote");
  vtg_kalker_coefficients(ctx, 1e3, nu, c);
  double L = log(16 / (g * g));
  CHECK_REL(c[0], 2 * M_PI / ((L - 2 * nu) * g) * (1 + (3 - log(4.0)) / (L - 2 * nu)), 5e-05, "b/a -> 0: C11 asymptote");
  CHECK_REL(c[2], 2 * M_PI / (3 * pow(g, 1.5) * ((1 - nu) * L - 2 + 4 * nu)), 1e-07, "b/a -> 0: C23 asymptote");
  CHECK_REL(c[1], 2 * M_PI / g * (1 + (1 - nu) * (3 - log(4.0)) / ((1 - nu) * L + 2 * nu)) / ((1 - nu) * L + 2 * nu), 3e-05,
            "b/a -> 0: C22 asymptote");
  /* the table's edge rows (g = 0.1, both halves, nu = 0, 0.25, 0.5) against the same asymptotic formulas:
   * Kalker's computed values approach his asymptotes (deviations 0.1-6.4 %, largest C23 at a/b = 0.1, nu = 0.5);
   * a transcription error of a digit in an edge row shows here */
  {
    double worst = 0, gg = 0.1, LL = log(16 / (gg * gg));
    for (int i = 0; i < 3; ++i) {
      double v = 0.25 * i, ca[4], cb[4];
      vtg_kalker_coefficients(ctx, gg, v, ca);
      vtg_kalker_coefficients(ctx, 1 / gg, v, cb);
      double as[3] = {M_PI * M_PI / (4 * (1 - v)), M_PI * M_PI / 4,
                      M_PI * sqrt(gg) / (3 * (1 - v)) * (1 + v * (log(16 / gg) - 5))};
      double bs[3] = {2 * M_PI / ((LL - 2 * v) * gg) * (1 + (3 - log(4.0)) / (LL - 2 * v)),
                      2 * M_PI / gg * (1 + (1 - v) * (3 - log(4.0)) / ((1 - v) * LL + 2 * v)) / ((1 - v) * LL + 2 * v),
                      2 * M_PI / (3 * pow(gg, 1.5) * ((1 - v) * LL - 2 + 4 * v))};
      for (int k = 0; k < 3; ++k) worst = vtg_max(worst, vtg_max(fabs(ca[k] / as[k] - 1), fabs(cb[k] / bs[k] - 1)));
    }
    CHECK_LE(worst, 0.08, "Table E.3 at a/b = 0.1 and b/a = 0.1 near Kalker's asymptotes (worst %.1f %%)", 100 * worst);
  }
  double lo[4], hi[4];
  vtg_kalker_coefficients(ctx, 0.1 - 1e-9, nu, lo);
  vtg_kalker_coefficients(ctx, 0.1 + 1e-9, nu, hi);
  CHECK(fabs(lo[0] - hi[0]) < 1e-6 && fabs(lo[2] - hi[2]) < 1e-6, "coefficients continuous at a/b = 0.1");
  vtg_kalker_coefficients(ctx, 10.0 - 1e-7, nu, lo);
  vtg_kalker_coefficients(ctx, 10.0 + 1e-7, nu, hi);
  CHECK(fabs(lo[0] - hi[0]) < 1e-5 && fabs(lo[2] - hi[2]) < 1e-5, "coefficients continuous at a/b = 10");
  vtg_kalker_coefficients(ctx, 1.0, 0.3, c);
  CHECK_REL(c[3], 1.184, 1e-9, "C33(a/b = 1) from the secondary table");

  /* Shen-Hedrick-Elkins: exactly mu N at beta = 3, zero slope there from both sides, linear at 0 */
  double f, f2;
  vtg_creep_she_factor(ctx, 3.0, &f);
  CHECK_NEAR(3.0 * f, 1.0, 1e-15, "SHE: F'(beta = 3) = mu N");
  double h = 1e-6;
  vtg_creep_she_factor(ctx, 3.0 - h, &f);
  vtg_creep_she_factor(ctx, 3.0 - 2 * h, &f2);
  CHECK_NEAR(((3 - h) * f - (3 - 2 * h) * f2) / h, 0.0, 1e-5, "SHE: dF'/dbeta -> 0 at beta = 3-");
  vtg_creep_she_factor(ctx, 3.0 + h, &f);
  CHECK_NEAR((3 + h) * f, 1.0, 1e-15, "SHE: F' = mu N beyond beta = 3");
  vtg_creep_she_factor(ctx, 1e-8, &f);
  CHECK_NEAR(f, 1.0, 1e-8, "SHE: linear (Kalker) for small beta");
  vtg_creep_she_factor(ctx, 1.5, &f);
  CHECK_NEAR(1.5 * f, 1.5 - 1.5 * 1.5 / 3 + 1.5 * 1.5 * 1.5 / 27, 1e-15, "SHE: cubic at beta = 1.5");

  /* creep forces: FASTSIM against Kalker's linear theory at small creepage, for three ellipses (3.1e-4 off,
   * spin 3.6e-4: bounds 1e-3 and 1.5e-3) */
  const double N = 7e4, mu = 0.3, G = 8e10, pn = 0.28;
  double Fl[3], Ff[3], Fs[3];
  static const double ell[][2] = {{6e-3, 6e-3}, {4e-3, 8e-3}, {8e-3, 4e-3}};
  for (int e = 0; e < 3; ++e) {
    double a = ell[e][0], b = ell[e][1];
    vtg_creep_forces(ctx, VTG_CREEP_LINEAR, a, b, N, mu, G, pn, 1e-6, 0, 0, Fl);
    vtg_creep_forces(ctx, VTG_CREEP_FASTSIM, a, b, N, mu, G, pn, 1e-6, 0, 0, Ff);
    snprintf(what, sizeof what, "a/b = %.2g: FASTSIM Fx = Kalker linear at xi = 1e-6", a / b);
    CHECK_REL(Ff[0], Fl[0], 1e-3, what);
    vtg_creep_forces(ctx, VTG_CREEP_LINEAR, a, b, N, mu, G, pn, 0, 1e-6, 0, Fl);
    vtg_creep_forces(ctx, VTG_CREEP_FASTSIM, a, b, N, mu, G, pn, 0, 1e-6, 0, Ff);
    snprintf(what, sizeof what, "a/b = %.2g: FASTSIM Fy = Kalker linear at eta = 1e-6", a / b);
    CHECK_REL(Ff[1], Fl[1], 1e-3, what);
    vtg_creep_forces(ctx, VTG_CREEP_LINEAR, a, b, N, mu, G, pn, 0, 0, 1e-4, Fl);
    vtg_creep_forces(ctx, VTG_CREEP_FASTSIM, a, b, N, mu, G, pn, 0, 0, 1e-4, Ff);
    snprintf(what, sizeof what, "a/b = %.2g: FASTSIM Fy(spin) = Kalker linear at phi = 1e-4 1/m", a / b);
    CHECK_REL(Ff[1], Fl[1], 1.5e-3, what);
    /* full slip at large creepage: |F| -> mu N (FASTSIM 3.6e-4 off: bound 2e-3; SHE within 0.1 %) */
    vtg_creep_forces(ctx, VTG_CREEP_FASTSIM, a, b, N, mu, G, pn, -0.05, 0.02, 0, Ff);
    vtg_creep_forces(ctx, VTG_CREEP_SHE, a, b, N, mu, G, pn, -0.05, 0.02, 0, Fs);
    snprintf(what, sizeof what, "a/b = %.2g: FASTSIM |F| -> mu N at large creepage", a / b);
    CHECK_REL(hypot(Ff[0], Ff[1]), mu * N, 2e-3, what);
    snprintf(what, sizeof what, "a/b = %.2g: SHE |F| = mu N at large creepage", a / b);
    CHECK_REL(hypot(Fs[0], Fs[1]), mu * N, 1e-3, what);
    snprintf(what, sizeof what, "a/b = %.2g: saturated force keeps the creepage direction", a / b);
    CHECK(fabs(atan2(Ff[1], Ff[0]) - atan2(Fs[1], Fs[0])) < 0.05, "%s", what);
  }
  /* SHE at beta = 3 exactly: |F| = mu N */
  {
    double a = 6e-3, b = 6e-3, C[4];
    vtg_kalker_coefficients(ctx, 1.0, pn, C);
    double xi = -3.0 * mu * N / (G * a * b * C[0]);
    vtg_creep_forces(ctx, VTG_CREEP_SHE, a, b, N, mu, G, pn, xi, 0, 0, Fs);
    CHECK_REL(Fs[0], mu * N, 1e-12, "SHE force at beta = 3 equals mu N");
  }
  /* signs: traction (xi < 0) pushes the wheel forward; lateral force opposes eta */
  vtg_creep_forces(ctx, VTG_CREEP_SHE, 6e-3, 5e-3, N, mu, G, pn, -1e-3, 1e-3, 0, Fs);
  CHECK(Fs[0] > 0 && Fs[1] < 0, "signs: xi < 0 gives Fx > 0, eta > 0 gives Fy < 0");
  vtg_creep_forces(ctx, VTG_CREEP_LINEAR, 6e-3, 5e-3, 0.0, mu, G, pn, -1e-3, 0, 0, Fs);
  CHECK(Fs[0] == 0 && Fs[1] == 0 && Fs[2] == 0, "no load, no creep force");

  /* error paths */
  CHECK_STATUS(vtg_kalker_coefficients(ctx, 0.0, 0.3, c), VTG_E_RANGE, ctx, "a/b = 0");
  CHECK_STATUS(vtg_kalker_coefficients(ctx, 1e5, 0.3, c), VTG_E_RANGE, ctx, "a/b too large");
  CHECK_STATUS(vtg_kalker_coefficients(ctx, 1.0, 0.6, c), VTG_E_RANGE, ctx, "nu > 0.5");
  CHECK_STATUS(vtg_kalker_coefficients(ctx, NAN, 0.3, c), VTG_E_NONFINITE, ctx, "NaN a/b");
  CHECK_STATUS(vtg_kalker_coefficients(ctx, 1.0, 0.3, NULL), VTG_E_INVALID_ARG, ctx, "NULL out");
  CHECK_STATUS(vtg_creep_forces(ctx, 9, 6e-3, 6e-3, N, mu, G, pn, 0, 0, 0, Fs), VTG_E_INVALID_ARG, ctx, "unknown model");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, -6e-3, 6e-3, N, mu, G, pn, 0, 0, 0, Fs), VTG_E_RANGE, ctx, "a < 0");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, 6e-3, 6e-3, -N, mu, G, pn, 0, 0, 0, Fs), VTG_E_RANGE, ctx, "negative load");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, 6e-3, 6e-3, N, 0.0, G, pn, 0, 0, 0, Fs), VTG_E_RANGE, ctx, "mu = 0");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, 6e-3, 6e-3, N, mu, G, pn, NAN, 0, 0, Fs), VTG_E_NONFINITE, ctx, "NaN xi");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, 6e-3, 6e-3, N, mu, G, 0.7, 0, 0, 0, Fs), VTG_E_RANGE, ctx, "nu = 0.7");
  CHECK_STATUS(vtg_creep_forces(ctx, 1, 6e-3, 6e-3, N, mu, G, pn, 0, 0, 0, NULL), VTG_E_INVALID_ARG, ctx, "NULL out");
  CHECK_STATUS(vtg_creep_she_factor(ctx, -1.0, &f), VTG_E_RANGE, ctx, "SHE: beta < 0");
  CHECK_STATUS(vtg_creep_she_factor(ctx, 1.0, NULL), VTG_E_INVALID_ARG, ctx, "SHE: NULL");
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
