/* The traction transmission on the car (src/vehicle/transmission.c) at constant speed on a rigid ideal
 * track. White-box.
 *
 * References: the torque balance of the drive at a steady operating point (mean DMF = T_m / r_b1 on the
 * pinion's base circle; mean longitudinal creep force of an axle = T_m i / r, the lossless transmission of
 * the motor torque; Newton/Euler for the rotating parts), and the mesh kinematics the paper reports at
 * 300 km/h (§3.3): the DMF carries the mesh frequency z1 f_p (about 2451 Hz) and, with a pinion
 * eccentricity, the sidebands f_m +- f_p (f_p about 70 Hz). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"
#include "vtgear/vtgear.h"
#include "vehicle/vehicle_internal.h"
#include "model_fixture.h"

static const double PI = 3.14159265358979323846;

static int build(vtg_context *ctx, const vtg_params *p, double speed, model *m)
{
  return fixture_build(ctx, p, speed, FIXTURE_RIGID_TRACK, 1, m);
}

/* amplitude of the Fourier component of x (n samples, interval dt) at frequency f (Hann window) */
static double amplitude(const double *x, size_t stride, size_t n, double dt, double f)
{
  double re = 0, im = 0, mean = 0, wsum = 0;
  for (size_t k = 0; k < n; ++k) mean += x[k * stride];
  mean /= n;
  for (size_t k = 0; k < n; ++k) {
    double w = 0.5 - 0.5 * cos(2 * PI * k / (n - 1));
    re += w * (x[k * stride] - mean) * cos(2 * PI * f * k * dt);
    im += w * (x[k * stride] - mean) * sin(2 * PI * f * k * dt);
    wsum += w;
  }
  return 2.0 * sqrt(re * re + im * im) / wsum;
}

enum { CH_DMF, CH_LCF_L, CH_LCF_R, CH_PACC, CH_BOGZ, CH_GBZ, NCH };

/* settle, then record `rec` seconds of the channels every step; returns rows or 0 */
static size_t run(vtg_context *ctx, const vtg_params *p, model *m, double settle, double rec, double **data,
                  double *cpu)
{
  size_t n = vtg_system_dof_count(m->sys);
  double q[256];
  if (n > 256) return 0;
  for (size_t i = 0; i < n; ++i) {
    const char *name = vtg_system_dof_name(m->sys, i);
    size_t len = strlen(name);
    q[i] = (len > 2 && strcmp(name + len - 2, ".z") == 0 && strncmp(name, "pinion", 6) != 0) ? m->z_static : 0.0;
  }
  for (int j = 0; j < 4; ++j) q[m->tr->drive[j].dof_pinion_z] = m->z_static;
  vtg__vehicle_transmission_start(m->tr, q, n);
  vtg_system_set_state(m->sys, 0.0, q, NULL);
  vtg_integrator *it = NULL;
  if (vtg_integrator_create(ctx, p, m->sys, &it)) {
    printf("  integrator: %s\n", vtg_context_last_message(ctx));
    return 0;
  }
  const double dt = vtg_integrator_dt(it);
  static const char *const names[NCH] = {"drive1.mesh.dmf_N", "wheel_rail1.left.fx", "wheel_rail1.right.fx",
                                         "drive1.pinion.rot.acc", "bogie1.z.acc", "gearbox1.z.acc"};
  size_t ch[NCH];
  for (int c = 0; c < NCH; ++c)
    if (vtg_system_find_channel(m->sys, names[c], &ch[c])) {
      printf("  no channel %s\n", names[c]);
      vtg_integrator_destroy(it);
      return 0;
    }
  size_t ns = (size_t)(settle / dt + 0.5), nr = (size_t)(rec / dt + 0.5), rows = 0;
  *data = malloc(nr * NCH * sizeof **data);
  clock_t c0 = clock();
  int rc = vtg_integrator_advance(it, ns, ns, 0, NULL, NULL, 0, NULL);
  if (!rc) rc = vtg_integrator_advance(it, nr, 1, NCH, ch, *data, nr, &rows);
  *cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
  if (rc) printf("  run failed: %s\n", vtg_context_last_message(ctx));
  vtg_integrator_destroy(it);
  return rc ? 0 : rows;
}

static void stats(const double *d, size_t rows, int c, double *mean, double *rms, double *mn, double *mx)
{
  double s = 0, s2 = 0;
  *mn = INFINITY;
  *mx = -INFINITY;
  for (size_t r = 0; r < rows; ++r) {
    double v = d[r * NCH + c];
    s += v;
    s2 += v * v;
    if (v < *mn) *mn = v;
    if (v > *mx) *mx = v;
  }
  *mean = s / rows;
  *rms = sqrt(s2 / rows);
}

  /* ---- pinion roll (Table 2): the undamped roll of the pinion on its bearing pair and the mesh line load, against
   * the closed form of a disc on two springs: I = m r^2/4 + m b^2/12 (about a diameter), K = k_b s^2/4 (two
   * bearings of k_b/2 at +-s/2) + k_mean b^2/12 (a uniform line load k/b over the face width b turned by the
   * tilt), f = sqrt(K/I)/(2 pi). Started from the static state with 0.1 mrad of roll, 20 ms at dt = 2e-5 s.
   * Run with the default bearings (95 % of K) and with bearings 10 mm apart (the mesh's 97 %); the mesh moment
   * is also checked on its own at the static start: -k(theta) b^2/12 dphi with k(theta) of the pair. */
static void roll_check(vtg_context *ctx, const vtg_params *p, double V, double dt, double span_set)
{
  model m;
  {
    vtg_params *q0 = NULL;
    vtg_params_copy(p, &q0);
    vtg_params_set(q0, "gear.pinion.bearing_damping", 0.0);
    vtg_params_set(q0, "gear.mesh_damping_ratio", 0.0);
    if (span_set > 0) vtg_params_set(q0, "gear.pinion.bearing_span", span_set);
    CHECK(build(ctx, q0, V, &m) == VTG_OK, "undamped pinion bearings and mesh (bearing span %g m, 0 = default)",
          span_set);
    if (m.sys) {
      vtg_gear_pair *pair = NULL;
      double kb = 0, span = 0, bw = 0, mp = 0, r1 = 0, km = 0;
      vtg_params_get(q0, "gear.pinion.bearing_stiffness", &kb);
      vtg_params_get(q0, "gear.pinion.bearing_span", &span);
      vtg_params_get(q0, "gear.face_width", &bw);
      vtg_gear_pair_create(ctx, q0, &pair);
      vtg_gear_pair_get(pair, "mass_pinion", &mp);
      vtg_gear_pair_get(pair, "reference_radius_pinion", &r1);
      vtg_gear_pair_get(pair, "mesh_stiffness_mean", &km);
      vtg_gear_pair_destroy(pair);
      const double I = mp * r1 * r1 / 4 + mp * bw * bw / 12, K = kb * span * span / 4 + km * bw * bw / 12;
      const double f_ref = sqrt(K / I) / (2 * PI);
      size_t n = vtg_system_dof_count(m.sys), iphi = m.tr->drive[0].dof_pinion_phi;
      double q[256];
      for (size_t i = 0; i < n && n <= 256; ++i) {
        const char *name = vtg_system_dof_name(m.sys, i);
        size_t len = strlen(name);
        q[i] = (len > 2 && strcmp(name + len - 2, ".z") == 0) ? m.z_static : 0.0;
      }
      vtg__vehicle_transmission_start(m.tr, q, n);
      q[iphi] = 1e-4;
      vtg_system_set_state(m.sys, 0.0, q, NULL);
      {
        double qdd[256], mom = NAN, kth = 0;
        size_t ch;
        vtg_system_evaluate(m.sys, qdd);
        if (vtg_system_find_channel(m.sys, "drive1.mesh.roll_moment_N_m", &ch) == VTG_OK) vtg_system_sample(m.sys, 1, &ch, &mom);
        vtg_gear_pair_create(ctx, q0, &pair);
        vtg_gear_pair_mesh_stiffness(pair, q[m.tr->drive[0].dof_pinion_rot], &kth);
        vtg_gear_pair_destroy(pair);
        printf("  mesh roll moment at 0.1 mrad: %.4f N m against -k(theta) b^2/12 dphi = %.4f N m\n", mom,
               -kth * bw * bw / 12 * 1e-4);
        CHECK(fabs(mom / (-kth * bw * bw / 12 * 1e-4) - 1) < 1e-9,
              "the mesh's roll moment is the line load k/b across the face width turned by the tilt");
      }
      /* settle the drive first (0.2 s: the gearbox pitches by mrad after the static start, which would open the
       * mesh), then add the 0.1 mrad of roll to the settled state */
      q[iphi] = 0.0;
      vtg_system_set_state(m.sys, 0.0, q, NULL);
      vtg_integrator *it = NULL;
      int rc = vtg_integrator_create(ctx, q0, m.sys, &it);
      if (!rc) rc = vtg_integrator_advance(it, (size_t)(0.2 / dt + 0.5), 1000000, 0, NULL, NULL, 0, NULL);
      vtg_integrator_destroy(it);
      it = NULL;
      double qd[256], t0 = vtg_system_time(m.sys);
      vtg_system_get_state(m.sys, NULL, q, qd);
      const double phi0 = q[iphi];
      q[iphi] += 1e-4;
      vtg_system_set_state(m.sys, t0, q, qd);
      if (!rc) rc = vtg_integrator_create(ctx, q0, m.sys, &it);
      double t_first = -1, t_last = -1, prev = 1e-4, amp_end = 0;
      size_t ncross = 0, steps = (size_t)(0.02 / dt + 0.5);
      for (size_t k = 1; !rc && k <= steps; ++k) {
        if ((rc = vtg_integrator_step(it))) break;
        vtg_system_get_state(m.sys, NULL, q, NULL);
        const double x = q[iphi] - phi0;
        if (prev < 0 && x >= 0) { /* upward zero crossing, interpolated */
          double t = (k - 1 + (-prev) / (x - prev)) * dt;
          if (t_first < 0) t_first = t;
          else ++ncross;
          t_last = t;
        }
        if (k > steps - steps / 10 && fabs(x) > amp_end) amp_end = fabs(x);
        prev = x;
      }
      vtg_integrator_destroy(it);
      const double f = ncross ? ncross / (t_last - t_first) : 0.0;
      printf("  pinion roll: %.2f Hz against %.2f Hz (I %.4g kg m^2, K %.4g N m/rad: bearings %.4g, mesh %.4g); "
             "amplitude at the end %.3g rad\n", f, f_ref, I, K, kb * span * span / 4, km * bw * bw / 12, amp_end);
      CHECK(rc == VTG_OK && fabs(f / f_ref - 1) < 0.005,
            "pinion roll frequency %.2f Hz = closed form %.2f Hz of the disc on its bearings and the mesh (0.5 %%)", f,
            f_ref);
      CHECK(amp_end > 0.8e-4 && amp_end < 1.2e-4, "undamped roll keeps its amplitude (%.3g rad at the end of 20 ms)",
            amp_end);
      fixture_destroy(&m);
    }
    vtg_params_destroy(q0);
  }
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  vtg_params *p = NULL;
  vtg_params_create(ctx, &p);
  const double V = 300.0 / 3.6, dt = 2e-5;
  vtg_params_set(p, "solver.dt", dt);
  model m;
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "car with transmission on rigid track, 300 km/h");
  if (!m.sys) return vtg_test_done();
  printf("  %zu DOFs; motor torque %.1f N m, axle force %.1f N, static mesh force %.1f N\n", vtg_system_dof_count(m.sys),
         m.tr->motor_torque, m.tr->axle_force, m.tr->mesh_force);
  double *d = NULL, cpu = 0, mean, rms, mn, mx;
  size_t rows = run(ctx, p, &m, 0.3, 0.25, &d, &cpu);
  CHECK(rows == 12500, "0.3 s settling and 0.25 s recorded at every step (%zu rows, %.1f s CPU)", rows, cpu);
  const double fp = m.tr->drive[0].omega_p / (2 * PI), fm = 35.0 * fp;
  if (rows) {
    stats(d, rows, CH_DMF, &mean, &rms, &mn, &mx);
    printf("  DMF mean %.1f N, rms %.1f N, min %.1f N, max %.1f N\n", mean, rms, mn, mx);
    CHECK_REL(mean, m.tr->mesh_force, 0.01, "mean DMF = T_m / r_b1 (torque balance of the pinion)");
    CHECK(mn > 0.0, "no tooth separation under traction without eccentricity (min DMF %.1f N)", mn);
    double l, r, t1, t2;
    stats(d, rows, CH_LCF_L, &l, &rms, &t1, &t2);
    stats(d, rows, CH_LCF_R, &r, &rms, &t1, &t2);
    printf("  LCF mean left %.1f N, right %.1f N (sum %.1f N)\n", l, r, l + r);
    CHECK_REL(l + r, m.tr->axle_force, 0.01, "mean LCF of the axle = T_m i / r (lossless transmission)");
    double a_m = amplitude(d + CH_DMF, NCH, rows, dt, fm), a_off = 0;
    for (int k = -2; k <= 2; ++k)
      if (k) {
        double a = amplitude(d + CH_DMF, NCH, rows, dt, fm + 60.0 * k + 13.0);
        a_off = vtg_max(a_off, a);
      }
    printf("  DMF at f_m = %.1f Hz: %.1f N; largest off-line amplitude nearby %.2f N\n", fm, a_m, a_off);
    CHECK(a_m > 10 * a_off, "the DMF carries the mesh frequency z1 f_p = %.1f Hz (paper: 2451 Hz)", fm);
    stats(d, rows, CH_PACC, &mean, &rms, &mn, &mx);
    printf("  pinion angular acceleration rms %.1f rad/s^2\n", rms);
  }
  free(d);
  fixture_destroy(&m);

  /* ---- pinion eccentricity 100 um (paper §3.3): sidebands f_m +- f_p */
  vtg_params_set(p, "gear.pinion.eccentricity", 1.0e-4);
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "the same with 100 um pinion eccentricity");
  if (m.sys) {
    rows = run(ctx, p, &m, 0.3, 0.25, &d, &cpu);
    CHECK(rows == 12500, "eccentric pinion: 0.3 s settling and 0.25 s recorded at every step (%zu rows)", rows);
    if (rows == 12500) {
      double lo = amplitude(d + CH_DMF, NCH, rows, dt, fm - fp), hi = amplitude(d + CH_DMF, NCH, rows, dt, fm + fp);
      double off = 0;
      static const double frac[4] = {-0.55, -0.3, 0.3, 0.55};
      for (int k = 0; k < 4; ++k) {
        double a = amplitude(d + CH_DMF, NCH, rows, dt, fm + frac[k] * fp);
        off = vtg_max(off, a);
      }
      double a_fp = amplitude(d + CH_DMF, NCH, rows, dt, fp);
      stats(d, rows, CH_DMF, &mean, &rms, &mn, &mx);
      printf("  eccentric pinion: DMF rms %.1f N, max %.1f N; at f_p %.1f N, f_m - f_p %.1f N, f_m + f_p %.1f N, "
             "off-line %.2f N\n", rms, mx, a_fp, lo, hi, off);
      CHECK(lo > 5 * off && hi > 5 * off, "sidebands f_m -+ f_p (%.1f, %.1f Hz) stand out of the DMF spectrum", fm - fp,
            fm + fp);
      CHECK(a_fp > 5 * off, "the DMF carries the pinion rotation frequency f_p = %.1f Hz (paper f2 = 70 Hz)", fp);
    }
    free(d);
    fixture_destroy(&m);
  }

  roll_check(ctx, p, V, dt, 0.0);  /* default bearings: 95 % of K */
  roll_check(ctx, p, V, dt, 0.01); /* bearings 10 mm apart: the mesh gives 97 % of K */

  /* ---- error paths */
  vtg_system_builder *bb = NULL;
  vtg_system_builder_create(ctx, p, &bb);
  vtg__vehicle_transmission *tr = NULL;
  vtg__vehicle_static_inputs in = {1627.0, 0.0, 19.7, 0.38, 0.19, 0.42, 0.7465, NULL};
  CHECK_STATUS(vtg__vehicle_add_transmission(ctx, p, bb, NULL, &in, V, 0.46, 1, &tr), VTG_E_INVALID_ARG, ctx, "NULL car");
  CHECK_STATUS(vtg__vehicle_add_transmission(ctx, p, bb, &m.car, &in, 0.0, 0.46, 1, &tr), VTG_E_RANGE, ctx, "zero speed");
  CHECK_STATUS(vtg__vehicle_add_transmission(ctx, p, bb, &m.car, &in, V, NAN, 1, &tr), VTG_E_NONFINITE, ctx,
               "NaN wheel radius");
  vtg_system_builder_destroy(bb);
  vtg__vehicle_transmission_destroy(NULL);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
