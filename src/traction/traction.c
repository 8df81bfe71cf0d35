/* Traction characteristic, adhesion, Davis running resistance and the longitudinal dynamics of the
 * acceleration run (include/vtgear/traction.h; equations in docs/vehicle.md §3). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "params/param_def.h"
#include "vtgear/traction.h"

enum { MODEL_FORCE_POWER = 0, MODEL_S18 = 1 };
enum { ADH_S18_DRY = 0, ADH_S18_WET = 1, ADH_CONSTANT = 2, ADH_NONE = 3 };

struct vtg_traction {
  vtg_context *ctx;
  int model;
  double f_max;   /* N, motor car at the rims */
  double power;   /* W */
  double v_base;  /* m/s: end of the constant-force (or linear) region */
  double v2;      /* m/s: s18 start of the 1/v^2 region */
  double level;   /* ratio */
  double n_axles;
  double eta;     /* drive efficiency */
  int adhesion;
  double mu_const;
  double axle_load; /* kg */
  double mass;      /* kg, train share */
  double rho;       /* rotating-mass factor */
  double da, db, dc; /* Davis unit resistance coefficients */
  double grade_force_per_weight; /* sin(atan(i)) */
  double g;
};

static int read_keys(vtg_context *ctx, const vtg_params *p, const char *const *keys, double *vals, size_t n)
{
  for (size_t i = 0; i < n; ++i) {
    int rc = vtg__param_get(p, keys[i], &vals[i]);
    if (rc) return vtg__fail(ctx, rc, "vtg_traction_create: cannot read key '%s'", keys[i]);
  }
  return VTG_OK;
}

int vtg_traction_create(vtg_context *ctx, const vtg_params *params, vtg_traction **out)
{
  static const char *const keys[] = {
    "traction.model", "traction.max_force", "traction.power", "traction.driven_axles", "traction.level",
    "traction.s18.v1", "traction.s18.v2", "traction.efficiency", "traction.adhesion",
    "traction.adhesion_coefficient", "traction.axle_load", "traction.train_mass",
    "traction.rotating_mass_factor", "traction.davis_a", "traction.davis_b", "traction.davis_c",
    "traction.gradient", "core.gravity"};
  enum { NK = sizeof keys / sizeof keys[0] };
  double v[NK];
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, params, "vtg_traction_create", "params");
  if (!rc) rc = vtg__check_ptr(ctx, out, "vtg_traction_create", "out");
  if (rc) return rc;
  if (!ctx) return VTG_E_INVALID_ARG;
  if ((rc = read_keys(ctx, params, keys, v, NK))) return rc;

  vtg_traction t;
  memset(&t, 0, sizeof t);
  t.ctx = ctx;
  t.model = (int)v[0];
  t.f_max = v[1];
  t.power = v[2];
  t.n_axles = v[3];
  t.level = v[4];
  t.v2 = v[6];
  t.eta = v[7];
  t.adhesion = (int)v[8];
  t.mu_const = v[9];
  t.axle_load = v[10];
  t.mass = v[11];
  t.rho = v[12];
  t.da = v[13];
  t.db = v[14];
  t.dc = v[15];
  t.grade_force_per_weight = sin(atan(v[16]));
  t.g = v[17];
  if (!(t.f_max > 0.0))
    return vtg__fail(ctx, VTG_E_RANGE, "vtg_traction_create: traction.max_force must be > 0 (got %g N)", t.f_max);
  if (t.model == MODEL_FORCE_POWER) {
    t.v_base = t.power / t.f_max;
  } else {
    t.v_base = v[5];
    if (!(t.v2 > t.v_base))
      return vtg__fail(ctx, VTG_E_RANGE, "vtg_traction_create: traction.s18.v2 (%g m/s) must exceed traction.s18.v1 (%g m/s)",
                       t.v2, t.v_base);
    if (t.f_max < t.power / t.v_base)
      return vtg__fail(ctx, VTG_E_RANGE,
                       "vtg_traction_create: traction.max_force %g N is below power/s18.v1 = %g N (the s18 force would "
                       "rise with speed)", t.f_max, t.power / t.v_base);
  }
  vtg_traction *h = vtg__calloc(ctx, 1, sizeof *h);
  if (!h) return VTG_E_NOMEM;
  *h = t;
  *out = h;
  return VTG_OK;
}

void vtg_traction_destroy(vtg_traction *tr) { vtg__free(tr); }

/* The highest speed of the characteristic, m/s (1080 km/h, three times the top service speed; the balancing
 * speed is searched below it): beyond, the resistance polynomial and the motor speed are meaningless. */
#define TRACTION_MAX_SPEED 300.0

/* Common argument check for the speed queries: handle and output non-NULL, speed finite, in [0, 300] m/s. */
static int check_speed(const vtg_traction *tr, double speed, const void *out, const char *func)
{
  if (!tr) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(tr->ctx, out, func, "out");
  if (!rc) rc = vtg__check_nonnegative(tr->ctx, speed, func, "speed");
  if (!rc && speed > TRACTION_MAX_SPEED)
    rc = vtg__fail(tr->ctx, VTG_E_RANGE, "%s: speed %g m/s is above %g m/s (%g km/h), the characteristic's range", func,
                   speed, TRACTION_MAX_SPEED, TRACTION_MAX_SPEED * 3.6);
  return rc;
}

/* Characteristic without level and adhesion (N, motor car). force-power: F = F_max for V <= P/F_max,
 * P/V above (docs/vehicle.md §6.0 item 3). s18 (S18 TractionForce.java, converted to SI):
 * F = F_st - (F_st - P/v1) V/v1 for V <= v1; P/V for v1 < V <= v2; (P/v2) (v2/V)^2 above. */
static double characteristic(const vtg_traction *t, double v)
{
  if (t->model == MODEL_FORCE_POWER) return v <= t->v_base ? t->f_max : t->power / v;
  if (v <= t->v_base) {
    double f1 = t->power / t->v_base;
    return t->f_max - (t->f_max - f1) * v / t->v_base;
  }
  if (v <= t->v2) return t->power / v;
  return t->power / t->v2 * (t->v2 / v) * (t->v2 / v);
}

/* S18 CRH2 adhesion, v in km/h: dry 0.25 below 100 km/h, 0.325 - 0.15 v/200
 * above; wet 0.22 and 0.295 - 0.15 v/200. Both are continuous at 100 km/h; clamped at 0. */
static double adhesion_mu(const vtg_traction *t, double v)
{
  double kmh = v * 3.6, mu;
  switch (t->adhesion) {
  case ADH_S18_DRY: mu = kmh < 100.0 ? 0.25 : 0.325 - 0.15 * kmh / 200.0; break;
  case ADH_S18_WET: mu = kmh < 100.0 ? 0.22 : 0.295 - 0.15 * kmh / 200.0; break;
  case ADH_CONSTANT: mu = t->mu_const; break;
  default: return INFINITY;
  }
  return mu > 0.0 ? mu : 0.0;
}

static double resistance(const vtg_traction *t, double v)
{
  double w = t->mass * t->g;
  return w * (t->da + t->db * v + t->dc * v * v) + w * t->grade_force_per_weight;
}

static double axle_force(const vtg_traction *t, double v) { return t->level * characteristic(t, v) / t->n_axles; }

static double accel(const vtg_traction *t, double v)
{
  double fa = axle_force(t, v);
  double lim = adhesion_mu(t, v) * t->axle_load * t->g;
  if (lim < fa) fa = lim;
  return (t->n_axles * fa - resistance(t, v)) / (t->mass * (1.0 + t->rho));
}

int vtg_traction_force(const vtg_traction *tr, double speed, double *force)
{
  int rc = check_speed(tr, speed, force, "vtg_traction_force");
  if (rc) return rc;
  *force = tr->level * characteristic(tr, speed);
  return VTG_OK;
}

int vtg_traction_axle_force(const vtg_traction *tr, double speed, double *force)
{
  int rc = check_speed(tr, speed, force, "vtg_traction_axle_force");
  if (rc) return rc;
  *force = axle_force(tr, speed);
  return VTG_OK;
}

int vtg_traction_wheel_torque(const vtg_traction *tr, double speed, double wheel_radius, double *torque)
{
  int rc = check_speed(tr, speed, torque, "vtg_traction_wheel_torque");
  if (!rc) rc = vtg__check_positive(tr->ctx, wheel_radius, "vtg_traction_wheel_torque", "wheel_radius");
  if (rc) return rc;
  *torque = axle_force(tr, speed) * wheel_radius;
  return VTG_OK;
}

static int check_drive(const vtg_traction *tr, double speed, double r, double i, const void *out, const char *func)
{
  int rc = check_speed(tr, speed, out, func);
  if (!rc) rc = vtg__check_positive(tr->ctx, r, func, "wheel_radius");
  if (!rc) rc = vtg__check_positive(tr->ctx, i, func, "gear_ratio");
  return rc;
}

int vtg_traction_motor_speed(const vtg_traction *tr, double speed, double wheel_radius, double gear_ratio,
                             double *omega)
{
  int rc = check_drive(tr, speed, wheel_radius, gear_ratio, omega, "vtg_traction_motor_speed");
  if (rc) return rc;
  *omega = speed / wheel_radius * gear_ratio;
  return VTG_OK;
}

int vtg_traction_motor_torque(const vtg_traction *tr, double speed, double wheel_radius, double gear_ratio,
                              double *torque)
{
  int rc = check_drive(tr, speed, wheel_radius, gear_ratio, torque, "vtg_traction_motor_torque");
  if (rc) return rc;
  *torque = axle_force(tr, speed) * wheel_radius / (gear_ratio * tr->eta);
  return VTG_OK;
}

int vtg_traction_adhesion_coefficient(const vtg_traction *tr, double speed, double *mu)
{
  int rc = check_speed(tr, speed, mu, "vtg_traction_adhesion_coefficient");
  if (rc) return rc;
  *mu = adhesion_mu(tr, speed);
  return VTG_OK;
}

int vtg_traction_axle_force_limited(const vtg_traction *tr, double speed, double normal_load, double *force)
{
  int rc = check_speed(tr, speed, force, "vtg_traction_axle_force_limited");
  if (!rc) rc = vtg__check_nonnegative(tr->ctx, normal_load, "vtg_traction_axle_force_limited", "normal_load");
  if (rc) return rc;
  double f = axle_force(tr, speed), mu = adhesion_mu(tr, speed);
  if (isfinite(mu) && mu * normal_load < f) f = mu * normal_load;
  *force = f;
  return VTG_OK;
}

int vtg_traction_resistance(const vtg_traction *tr, double speed, double *force)
{
  int rc = check_speed(tr, speed, force, "vtg_traction_resistance");
  if (rc) return rc;
  *force = resistance(tr, speed);
  return VTG_OK;
}

int vtg_traction_acceleration(const vtg_traction *tr, double speed, double *acceleration)
{
  int rc = check_speed(tr, speed, acceleration, "vtg_traction_acceleration");
  if (rc) return rc;
  *acceleration = accel(tr, speed);
  return VTG_OK;
}

int vtg_traction_base_speed(const vtg_traction *tr, double *speed)
{
  if (!tr) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(tr->ctx, speed, "vtg_traction_base_speed", "speed");
  if (rc) return rc;
  *speed = tr->v_base;
  return VTG_OK;
}

int vtg_traction_balance_speed(const vtg_traction *tr, double *speed)
{
  static const char *func = "vtg_traction_balance_speed";
  if (!tr) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(tr->ctx, speed, func, "speed");
  if (rc) return rc;
  double lo = 0.0, hi = TRACTION_MAX_SPEED;
  if (!(accel(tr, lo) > 0.0)) {
    *speed = 0.0;
    return VTG_OK;
  }
  if (accel(tr, hi) > 0.0)
    return vtg__fail(tr->ctx, VTG_E_RANGE, "%s: still accelerating at %g m/s: no balancing speed", func, hi);
  /* a(V) is non-increasing: the force never rises with speed, the resistance never falls. */
  while (hi - lo > 1e-10 * hi) {
    double mid = 0.5 * (lo + hi);
    if (accel(tr, mid) > 0.0) lo = mid;
    else hi = mid;
  }
  *speed = 0.5 * (lo + hi);
  return VTG_OK;
}

/* Speeds where a(V) has a kink: end of the constant-force region, s18 v2, the adhesion law's
 * 100 km/h break and the speed where the adhesion limit starts or stops binding are not all known in
 * closed form, so panels are split at the known breakpoints and made short (64 per interval). */
static size_t breakpoints(const vtg_traction *t, double v0, double v1, double *bp)
{
  double cand[3] = {t->v_base, t->model == MODEL_S18 ? t->v2 : -1.0, 100.0 / 3.6};
  size_t n = 0;
  bp[n++] = v0;
  for (int k = 0; k < 3; ++k) {
    /* insert in order */
    double c = cand[k];
    if (!(c > v0 && c < v1)) continue;
    size_t j = n;
    while (j > 1 && bp[j - 1] > c) {
      bp[j] = bp[j - 1];
      --j;
    }
    bp[j] = c;
    ++n;
  }
  bp[n++] = v1;
  return n;
}

int vtg_traction_accelerate(const vtg_traction *tr, double v0, double v1, double *time_s, double *distance_m)
{
  static const char *func = "vtg_traction_accelerate";
  if (!tr) return VTG_E_INVALID_ARG;
  vtg_context *ctx = tr->ctx;
  int rc = vtg__check_nonnegative(ctx, v0, func, "v0");
  if (!rc) rc = vtg__check_finite(ctx, v1, func, "v1");
  if (rc) return rc;
  if (!(v1 > v0)) return vtg__fail(ctx, VTG_E_RANGE, "%s: v1 (%g m/s) must exceed v0 (%g m/s)", func, v1, v0);
  if (v1 > TRACTION_MAX_SPEED)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: v1 %g m/s is above %g m/s, the characteristic's range", func, v1,
                     TRACTION_MAX_SPEED);
  /* 5-point Gauss-Legendre nodes and weights on [-1, 1] */
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};
  enum { PANELS = 64 };
  double bp[5];
  size_t nb = breakpoints(tr, v0, v1, bp);
  double t = 0.0, s = 0.0;
  for (size_t k = 0; k + 1 < nb; ++k) {
    double h = (bp[k + 1] - bp[k]) / PANELS;
    for (int p = 0; p < PANELS; ++p) {
      double a0 = bp[k] + p * h;
      for (int q = 0; q <= 1; ++q) { /* panel ends: a must stay positive */
        double ve = a0 + q * h, ae = accel(tr, ve);
        if (!(ae > 0.0))
          return vtg__fail(ctx, VTG_E_RANGE,
                           "%s: acceleration %g m/s^2 <= 0 at %g m/s (%.1f km/h): the balancing speed lies below v1 = %g m/s",
                           func, ae, ve, ve * 3.6, v1);
      }
      for (int g = 0; g < 5; ++g) {
        double vq = a0 + 0.5 * h * (xg[g] + 1.0), aq = accel(tr, vq);
        if (!(aq > 0.0))
          return vtg__fail(ctx, VTG_E_RANGE, "%s: acceleration %g m/s^2 <= 0 at %g m/s: the balancing speed lies below v1",
                           func, aq, vq);
        t += 0.5 * h * wg[g] / aq;
        s += 0.5 * h * wg[g] * vq / aq;
      }
    }
  }
  if (time_s) *time_s = t;
  if (distance_m) *distance_m = s;
  return VTG_OK;
}

int vtg_traction_speed_history(const vtg_traction *tr, double v0, double dt, size_t n, double *speed,
                               double *position)
{
  static const char *func = "vtg_traction_speed_history";
  if (!tr) return VTG_E_INVALID_ARG;
  vtg_context *ctx = tr->ctx;
  int rc = vtg__check_ptr(ctx, speed, func, "speed");
  if (!rc) rc = vtg__check_nonnegative(ctx, v0, func, "v0");
  if (!rc) rc = vtg__check_positive(ctx, dt, func, "dt");
  if (rc) return rc;
  if (n == 0) return vtg__fail(ctx, VTG_E_RANGE, "%s: n must be >= 1", func);
  enum { SUB = 16 };
  double v = v0, x = 0.0, h = dt / SUB;
  speed[0] = v;
  if (position) position[0] = x;
  for (size_t i = 1; i < n; ++i) {
    for (int s = 0; s < SUB; ++s) {
      /* RK4 on (x, v); a depends on v only. Speeds below 0 are evaluated at 0 and caught below. */
      double k1 = accel(tr, v);
      double v2 = v + 0.5 * h * k1, k2 = accel(tr, v2 > 0 ? v2 : 0.0);
      double v3 = v + 0.5 * h * k2, k3 = accel(tr, v3 > 0 ? v3 : 0.0);
      double v4 = v + h * k3, k4 = accel(tr, v4 > 0 ? v4 : 0.0);
      x += h * (v + h * (k1 + k2 + k3) / 6.0);
      v += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
      if (v < 0.0)
        return vtg__fail(ctx, VTG_E_RANGE, "%s: the speed becomes negative at t = %g s (resistance exceeds traction "
                         "at standstill)", func, ((double)(i - 1) + (s + 1.0) / SUB) * dt);
    }
    speed[i] = v;
    if (position) position[i] = x;
  }
  return VTG_OK;
}
