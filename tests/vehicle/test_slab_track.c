/* The motor car with its transmission on the slab track (src/contact/coupling_eval.c). White-box.
 *
 * References: Newton (at the static start on the track deflected by the static wheel loads the eight
 * wheel-rail forces carry the weight; on the smooth track the mean wheel load stays the static one), the
 * torque balance of the drive (mean DMF = T_m / r_b1) and the mesh frequency of the paper (§3.3). The coupling
 * component obeys action = reaction: the vertical forces it puts on the wheelsets and on the rails cancel, and the
 * power of the rail forces at the contact points (rail velocities of vtg_track_rail_eval) equals the power of the
 * generalized forces it adds to the track's modal coordinates. With the
 * German low-disturbance irregularity the run must stay in contact; its RMS figures are printed, not
 * checked (the paper's values are withheld for an independent check of the finished model). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"
#include "vtgear/vtgear.h"
#include "solver/system_impl.h"
#include "vehicle/vehicle_internal.h"
#include "model_fixture.h"

static int build(vtg_context *ctx, const vtg_params *p, double speed, model *m)
{
  return fixture_build(ctx, p, speed, FIXTURE_SLAB_TRACK, 1, m);
}


static const double PI = 3.14159265358979323846;

/* The coupling component alone at the system's state with random track and wheelset velocities: its forces are
 * ADDED to f (f starts at 1), the vertical forces on the wheelsets and the rails cancel (rigid wheelsets) and the
 * generalized power on the track equals the power of the rail forces at the contact points. */
static void check_coupling(vtg_context *ctx, model *m)
{
  vtg_system *sys = m->sys;
  size_t n = vtg_system_dof_count(sys), idx = 0;
  CHECK_STATUS(vtg_system_find_element(sys, "slab_track", &idx), VTG_OK, ctx, "coupling element 'slab_track'");
  CHECK(strcmp(vtg_system_element_kind(sys, idx), "wheel_rail_slab_track") == 0, "the coupling is a solver component");
  const vtg__element *e = &sys->m.el[idx];
  if (e->kind != VTG__EL_COMPONENT) return;
  double *q = calloc(n, sizeof *q), *qd = calloc(n, sizeof *qd), *f = calloc(n, sizeof *f), out[32], time = 0;
  vtg_system_get_state(sys, &time, q, NULL);
  unsigned long long seed = 12345;
  for (size_t i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    qd[i] = 1e-3 * ((double)(seed >> 11) / 9007199254740992.0 - 0.5); /* m/s, rad/s or modal (unit mass) */
    f[i] = 1.0;
  }
  vtg_component_eval ev = {time, n, q, qd, NULL, f, NULL, out};
  CHECK_STATUS(e->ops->eval(e->self, ctx, &ev), VTG_OK, ctx, "coupling component evaluated alone");
  const vtg_wheel_rail_coupling *st = m->wr;
  const size_t first = st->rail.first, nt = st->rail.n;
  double p_gen = 0, p_rail = 0, fz_rail = 0, fz_wheel = 0, scale = 0;
  for (size_t i = 0; i < nt; ++i) p_gen += (f[first + i] - 1.0) * qd[first + i];
  for (int j = 0; j < 4; ++j) {
    const double x = st->ws[j].x0 + st->speed * time + q[st->ws[j].first];
    fz_wheel += f[st->ws[j].first + 2] - 1.0;
    for (int s = 0; s < 2; ++s) {
      double ev8[VTG_TRACK_EVAL_COUNT], o[VTG_CO_N], fy = 0, fz = 0, mx = 0;
      for (int k = 0; k < 2; ++k)
        if (vtg_wheel_rail_contact(st->ws[j].e, s, k, o) == VTG_OK) {
          fy += o[VTG_CO_RAIL_FY];
          fz += o[VTG_CO_RAIL_FZ];
          mx += o[VTG_CO_RAIL_MX];
        }
      vtg_track_rail_eval(st->track, q + first, qd + first, nt, s, x, ev8);
      p_rail += fy * ev8[VTG_TRACK_EVAL_YDOT] + fz * ev8[VTG_TRACK_EVAL_ZDOT] + mx * ev8[VTG_TRACK_EVAL_PHIDOT];
      scale += fabs(fy * ev8[VTG_TRACK_EVAL_YDOT]) + fabs(fz * ev8[VTG_TRACK_EVAL_ZDOT]) +
               fabs(mx * ev8[VTG_TRACK_EVAL_PHIDOT]);
      fz_rail += fz;
    }
  }
  printf("  coupling: rail power %.6g W, generalized %.6g W; vertical on the wheelsets %.1f N, on the rails %.1f N\n",
         p_rail, p_gen, fz_wheel, fz_rail);
  CHECK(scale > 0 && fabs(p_gen - p_rail) <= 1e-9 * scale,
        "power of the rail forces = power of the generalized track forces (%.3g vs %.3g W)", p_gen, p_rail);
  CHECK(fabs(fz_wheel + fz_rail) <= 1e-9 * fabs(fz_rail) && fabs(fz_rail) > 1e5,
        "vertical forces on wheelsets and rails cancel (%.6g + %.6g N)", fz_wheel, fz_rail);
  size_t untouched = 0;
  for (size_t i = 0; i < n; ++i) untouched += f[i] == 1.0;
  CHECK(untouched > 0 && untouched < n, "forces added into f, the car body's DOFs left alone (%zu of %zu)", untouched,
        n);
  free(q);
  free(qd);
  free(f);
}
enum { CH_DMF, CH_N1L, CH_N1R, CH_N4L, CH_BOGZ, CH_BOGY, CH_GBZ, CH_GBY, CH_LCFL, CH_LCFR, CH_PACC, CH_N2L, CH_N2R,
       CH_N3L, CH_N3R, CH_N4R, NCH };

/* static start, then `settle` + `rec` seconds; the window follows the car every 200 steps */
static size_t run(vtg_context *ctx, const vtg_params *p, model *m, double settle, double rec, double *data,
                  size_t cap, double *cpu, int *shifts)
{
  size_t n = vtg_system_dof_count(m->sys);
  double *q = calloc(n, sizeof *q);
  if (fixture_static_start(m, q, NULL)) {
    printf("  start: %s\n", vtg_context_last_message(ctx));
    free(q);
    return 0;
  }
  vtg__vehicle_transmission_start(m->tr, q, n);
  vtg_system_set_state(m->sys, 0.0, q, NULL);
  free(q);
  vtg_integrator *it = NULL;
  if (vtg_integrator_create(ctx, p, m->sys, &it)) {
    printf("  integrator: %s\n", vtg_context_last_message(ctx));
    return 0;
  }
  static const char *const names[NCH] = {"drive1.mesh.dmf_N", "wheel_rail1.left.normal", "wheel_rail1.right.normal",
                                         "wheel_rail4.left.normal", "bogie1.z.acc", "bogie1.y.acc", "gearbox1.z.acc",
                                         "gearbox1.y.acc", "wheel_rail1.left.fx", "wheel_rail1.right.fx",
                                         "drive1.pinion.rot.acc", "wheel_rail2.left.normal", "wheel_rail2.right.normal",
                                         "wheel_rail3.left.normal", "wheel_rail3.right.normal",
                                         "wheel_rail4.right.normal"};
  size_t ch[NCH];
  for (int c = 0; c < NCH; ++c)
    if (vtg_system_find_channel(m->sys, names[c], &ch[c])) {
      printf("  no channel %s\n", names[c]);
      vtg_integrator_destroy(it);
      return 0;
    }
  const double dt = vtg_integrator_dt(it);
  const size_t chunk = 200, ns = (size_t)(settle / dt + 0.5) / chunk, nr = (size_t)(rec / dt + 0.5) / chunk;
  size_t rows = 0;
  *shifts = 0;
  clock_t c0 = clock();
  int rc = VTG_OK;
  for (size_t k = 0; !rc && k < ns + nr; ++k) {
    int sh = 0;
    if ((rc = vtg_wheel_rail_coupling_follow(m->wr, m->sys, &sh))) break;
    *shifts += sh;
    if (k < ns) rc = vtg_integrator_advance(it, chunk, chunk, 0, NULL, NULL, 0, NULL);
    else {
      size_t got = 0;
      if (rows + chunk > cap) break;
      rc = vtg_integrator_advance(it, chunk, 1, NCH, ch, data + rows * NCH, cap - rows, &got);
      rows += got;
    }
  }
  *cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
  if (rc) printf("  run failed: %s\n", vtg_context_last_message(ctx));
  vtg_integrator_destroy(it);
  return rc ? 0 : rows;
}

static double col_mean(const double *d, size_t rows, int c)
{
  double s = 0;
  for (size_t r = 0; r < rows; ++r) s += d[r * NCH + c];
  return s / rows;
}

static double col_rms_dev(const double *d, size_t rows, int c)
{
  double m = col_mean(d, rows, c), s = 0;
  for (size_t r = 0; r < rows; ++r) s += (d[r * NCH + c] - m) * (d[r * NCH + c] - m);
  return sqrt(s / rows);
}

static double col_min(const double *d, size_t rows, int c)
{
  double v = INFINITY;
  for (size_t r = 0; r < rows; ++r)
    if (d[r * NCH + c] < v) v = d[r * NCH + c];
  return v;
}

static double amplitude(const double *x, size_t n, double dt, double f)
{
  double re = 0, im = 0, mean = 0, wsum = 0;
  for (size_t k = 0; k < n; ++k) mean += x[k * NCH];
  mean /= n;
  for (size_t k = 0; k < n; ++k) {
    double w = 0.5 - 0.5 * cos(2 * PI * k / (n - 1));
    re += w * (x[k * NCH] - mean) * cos(2 * PI * f * k * dt);
    im += w * (x[k * NCH] - mean) * sin(2 * PI * f * k * dt);
    wsum += w;
  }
  return 2.0 * sqrt(re * re + im * im) / wsum;
}

int main(void)
{
  vtg_context *ctx = NULL;
  vtg_context_create(&ctx);
  vtg_params *p = NULL;
  vtg_params_create(ctx, &p);
  const double V = 300.0 / 3.6;
  vtg_params_set(p, "solver.dt", 1e-5); /* the track's shear branches need dt <= 1.24e-5 s (docs/track.md) */
  model m;
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "car with transmission on the slab track, 300 km/h");
  if (!m.sys) return vtg_test_done();
  size_t n = vtg_system_dof_count(m.sys);
  printf("  %zu DOFs (track %zu)\n", n, m.wr->rail.n);
  double *q = calloc(n, sizeof *q), *qdd = calloc(n, sizeof *qdd), dz = 0.0;
  CHECK_STATUS(fixture_static_start(&m, q, &dz), VTG_OK, ctx, "static start on the track");
  const double z_rail_static = dz - m.z_static; /* the lowering = rail deflection + contact approach */
  printf("  static rail deflection under the wheels %.3f mm, contact approach %.1f um\n", -1e3 * z_rail_static,
         -1e6 * m.z_static);
  CHECK(z_rail_static < -1e-4 && z_rail_static > -2e-3,
        "static rail deflection under a 64 kN wheel between 0.1 and 2 mm (%.3f mm)", -1e3 * z_rail_static);
  vtg__vehicle_transmission_start(m.tr, q, n);
  vtg_system_set_state(m.sys, 0.0, q, NULL);
  CHECK_STATUS(vtg_system_evaluate(m.sys, qdd), VTG_OK, ctx, "evaluate at the static start");
  double wsum = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      char ch[64];
      size_t idx;
      double v = NAN;
      snprintf(ch, sizeof ch, "wheel_rail%d.%s.fz", j + 1, s == 0 ? "left" : "right");
      if (vtg_system_find_channel(m.sys, ch, &idx) == VTG_OK) vtg_system_sample(m.sys, 1, &idx, &v);
      wsum += v;
    }
  const double weight = 4 * (m.car.statics.wheel_left + m.car.statics.wheel_right);
  CHECK_REL(wsum, weight, 0.01, "at the static start the eight wheel forces on the deflected rails carry the weight");
  check_coupling(ctx, &m);
  free(q);
  free(qdd);
  fixture_destroy(&m);

  /* ---- running on the smooth slab track at 300 km/h */
  const double dt = 1e-5;
  const size_t cap = 60000;
  double *d = malloc(cap * NCH * sizeof *d), cpu = 0;
  int shifts = 0;
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "rebuilt for the smooth-track run");
  size_t rows = m.sys ? run(ctx, p, &m, 0.2, 0.2, d, cap, &cpu, &shifts) : 0;
  printf("  smooth track: %zu rows, %.1f s CPU for 0.4 s, %d window shifts\n", rows, cpu, shifts);
  CHECK(rows == 20000, "0.2 s settling and 0.2 s recorded on the smooth slab track");
  if (rows) {
    double nl = col_mean(d, rows, CH_N1L), nr = col_mean(d, rows, CH_N1R);
    printf("  wheelset 1 mean normal forces %.1f / %.1f N (static %.1f / %.1f N), fluctuation rms %.1f N; bogie acc rms "
           "lat %.4f g vert %.4f g\n", nl, nr, m.car.statics.wheel_left, m.car.statics.wheel_right,
           col_rms_dev(d, rows, CH_N1L), col_rms_dev(d, rows, CH_BOGY) / 9.81, col_rms_dev(d, rows, CH_BOGZ) / 9.81);
    /* Traction shifts load between the axles (torque reactions), so Newton is checked on all eight wheels;
     * 1 %: the 0.2 s window is short against the 1.4 s car-body bounce, whose start transient biases it. */
    static const int nch[8] = {CH_N1L, CH_N1R, CH_N2L, CH_N2R, CH_N3L, CH_N3R, CH_N4L, CH_N4R};
    double ntot = 0.0;
    for (int k = 0; k < 8; ++k) ntot += col_mean(d, rows, nch[k]);
    printf("  mean axle loads %.1f %.1f %.1f %.1f kN\n", (col_mean(d, rows, CH_N1L) + col_mean(d, rows, CH_N1R)) / 1e3,
           (col_mean(d, rows, CH_N2L) + col_mean(d, rows, CH_N2R)) / 1e3,
           (col_mean(d, rows, CH_N3L) + col_mean(d, rows, CH_N3R)) / 1e3,
           (col_mean(d, rows, CH_N4L) + col_mean(d, rows, CH_N4R)) / 1e3);
    CHECK_REL(ntot, 4 * (m.car.statics.wheel_left + m.car.statics.wheel_right), 0.01,
              "smooth track: the mean normal forces of the eight wheels carry the weight");
    CHECK(col_rms_dev(d, rows, CH_BOGY) < 0.01 * 9.81, "smooth track: bogie lateral vibration below 0.01 g rms");
    CHECK(shifts >= 3, "the track window followed the car (%d shifts over %.1f m)", shifts, 0.4 * V);
    CHECK_REL(col_mean(d, rows, CH_DMF), m.tr->mesh_force, 0.01, "mean DMF = T_m / r_b1 on the slab track");
    const double fm = 35.0 * m.tr->drive[0].omega_p / (2 * PI);
    double a_m = amplitude(d + CH_DMF, rows, dt, fm), a_off = amplitude(d + CH_DMF, rows, dt, fm + 173.0);
    printf("  DMF line at %.1f Hz: %.1f N (off-line %.2f N)\n", fm, a_m, a_off);
    CHECK(a_m > 10 * a_off, "the DMF carries the mesh frequency on the slab track");
  }
  fixture_destroy(&m);

  /* ---- German low-disturbance irregularity */
  vtg_params_set_text(p, "track.irregularity.spectrum", "german-low");
  CHECK_STATUS(build(ctx, p, V, &m), VTG_OK, ctx, "the same on the German low-disturbance irregularity");
  if (m.sys) {
    rows = run(ctx, p, &m, 0.2, 0.3, d, cap, &cpu, &shifts);
    CHECK(rows == 30000, "0.2 s settling and 0.3 s recorded with irregularity (%zu rows, %.1f s CPU)", rows, cpu);
    if (rows) {
      const double g = 9.81;
      printf("  irregular track, 300 km/h: bogie acc rms lat %.4f g, vert %.4f g; gearbox acc rms lat %.4f g, vert "
             "%.4f g; pinion ang. acc rms %.0f rad/s^2\n", col_rms_dev(d, rows, CH_BOGY) / g,
             col_rms_dev(d, rows, CH_BOGZ) / g, col_rms_dev(d, rows, CH_GBY) / g, col_rms_dev(d, rows, CH_GBZ) / g,
             col_rms_dev(d, rows, CH_PACC));
      printf("  DMF mean %.1f N, fluctuation rms %.1f N; LCF left mean %.1f N (fluct. %.1f N), right mean %.1f N "
             "(%.1f N); min wheel load %.1f N\n", col_mean(d, rows, CH_DMF), col_rms_dev(d, rows, CH_DMF),
             col_mean(d, rows, CH_LCFL), col_rms_dev(d, rows, CH_LCFL), col_mean(d, rows, CH_LCFR),
             col_rms_dev(d, rows, CH_LCFR), col_min(d, rows, CH_N1L));
      CHECK(col_min(d, rows, CH_N1L) > 0.0 && col_min(d, rows, CH_N1R) > 0.0 && col_min(d, rows, CH_N4L) > 0.0,
            "the wheels stay on the rails on the low-disturbance track");
      CHECK_REL(col_mean(d, rows, CH_DMF), m.tr->mesh_force, 0.02, "mean DMF still T_m / r_b1 (2 %%)");
    }
    fixture_destroy(&m);
  }
  free(d);

  /* ---- error paths */
  vtg_system_builder *bb = NULL;
  vtg_system_builder_create(ctx, p, &bb);
  vtg_wheel_rail_coupling *st = NULL;
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, bb, NULL, 1, V, 0.46, 0.0, &st), VTG_E_INVALID_ARG, ctx, "NULL car");
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, bb, &m.car, 1, -V, 0.46, 0.0, &st), VTG_E_RANGE, ctx, "negative speed");
  CHECK_STATUS(vtg__vehicle_add_coupling(ctx, p, bb, &m.car, 1, V, 0.46, NAN, &st), VTG_E_NONFINITE, ctx, "NaN offset");
  vtg_system_builder_destroy(bb);
  vtg_wheel_rail_coupling_destroy(NULL);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return vtg_test_done();
}
