/* vtgear gear-rig: motor -> coupling -> gear pair -> wheelset inertia at a steady operating point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "core/numerics.h"
#include "rows.h"
#include "run_output.h"

#define PI 3.14159265358979323846

static void help(void)
{
  printf("usage: vtgear gear-rig [CASE] [--speed-kmh V] [--pinion-eccentricity M] [--gear-eccentricity M]\n"
         "                       [--duration S] [--out DIR] [--json] [--quiet] [--set key=value ...]\n"
         "  Runs the transmission rig: motor rotor -> flexible coupling -> pinion on bearings -> helical gear\n"
         "  pair (time-varying mesh stiffness, backlash, eccentricity) -> gear wheel and wheelset inertia with\n"
         "  a resisting torque that balances the motor torque at the operating speed. The speed is the train\n"
         "  speed on wheels of radius wheelset.wheel.radius (0.46 m); the motor torque is the vehicle's traction\n"
         "  characteristic at that speed (traction.* keys, see `vtgear traction`) unless gear.rig.motor_torque > 0.\n"
         "  Recording starts after gear.rig.settle seconds.\n"
         "  --speed-kmh V            train speed, km/h (sets gear.rig.speed; default 300)\n"
         "  --pinion-eccentricity M  pinion eccentricity, m (sets gear.pinion.eccentricity)\n"
         "  --gear-eccentricity M    gear-wheel eccentricity, m (sets gear.wheel.eccentricity)\n"
         "  --duration S             recorded duration, s (sets gear.rig.duration)\n"
         "  --out DIR                writes DIR/channels.csv (time_s, dmf_N, dte_m, ..., one row per sample) and\n"
         "                           DIR/dmf_spectrum.csv (Hann amplitude spectrum of the DMF, signal subsystem)\n"
         "  --json                   summary: operating point, rms/max/min of the DMF and accelerations,\n"
         "                           DMF amplitudes at f_m, f_m +- f_pinion, f_m +- f_gear, the 12 largest\n"
         "                           spectrum lines (dmf_peaks), separations\n");
}

/* Single-frequency amplitude (Hann window, amplitude-corrected) of x sampled at fs. */
static double amplitude_at(const double *x, size_t stride, size_t n, double fs, double f, double mean)
{
  double re = 0, im = 0, wsum = 0;
  for (size_t i = 0; i < n; ++i) {
    double w = 0.5 - 0.5 * cos(2 * PI * i / (double)(n - 1));
    double ph = 2 * PI * f * i / fs;
    double v = (x[i * stride] - mean) * w;
    re += v * cos(ph);
    im -= v * sin(ph);
    wsum += w;
  }
  return 2.0 * sqrt(re * re + im * im) / wsum;
}

/* Largest single-frequency amplitude within f0 +- df (1 Hz steps). */
static double peak_near(const double *x, size_t stride, size_t n, double fs, double f0, double df, double mean)
{
  double best = 0;
  for (double f = f0 - df; f <= f0 + df + 1e-9; f += 1.0) {
    double a = amplitude_at(x, stride, n, fs, f, mean);
    if (a > best) best = a;
  }
  return best;
}

/* One channel's statistics over the recorded rows (the library's column statistics, src/core/numerics.h). */
typedef struct {
  double mean, rms, ac, max, min; /* ac: RMS about the mean */
} channel_stats;

static channel_stats stats(const double *d, size_t col, size_t rows)
{
  vtg__stats st;
  vtg__stats_strided(d + col, rows, VTG_GEAR_RIG_NCHAN, &st);
  channel_stats c;
  c.mean = vtg__stats_mean(&st);
  c.rms = vtg__stats_rms(&st);
  double var = vtg__stats_mean_square(&st) - c.mean * c.mean;
  c.ac = var > 0 ? sqrt(var) : 0;
  c.max = st.max;
  c.min = st.min;
  return c;
}

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)user;
  static const struct {
    const char *flag, *key;
  } opt[] = {{"--speed-kmh", "gear.rig.speed"}, /* km/h to m/s */
             {"--pinion-eccentricity", "gear.pinion.eccentricity"},
             {"--gear-eccentricity", "gear.wheel.eccentricity"},
             {"--duration", "gear.rig.duration"}};
  for (size_t k = 0; k < sizeof opt / sizeof opt[0]; ++k)
    if (strcmp(argv[*i], opt[k].flag) == 0) {
      double v;
      if (cli_double_arg(cmd, argc, argv, i, &v)) return -1;
      return cli_set(c, cmd, opt[k].key, k == 0 ? v / 3.6 : v) ? -1 : 1;
    }
  return 0;
}

/* Build and run the rig; *data (rows x VTG_GEAR_RIG_NCHAN) is the caller's to free. 0 or 1 (reported). */
static int run_rig(cli_common *c, const char *cmd, vtg_gear_rig **rig, double **data, size_t *rows)
{
  int rc = vtg_gear_rig_create(c->ctx, c->params, rig);
  if (rc) return cli_fail(cmd, c->ctx, rc);
  *rows = 0;
  vtg_gear_rig_rows(*rig, rows);
  *data = malloc(*rows * VTG_GEAR_RIG_NCHAN * sizeof **data);
  if (!*data) return cli_error(cmd, "out of memory for %zu rows", *rows);
  if ((rc = vtg_gear_rig_run(*rig, *data, *rows * VTG_GEAR_RIG_NCHAN))) return cli_fail(cmd, c->ctx, rc);
  return 0;
}

/* DIR/channels.csv in the one layout of docs/outputs.md: t counted from the end of the settling, gear.rig.settle */
static int write_channels(cli_common *c, const char *cmd, const double *data, size_t rows)
{
  if (cli_make_out_dir(c, cmd)) return 1;
  const char *names[VTG_GEAR_RIG_NCHAN], *units[VTG_GEAR_RIG_NCHAN];
  for (size_t j = 0; j < VTG_GEAR_RIG_NCHAN; ++j) {
    names[j] = vtg_gear_rig_channel_name(j);
    units[j] = vtg_gear_rig_channel_unit(j);
  }
  double settle = 0, rate = 1;
  vtg_params_get(c->params, "gear.rig.settle", &settle);
  vtg_params_get(c->params, "gear.rig.sample_rate", &rate);
  char path[4096];
  snprintf(path, sizeof path, "%s/channels.csv", c->out_dir);
  const double t0 = rows ? data[VTG_GEAR_RIG_TIME] - settle : 0.0;
  const double last = rows ? data[(rows - 1) * VTG_GEAR_RIG_NCHAN + VTG_GEAR_RIG_TIME] - settle : 0.0;
  const double interval = rows > 1 ? (last - t0) / (double)(rows - 1) : 1.0 / rate;
  return output_channels(cmd, path, VTG_FORMAT_CSV, c->params, rows, VTG_GEAR_RIG_NCHAN, data, names, units, t0,
                         interval, 0, NULL, NULL);
}

/* The DMF amplitude spectrum (signal subsystem: Hann window, coherent gain corrected) and its 12 largest lines. */
typedef struct {
  size_t n, peaks[12], npk;
  double *f, *a;
  int status; /* 0, or the status of vtg_signal_amplitude_spectrum (no spectrum) */
} dmf_spectrum;

static int spectrum(cli_common *c, const char *cmd, const double *data, size_t rows, double fs, double mean,
                    dmf_spectrum *sp)
{
  sp->n = vtg_signal_spectrum_size(rows);
  sp->npk = 0;
  double *col = malloc(rows * sizeof *col);
  sp->f = malloc(sp->n * sizeof *sp->f);
  sp->a = malloc(sp->n * sizeof *sp->a);
  if (!col || !sp->f || !sp->a) {
    free(col);
    return cli_error(cmd, "out of memory for the spectrum");
  }
  for (size_t i = 0; i < rows; ++i) col[i] = data[i * VTG_GEAR_RIG_NCHAN + VTG_GEAR_RIG_DMF] - mean; /* mean removed */
  sp->status = rows >= 2 ? vtg_signal_amplitude_spectrum(c->ctx, col, rows, fs, VTG_WINDOW_HANN, sp->f, sp->a)
                         : VTG_E_DIM;
  free(col);
  if (!sp->status) vtg_signal_find_peaks(c->ctx, sp->a, sp->n, 0.0, 12, sp->peaks, &sp->npk);
  if (sp->status || !c->out_dir) return 0;
  vtg__afile fa;
  FILE *f = cli_open_out(c, cmd, "dmf_spectrum.csv", &fa);
  if (f) {
    fprintf(f, "frequency_Hz,dmf_amplitude_N\n");
    for (size_t k = 1; k < sp->n; ++k) fprintf(f, "%.6g,%.6g\n", sp->f[k], sp->a[k]);
  }
  return !f || cli_close_out(cmd, &fa) ? 1 : 0;
}

static void peaks_json(json_writer *w, const void *user)
{
  const dmf_spectrum *sp = user;
  json_array_begin(w);
  for (size_t k = 0; k < sp->npk && !sp->status; ++k) {
    json_object_begin(w);
    json_kv_number(w, "frequency_Hz", sp->f[sp->peaks[k]]);
    json_kv_number(w, "amplitude_N", sp->a[sp->peaks[k]]);
    json_object_end(w);
  }
  json_array_end(w);
}

/* Operating point and rig figures (rows of the table and the JSON). */
static void operating_rows(cli_rows *o, const vtg_params *params, const vtg_gear_rig *rig, double fs, size_t rows)
{
  static const struct {
    const char *name, *unit, *figure;
  } F[] = {{"motor_torque_N_m", "N m", "motor_torque"},
           {"wheel_torque_N_m", "N m", "wheel_torque"},
           {"static_mesh_force_N", "N", "static_mesh_force"},
           {"pinion_rotation_frequency_Hz", "Hz", "pinion_rotation_frequency"},
           {"gear_rotation_frequency_Hz", "Hz", "gear_rotation_frequency"},
           {"mesh_frequency_Hz", "Hz", "mesh_frequency"}};
  double V;
  vtg_params_get(params, "gear.rig.speed", &V);
  cli_rows_number(o, "speed_kmh", "km/h", V * 3.6);
  for (size_t k = 0; k < sizeof F / sizeof F[0]; ++k) {
    double v;
    vtg_gear_rig_get(rig, F[k].figure, &v);
    cli_rows_number(o, F[k].name, F[k].unit, v);
  }
  cli_rows_number(o, "sample_rate_Hz", "Hz", fs);
  cli_rows_int(o, "rows", (long long)rows);
}

enum { MEAN, RMS, AC, MAX, MIN, ABS_MAX };

static double figure(const channel_stats *c, int which)
{
  switch (which) {
  case MEAN: return c->mean;
  case RMS: return c->rms;
  case AC: return c->ac;
  case MAX: return c->max;
  case MIN: return c->min;
  default: return fmax(fabs(c->max), fabs(c->min));
  }
}

/* Channel statistics and the DMF amplitudes at the mesh frequency and its sidebands (null: 8 samples or fewer). */
static void channel_rows(cli_rows *o, const double *data, size_t rows, double fs)
{
  static const int chan[4] = {VTG_GEAR_RIG_DMF, VTG_GEAR_RIG_DTE, VTG_GEAR_RIG_PINION_ACC, VTG_GEAR_RIG_GEAR_ACC};
  static const struct {
    const char *name, *unit;
    int chan, which, json; /* json 0: the table's channel lines only (mean, rms, highest, lowest value) */
  } R[] = {{"dmf_mean_N", "N", 0, MEAN, 1},
           {"dmf_rms_N", "N", 0, RMS, 1},
           {"dmf_ac_rms_N", "N", 0, AC, 1},
           {"dmf_max_N", "N", 0, MAX, 1},
           {"dmf_min_N", "N", 0, MIN, 1},
           {"dte_mean_m", "m", 1, MEAN, 1},
           {"dte_ac_rms_m", "m", 1, AC, 1},
           {"pinion_ang_acc_rms_rad_s2", "rad/s^2", 2, RMS, 1},
           {"pinion_ang_acc_max_rad_s2", "rad/s^2", 2, ABS_MAX, 1},
           {"gear_ang_acc_rms_rad_s2", "rad/s^2", 3, RMS, 1},
           {"gear_ang_acc_max_rad_s2", "rad/s^2", 3, ABS_MAX, 1},
           {"dte_rms_m", "m", 1, RMS, 0},
           {"dte_high_m", "m", 1, MAX, 0},
           {"dte_low_m", "m", 1, MIN, 0},
           {"pinion_ang_acc_mean_rad_s2", "rad/s^2", 2, MEAN, 0},
           {"pinion_ang_acc_high_rad_s2", "rad/s^2", 2, MAX, 0},
           {"pinion_ang_acc_low_rad_s2", "rad/s^2", 2, MIN, 0},
           {"gear_ang_acc_mean_rad_s2", "rad/s^2", 3, MEAN, 0},
           {"gear_ang_acc_high_rad_s2", "rad/s^2", 3, MAX, 0},
           {"gear_ang_acc_low_rad_s2", "rad/s^2", 3, MIN, 0}};
  channel_stats st[4];
  for (int k = 0; k < 4; ++k) st[k] = stats(data, (size_t)chan[k], rows);
  for (size_t k = 0; k < sizeof R / sizeof R[0]; ++k) {
    const double v = figure(&st[R[k].chan], R[k].which);
    if (R[k].json) cli_rows_number(o, R[k].name, R[k].unit, v);
    else cli_rows_table_only(o, R[k].name, R[k].unit, v);
  }
  const double fm = cli_rows_value(o, "mesh_frequency_Hz"), fp = cli_rows_value(o, "pinion_rotation_frequency_Hz");
  const double fg = cli_rows_value(o, "gear_rotation_frequency_Hz");
  static const char *const name[6] = {"dmf_amp_fm_N", "dmf_amp_fm_plus_fpinion_N", "dmf_amp_fm_minus_fpinion_N",
                                      "dmf_amp_fm_plus_fgear_N", "dmf_amp_fm_minus_fgear_N", "dmf_amp_fpinion_N"};
  const double at[6] = {fm, fm + fp, fm - fp, fm + fg, fm - fg, fp};
  const double *dmf = data + VTG_GEAR_RIG_DMF;
  for (int k = 0; k < 6; ++k)
    cli_rows_number_or_null(o, name[k], "N",
                            rows > 8 ? peak_near(dmf, VTG_GEAR_RIG_NCHAN, rows, fs, at[k], 2, st[0].mean) : NAN);
}

static void print_channel(const cli_rows *o, const char *label, const char *mean, const char *rms, const char *hi,
                          const char *lo)
{
  printf("  %-26s %14.6g %14.6g %14.6g %14.6g\n", label, cli_rows_value(o, mean), cli_rows_value(o, rms),
         cli_rows_value(o, hi), cli_rows_value(o, lo));
}

static void print_table(const cli_rows *o, const dmf_spectrum *sp)
{
#define V(name) cli_rows_value(o, name)
  printf("gear rig at %.1f km/h: motor torque %.1f N m, wheel torque %.1f N m, static mesh force %.1f N\n",
         V("speed_kmh"), V("motor_torque_N_m"), V("wheel_torque_N_m"), V("static_mesh_force_N"));
  printf("  pinion %.3f Hz, gear %.3f Hz, mesh %.2f Hz; %zu samples at %.0f Hz\n", V("pinion_rotation_frequency_Hz"),
         V("gear_rotation_frequency_Hz"), V("mesh_frequency_Hz"), (size_t)V("rows"), V("sample_rate_Hz"));
  printf("  %-26s %14s %14s %14s %14s\n", "channel", "mean", "rms", "max", "min");
  print_channel(o, "dmf_N", "dmf_mean_N", "dmf_rms_N", "dmf_max_N", "dmf_min_N");
  print_channel(o, "dte_m", "dte_mean_m", "dte_rms_m", "dte_high_m", "dte_low_m");
  print_channel(o, "pinion_ang_acc_rad_s2", "pinion_ang_acc_mean_rad_s2", "pinion_ang_acc_rms_rad_s2",
                "pinion_ang_acc_high_rad_s2", "pinion_ang_acc_low_rad_s2");
  print_channel(o, "gear_ang_acc_rad_s2", "gear_ang_acc_mean_rad_s2", "gear_ang_acc_rms_rad_s2",
                "gear_ang_acc_high_rad_s2", "gear_ang_acc_low_rad_s2");
  printf("  DMF amplitude: f_m %.4g N, f_m+-f_pinion %.4g / %.4g N, f_m+-f_gear %.4g / %.4g N, f_pinion %.4g N\n",
         V("dmf_amp_fm_N"), V("dmf_amp_fm_plus_fpinion_N"), V("dmf_amp_fm_minus_fpinion_N"),
         V("dmf_amp_fm_plus_fgear_N"), V("dmf_amp_fm_minus_fgear_N"), V("dmf_amp_fpinion_N"));
  printf("  separations %.0f, back-flank contacts %.0f\n", V("separations"), V("back_contacts"));
#undef V
  if (!sp->status) {
    const size_t npk = sp->npk;
    printf("  largest DMF spectrum lines (Hann):");
    for (size_t k = 0; k < npk && k < 6; ++k)
      printf(" %.1f Hz %.4g N%s", sp->f[sp->peaks[k]], sp->a[sp->peaks[k]], k + 1 < npk && k < 5 ? "," : "");
    printf("\n");
  }
}

int cmd_gear_rig(int argc, char **argv)
{
  static const char *cmd = "gear-rig";
  cli_common c;
  vtg_gear_rig *rig = NULL;
  double *data = NULL;
  dmf_spectrum sp = {0};
  size_t rows = 0;
  int status = 1;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  if (cli_parse_options(&c, cmd, argc, argv, option, NULL, CLI_CASE | CLI_PARSE_STOP)) goto done;
  if (run_rig(&c, cmd, &rig, &data, &rows)) goto done;
  if (c.out_dir && write_channels(&c, cmd, data, rows)) goto done;
  const double fs = rows > 1 ? 1.0 / (data[VTG_GEAR_RIG_NCHAN] - data[0]) : 0.0;
  cli_rows o;
  cli_rows_init(&o);
  operating_rows(&o, c.params, rig, fs, rows);
  channel_rows(&o, data, rows, fs);
  if (spectrum(&c, cmd, data, rows, fs, cli_rows_value(&o, "dmf_mean_N"), &sp)) goto done;
  cli_rows_json_fn(&o, "dmf_peaks", peaks_json, &sp);
  double sep, back;
  vtg_gear_rig_get(rig, "separations", &sep);
  vtg_gear_rig_get(rig, "back_contacts", &back);
  cli_rows_int(&o, "separations", (long long)sep);
  cli_rows_int(&o, "back_contacts", (long long)back);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, &sp);
  status = 0;
done:
  free(sp.f);
  free(sp.a);
  free(data);
  vtg_gear_rig_destroy(rig);
  cli_end(&c);
  return status;
}
