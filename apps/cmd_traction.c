/* vtgear traction [CASE] [--set k=v ...] [--speed-kmh V] [--max-kmh V] [--step-kmh S] [--v0-kmh A] [--v1-kmh B]
 *                 [--wheel-radius R] [--gear-ratio I] [--json] [--out DIR]
 * The traction characteristic, torques, adhesion and resistance against speed, and the acceleration run. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear traction [CASE] [--set key=value ...] [--speed-kmh V] [--max-kmh V] [--step-kmh S]\n"
         "                       [--v0-kmh A] [--v1-kmh B] [--wheel-radius R] [--gear-ratio I] [--json] [--out DIR]\n"
         "  The motor car's traction characteristic (traction.* keys, docs/vehicle.md) against speed: tractive\n"
         "  force of the car and per axle, wheel and motor torque, motor speed, adhesion coefficient, running\n"
         "  resistance of the car's train share and its acceleration; then the acceleration run from v0 to v1.\n"
         "  --speed-kmh V   one speed only (default: a table from 0 to --max-kmh, default 350, every --step-kmh, 25)\n"
         "  --v0-kmh, --v1-kmh  acceleration run (default 0 -> 300 km/h)\n"
         "  --wheel-radius R    rolling radius in m (default: wheelset.wheel.radius when the key exists, else 0.46,\n"
         "                      paper Table 3)\n"
         "  --gear-ratio I      z_gear / z_pinion (default: gear.wheel.teeth / gear.pinion.teeth, else 85/35)\n"
         "  --json   {\"base_speed_m_s\", \"balancing_speed_m_s\" (and _kmh), \"run\": {\"v0_m_s\", \"v1_m_s\" (and _kmh), \"time_s\",\n"
         "           \"distance_m\", \"error\" when not reached}, \"points\": [{\"speed_m_s\", \"speed_kmh\", \"force_N\", \"axle_force_N\", \"wheel_torque_N_m\",\n"
         "           \"motor_speed_rad_s\", \"motor_torque_N_m\", \"adhesion\", \"resistance_N\", \"acceleration_m_s2\"}]}\n"
         "  --out DIR  also writes DIR/traction.csv with the same columns\n");
}

typedef struct {
  double v, f, fa, tw, om, tm, mu, r, a;
} point;

static int eval(const vtg_traction *t, double v, double radius, double ratio, point *p)
{
  int rc;
  p->v = v;
  if ((rc = vtg_traction_force(t, v, &p->f))) return rc;
  if ((rc = vtg_traction_axle_force(t, v, &p->fa))) return rc;
  if ((rc = vtg_traction_wheel_torque(t, v, radius, &p->tw))) return rc;
  if ((rc = vtg_traction_motor_speed(t, v, radius, ratio, &p->om))) return rc;
  if ((rc = vtg_traction_motor_torque(t, v, radius, ratio, &p->tm))) return rc;
  if ((rc = vtg_traction_adhesion_coefficient(t, v, &p->mu))) return rc;
  if ((rc = vtg_traction_resistance(t, v, &p->r))) return rc;
  return vtg_traction_acceleration(t, v, &p->a);
}

typedef struct {
  double one_kmh, max_kmh, step_kmh, v0_kmh, v1_kmh, radius, ratio;
  int run_explicit, one_given, radius_given, ratio_given;
} traction_input;

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c;
  traction_input *in = user;
  const char *a = argv[*i];
  double *target = NULL;
  if (strcmp(a, "--speed-kmh") == 0) target = &in->one_kmh, in->one_given = 1;
  else if (strcmp(a, "--max-kmh") == 0) target = &in->max_kmh;
  else if (strcmp(a, "--step-kmh") == 0) target = &in->step_kmh;
  else if (strcmp(a, "--v0-kmh") == 0) target = &in->v0_kmh, in->run_explicit = 1;
  else if (strcmp(a, "--v1-kmh") == 0) target = &in->v1_kmh, in->run_explicit = 1;
  else if (strcmp(a, "--wheel-radius") == 0) target = &in->radius, in->radius_given = 1;
  else if (strcmp(a, "--gear-ratio") == 0) target = &in->ratio, in->ratio_given = 1;
  else return 0;
  return cli_double_arg(cmd, argc, argv, i, target) ? -1 : 1;
}

/* Wheel radius and gear ratio from the owners' keys when they exist (the traction keys do not hold them); explicit
 * values within what those keys admit (wheelset.wheel.radius; teeth counts of gear.*). 0 or 1 (reported). */
static int radius_and_ratio(const cli_common *c, const char *cmd, traction_input *in)
{
  size_t idx;
  if (!in->radius_given) {
    in->radius = 0.46;
    if (vtg_param_find("wheelset.wheel.radius", &idx) == VTG_OK)
      vtg_params_get(c->params, "wheelset.wheel.radius", &in->radius);
  }
  if (!in->ratio_given) {
    double zp = 0.0, zg = 0.0;
    in->ratio = 85.0 / 35.0;
    if (vtg_param_find("gear.pinion.teeth", &idx) == VTG_OK && vtg_param_find("gear.wheel.teeth", &idx) == VTG_OK &&
        vtg_params_get(c->params, "gear.pinion.teeth", &zp) == VTG_OK &&
        vtg_params_get(c->params, "gear.wheel.teeth", &zg) == VTG_OK && zp > 0.0)
      in->ratio = zg / zp;
  }
  if (in->radius_given && vtg_param_find("wheelset.wheel.radius", &idx) == VTG_OK &&
      !(in->radius >= vtg_param_min(idx) && in->radius <= vtg_param_max(idx)))
    return cli_error(cmd, "--wheel-radius %g m is outside [%g, %g] (the bounds of wheelset.wheel.radius)", in->radius,
                     vtg_param_min(idx), vtg_param_max(idx));
  if (in->ratio_given && vtg_param_find("gear.pinion.teeth", &idx) == VTG_OK) {
    double zmin = vtg_param_min(idx), zmax = vtg_param_max(idx);
    if (vtg_param_find("gear.wheel.teeth", &idx) == VTG_OK) zmax = vtg_param_max(idx);
    if (!(in->ratio >= zmin / zmax && in->ratio <= zmax / zmin))
      return cli_error(cmd, "--gear-ratio %g is outside [%g, %g] (teeth counts of gear.pinion.teeth, gear.wheel.teeth)",
                       in->ratio, zmin / zmax, zmax / zmin);
  }
  return 0;
}

/* The table of points (km/h beside each), every one evaluated before any output. */
typedef struct {
  size_t n;
  point *p;
  double *kmh;
} point_table;

static int eval_points(const vtg_traction *t, const traction_input *in, point_table *tab)
{
  tab->n = in->one_given ? 1 : (size_t)floor(in->max_kmh / in->step_kmh + 1e-9) + 1;
  tab->p = calloc(tab->n, sizeof *tab->p);
  tab->kmh = calloc(tab->n, sizeof *tab->kmh);
  if (!tab->p || !tab->kmh) return VTG_E_NOMEM;
  for (size_t k = 0; k < tab->n; ++k) {
    tab->kmh[k] = in->one_given ? in->one_kmh : k * in->step_kmh; /* a bad --speed-kmh is reported by the library */
    int rc = eval(t, tab->kmh[k] / 3.6, in->radius, in->ratio, &tab->p[k]);
    if (rc) return rc;
  }
  return VTG_OK;
}

static void points_json(json_writer *w, const void *user)
{
  const point_table *tab = user;
  json_array_begin(w);
  for (size_t k = 0; k < tab->n; ++k) {
    const point *p = &tab->p[k];
    json_object_begin(w);
    json_kv_number(w, "speed_m_s", p->v);
    json_kv_number(w, "speed_kmh", tab->kmh[k]);
    json_kv_number(w, "force_N", p->f);
    json_kv_number(w, "axle_force_N", p->fa);
    json_kv_number(w, "wheel_torque_N_m", p->tw);
    json_kv_number(w, "motor_speed_rad_s", p->om);
    json_kv_number(w, "motor_torque_N_m", p->tm);
    json_kv_number_or_null(w, "adhesion", p->mu); /* "none" (infinite) -> null */
    json_kv_number(w, "resistance_N", p->r);
    json_kv_number(w, "acceleration_m_s2", p->a);
    json_object_end(w);
  }
  json_array_end(w);
}

static int write_csv(cli_common *c, const char *cmd, const point_table *tab)
{
  vtg__afile fa;
  FILE *csv = cli_open_table(c, cmd, "traction.csv",
                             "speed_kmh,speed_m_s,force_N,axle_force_N,wheel_torque_N_m,motor_speed_rad_s,"
                             "motor_torque_N_m,adhesion,resistance_N,acceleration_m_s2",
                             &fa);
  if (!csv) return 1;
  for (size_t k = 0; k < tab->n; ++k) {
    const point *p = &tab->p[k];
    fprintf(csv, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", tab->kmh[k], p->v, p->f, p->fa, p->tw, p->om,
            p->tm, p->mu, p->r, p->a);
  }
  return cli_close_out(cmd, &fa);
}

static void print_table(const cli_rows *o, const point_table *tab)
{
  printf("traction characteristic (wheel radius %.4g m, gear ratio %.5g)\n", cli_rows_value(o, "wheel_radius_m"),
         cli_rows_value(o, "gear_ratio"));
  printf("%8s %10s %10s %10s %9s %10s %7s %10s %9s\n", "km/h", "F car kN", "F axle kN", "T_w N m", "motor rpm",
         "T_m N m", "mu", "R kN", "a m/s^2");
  for (size_t k = 0; k < tab->n; ++k) {
    const point *p = &tab->p[k];
    printf("%8.1f %10.3f %10.3f %10.1f %9.0f %10.1f %7.4f %10.3f %9.4f\n", tab->kmh[k], p->f / 1e3, p->fa / 1e3, p->tw,
           p->om * 30.0 / 3.14159265358979323846, p->tm, p->mu, p->r / 1e3, p->a);
  }
  const double vb = cli_rows_value(o, "base_speed_m_s"), vbal = cli_rows_value(o, "balancing_speed_m_s");
  const double v0 = cli_rows_value(o, "v0_kmh"), v1 = cli_rows_value(o, "v1_kmh");
  const char *note = cli_rows_str(o, "error");
  printf("base speed %.2f km/h; balancing speed ", vb * 3.6);
  if (isfinite(vbal)) printf("%.1f km/h\n", vbal * 3.6);
  else printf("none below 1080 km/h\n");
  if (note[0]) printf("acceleration run %.1f -> %.1f km/h not possible: %s\n", v0, v1, note);
  else printf("acceleration run %.1f -> %.1f km/h: %.1f s over %.3f km\n", v0, v1, cli_rows_value(o, "time_s"),
              cli_rows_value(o, "distance_m") / 1e3);
}

int cmd_traction(int argc, char **argv)
{
  static const char *cmd = "traction";
  cli_common c;
  traction_input in = {0.0, 350.0, 25.0, 0.0, 300.0, NAN, NAN, 0, 0, 0, 0};
  vtg_traction *t = NULL;
  point_table tab = {0, NULL, NULL};
  int status = 1;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  if (cli_parse_options(&c, cmd, argc, argv, option, &in, CLI_CASE | CLI_PARSE_STOP)) goto done;
  if (!(in.step_kmh > 0.0) || !(in.max_kmh >= 0.0) || !isfinite(in.max_kmh) || in.max_kmh / in.step_kmh > 1.0e5) {
    cli_error(cmd, "--step-kmh must be > 0, --max-kmh finite and >= 0, at most 1e5 rows (got %g, %g)", in.step_kmh,
              in.max_kmh);
    goto done;
  }
  if (radius_and_ratio(&c, cmd, &in)) goto done;
  int rc = vtg_traction_create(c.ctx, c.params, &t);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto done;
  }
  double vb = 0.0, vbal = NAN, trun = NAN, srun = NAN;
  vtg_traction_base_speed(t, &vb);
  if (vtg_traction_balance_speed(t, &vbal)) vbal = NAN; /* none below 300 m/s: reported as null */
  /* The default run (0 -> 300 km/h) may be impossible for a weak characteristic (e.g. traction.level = 0):
   * then the table is still printed and the run reported as not reached; an explicit run must succeed. */
  char run_note[512] = "";
  rc = vtg_traction_accelerate(t, in.v0_kmh / 3.6, in.v1_kmh / 3.6, &trun, &srun);
  if (rc) {
    if (in.run_explicit) {
      cli_fail(cmd, c.ctx, rc);
      goto done;
    }
    snprintf(run_note, sizeof run_note, "%s", vtg_context_last_message(c.ctx));
    trun = srun = NAN;
  }
  /* a bad --speed-kmh, --wheel-radius or --gear-ratio is reported before any output */
  if ((rc = eval_points(t, &in, &tab))) {
    if (rc == VTG_E_NOMEM) cli_error(cmd, "out of memory for %zu points", tab.n);
    else cli_fail(cmd, c.ctx, rc);
    goto done;
  }
  if (c.out_dir && write_csv(&c, cmd, &tab)) goto done;
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_number(&o, "wheel_radius_m", "m", in.radius);
  cli_rows_number(&o, "gear_ratio", "", in.ratio);
  cli_rows_number(&o, "base_speed_m_s", "m/s", vb);
  cli_rows_number(&o, "base_speed_kmh", "km/h", vb * 3.6); /* the unit the options take, beside SI */
  cli_rows_number_or_null(&o, "balancing_speed_m_s", "m/s", vbal);
  cli_rows_number_or_null(&o, "balancing_speed_kmh", "km/h", vbal * 3.6);
  cli_rows_group(&o, "run");
  cli_rows_number(&o, "v0_m_s", "m/s", in.v0_kmh / 3.6);
  cli_rows_number(&o, "v1_m_s", "m/s", in.v1_kmh / 3.6);
  cli_rows_number(&o, "v0_kmh", "km/h", in.v0_kmh);
  cli_rows_number(&o, "v1_kmh", "km/h", in.v1_kmh);
  cli_rows_number_or_null(&o, "time_s", "s", trun);
  cli_rows_number_or_null(&o, "distance_m", "m", srun);
  if (run_note[0]) cli_rows_text(&o, "error", run_note);
  cli_rows_group(&o, NULL);
  cli_rows_json_fn(&o, "points", points_json, &tab);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, &tab);
  status = 0;
done:
  free(tab.p);
  free(tab.kmh);
  vtg_traction_destroy(t);
  cli_end(&c);
  return status;
}
