/* Kahraman & Singh type single-DOF gear pair (J. Sound Vib. 146 (1991) 135-156; parameters of a
 * public reproduction, docs/references.md "Kahraman & Singh (1991)") built from the library's mesh element: time-varying
 * stiffness (fourier model), backlash dead zone, static transmission error, mesh damping. A slow
 * frequency sweep up and down through the primary resonance must show the softening jump: a band
 * below the linear natural frequency where the down-sweep stays on the large-amplitude (contact
 * loss) branch while the up-sweep stays on the small one. Writes the sweep data (gear_ks_sweep.csv
 * in the working directory, or in $VTG_GEAR_FIG_DIR); test_gear_ks_hb.py compares it with an independent
 * harmonic-balance solution of the same equation (the ends of both branches and the RMS along them). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "common.h"

#define NF 221
#define STEPS 64 /* RK4 steps per mesh period */

typedef struct {
  const vtg_gear_mesh *m;
  double rb, me, Fm, Om; /* Om: nominal pinion speed */
} sdof;

/* x = relative displacement along the line of action; the wheel turns at the nominal speed. */
static double accel(const sdof *s, double t, double x, double v, double *dmf, int *contact)
{
  double q[VTG_GEAR_NQ] = {0}, qd[VTG_GEAR_NQ] = {0}, out[VTG_GEAR_NOUT];
  q[VTG_GEAR_Q_PINION_ROT] = s->Om * t + x / s->rb;
  q[VTG_GEAR_Q_WHEEL_ROT] = s->Om * t;
  qd[VTG_GEAR_Q_PINION_ROT] = s->Om + v / s->rb;
  qd[VTG_GEAR_Q_WHEEL_ROT] = s->Om;
  vtg_gear_mesh_evaluate(s->m, q, qd, NULL, out);
  if (dmf) *dmf = out[VTG_GEAR_OUT_DMF];
  if (contact) *contact = (int)out[VTG_GEAR_OUT_CONTACT];
  return (s->Fm - out[VTG_GEAR_OUT_DMF]) / s->me;
}

/* Run ncyc mesh cycles from (x, v, t) at speed Om; record the RMS of x - mean over the last nrec. */
static void dwell(sdof *s, double *t, double *x, double *v, int ncyc, int nrec, double *rms, int *lost)
{
  double Tm = 2 * PI / (16 * s->Om), dt = Tm / STEPS, sum = 0, sum2 = 0;
  long n = 0;
  *lost = 0;
  for (int c = 0; c < ncyc; ++c)
    for (int k = 0; k < STEPS; ++k) {
      double x0 = *x, v0 = *v, tt = *t;
      double a1 = accel(s, tt, x0, v0, NULL, NULL);
      double x2 = x0 + 0.5 * dt * v0, v2 = v0 + 0.5 * dt * a1, a2 = accel(s, tt + 0.5 * dt, x2, v2, NULL, NULL);
      double x3 = x0 + 0.5 * dt * v2, v3 = v0 + 0.5 * dt * a2, a3 = accel(s, tt + 0.5 * dt, x3, v3, NULL, NULL);
      double x4 = x0 + dt * v3, v4 = v0 + dt * a3, a4 = accel(s, tt + dt, x4, v4, NULL, NULL);
      *x = x0 + dt / 6 * (v0 + 2 * v2 + 2 * v3 + v4);
      *v = v0 + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      *t = tt + dt;
      if (c >= ncyc - nrec) {
        int contact;
        accel(s, *t, *x, *v, NULL, &contact);
        if (contact != 1) *lost = 1;
        sum += *x;
        sum2 += *x * *x;
        ++n;
      }
    }
  double mean = sum / n;
  *rms = sqrt(vtg_max(0.0, sum2 / n - mean * mean));
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  /* two equal spur gears, 16 teeth, base radius 0.05 m, I = 0.00115 kg m^2 each -> m_e = 0.23 kg */
  char mn[64], a[64];
  double mnv = 0.1 / (16 * cos(20 * DEG));
  snprintf(mn, sizeof mn, "gear.normal_module=%.17g", mnv);
  snprintf(a, sizeof a, "gear.centre_distance=%.17g", 16 * mnv);
  const char *sets[] = {mn, a, "gear.pinion.teeth=16", "gear.wheel.teeth=16", "gear.helix_mode=given",
                        "gear.helix_angle=0", "gear.face_width=0.02", "gear.pinion.bore_radius=0.01",
                        "gear.wheel.bore_radius=0.01", "gear.pinion.inertia=0.00115", "gear.wheel.inertia=0.00115",
                        "gear.mesh_stiffness_model=fourier", "gear.mesh_stiffness.constant=3.8e8",
                        "gear.mesh_stiffness.fourier_a1=0.2", "gear.mesh_stiffness.fourier_a2=0.1",
                        "gear.mesh_stiffness.fourier_a3=0.05", "gear.backlash=2e-4", "gear.mesh_damping_ratio=0.05",
                        "gear.ste_amplitude=1e-6", NULL};
  vtg_params *p;
  vtg_params_create(ctx, &p);
  for (const char *const *s = sets; *s; ++s)
    if (vtg_params_assign(p, *s)) printf("set %s: %s\n", *s, vtg_context_last_message(ctx));
  vtg_gear_mesh *m = NULL;
  CHECK_STATUS(vtg_gear_mesh_create(ctx, p, &m), VTG_OK, ctx, "Kahraman-Singh mesh element builds");
  vtg_params_destroy(p);
  if (!m) return vtg_test_done();
  const vtg_gear_pair *g = vtg_gear_mesh_pair(m);
  sdof s = {m, get(g, "base_radius_pinion"), get(g, "equivalent_mass"), 0, 0};
  CHECK_NEAR(s.rb, 0.05, 1e-12, "base radius 0.05 m");
  CHECK_NEAR(s.me, 0.23, 1e-9, "equivalent mass 0.23 kg");
  double k = 3.8e8, bc = 1e-4, wn = sqrt(k / s.me);
  s.Fm = 0.1 * k * bc; /* nondimensional mean force 0.1 */
  printf("     natural frequency %.1f Hz, mean force %.0f N, static deflection %.2f um\n", wn / (2 * PI), s.Fm,
         s.Fm / k * 1e6);
  double Om[NF], up[NF], dn[NF];
  int lu[NF], ld[NF];
  for (int i = 0; i < NF; ++i) Om[i] = 0.3 + 1.1 * i / (NF - 1); /* omega_mesh / omega_n */
  double t = 0, x = s.Fm / k, v = 0;
  for (int i = 0; i < NF; ++i) {
    s.Om = Om[i] * wn / 16;
    t = 0;
    dwell(&s, &t, &x, &v, 300, 100, &up[i], &lu[i]);
  }
  for (int i = NF - 1; i >= 0; --i) {
    s.Om = Om[i] * wn / 16;
    t = 0;
    dwell(&s, &t, &x, &v, 300, 100, &dn[i], &ld[i]);
  }
  const char *dir = getenv("VTG_GEAR_FIG_DIR");
  char path[512];
  snprintf(path, sizeof path, "%s/gear_ks_sweep.csv", dir && *dir ? dir : ".");
  FILE *f = fopen(path, "w");
  if (f) {
    fprintf(f, "omega_mesh_over_omega_n,rms_up_over_bc,rms_down_over_bc,contact_loss_up,contact_loss_down\n");
    for (int i = 0; i < NF; ++i) fprintf(f, "%.4f,%.6f,%.6f,%d,%d\n", Om[i], up[i] / bc, dn[i] / bc, lu[i], ld[i]);
    fclose(f);
  }
  CHECK(f != NULL, "sweep data written to %s", path);
  /* hysteresis band */
  int band = 0, ilo = -1, ihi = -1, ipk_dn = 0, ipk_up = 0;
  for (int i = 0; i < NF; ++i) {
    printf("     %.3f  up %.4f  down %.4f  loss %d %d\n", Om[i], up[i] / bc, dn[i] / bc, lu[i], ld[i]);
    if (dn[i] > 1.5 * up[i] || up[i] > 1.5 * dn[i]) {
      ++band;
      if (ilo < 0) ilo = i;
      ihi = i;
    }
    if (dn[i] > dn[ipk_dn]) ipk_dn = i;
    if (up[i] > up[ipk_up]) ipk_up = i;
  }
  CHECK(band >= 2, "sweep up and down differ over %d frequencies (jump phenomenon)", band);
  if (band >= 2) {
    CHECK(Om[ihi] < 1.0, "the multivalued band lies below the linear natural frequency: %.3f .. %.3f (softening)", Om[ilo], Om[ihi]);
    CHECK(dn[ilo] > up[ilo], "in the band the down-sweep is on the large-amplitude branch");
    CHECK(ld[ilo] == 1 && lu[ilo] == 0, "the large-amplitude branch loses contact, the small one does not");
  }
  CHECK(Om[ipk_dn] < 1.0, "down-sweep peak at omega/omega_n = %.3f < 1 (softening)", Om[ipk_dn]);
  CHECK(dn[NF - 1] < 0.5 * dn[ipk_dn] && up[0] < 0.5 * dn[ipk_dn], "off resonance the response is small");
  vtg_gear_mesh_destroy(m);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
