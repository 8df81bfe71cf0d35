/* vtgear run [CASE] [--set k=v ...] [--speed-kmh V] [--wheelset flexible|rigid] [--pinion-eccentricity M]
 *            [--gear-eccentricity M] [--duration S] [--integrator zhai|newmark] [--out DIR] [--json] [--quiet]
 * A constant-speed run of the coupled motor car-track model (docs/vehicle.md §6). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "cli.h"
#include "progress.h"
#include "run_case.h"
#include "run_output.h"

static void help(void)
{
  printf("usage: vtgear run [CASE] [--set key=value ...] [--speed-kmh V] [--wheelset flexible|rigid]\n"
         "                  [--pinion-eccentricity M] [--gear-eccentricity M] [--duration S]\n"
         "                  [--integrator zhai|newmark] [--out DIR] [--format csv|vtgb|h5] [--progress]\n"
         "                  [--progress-interval S] [--json] [--quiet]\n"
         "  Constant-speed run of the motor car with its traction transmission on the track (docs/vehicle.md):\n"
         "  the motor torque of the traction characteristic at the speed drives every rotor, the same tractive\n"
         "  force is resisted at every wheelset; vehicle.run.settle s of settling, then --duration s recorded.\n"
         "  --set vehicle.run.mode=acceleration: the speed follows the car's longitudinal dynamics with its share\n"
         "  of the train (traction.*), the motor torque following the speed (summary: acceleration_m_s2).\n"
         "  Without CASE the embedded default runs: 300 km/h, 100 um pinion eccentricity, slab track with\n"
         "  TB/T 3352 irregularity and Sato roughness (docs/studies.md, the paper case), a 10-slab window,\n"
         "  dt 1.25e-5 s, flexible wheelsets (modes of the wheelset model, docs/vehicle.md 5.2; --wheelset rigid\n"
         "  for rigid ones).\n"
         "  --integrator newmark: implicit, any track and wheelset, about 7x Zhai's CPU time (docs/vehicle.md 6.1).\n"
         "  Prints a summary table with wall time and real-time factor; --json prints the summary as one JSON\n"
         "  object. --out DIR writes DIR/summary.json and DIR/channels.csv, with --format vtgb DIR/channels.vtgb\n"
         "  (binary doubles, vtgear.channels.read), with --format h5 DIR/channels.h5\n"
         "  (docs/outputs.md: provenance, every parameter; t counted from the end of settling; speed_m_s, dmf_N,\n"
         "  lcf_left_N, lcf_right_N, bogie/gearbox/pinion accelerations at the centres of mass, the frame over the\n"
         "  axle box and the housing at its hanger (bogie_box_*, gearbox_hanger_*), angular accelerations,\n"
         "  wheel-rail forces of wheelset 1; 'left' is the gear-side wheel). --set vehicle.run.wheelsets=1,3\n"
         "  adds the same columns of wheelset 3 (and its bogie frame) with the suffix _ws3 (dmf_N_ws3, ...;\n"
         "  docs/vehicle.md 6).\n"
         "  Progress on stderr when it is a terminal; --progress prints a line every --progress-interval s (10)\n"
         "  when stderr is a pipe or file. Options also take the form --name=value.\n");
}

/* options that take a value */
static int takes_value(const char *a)
{
  return strcmp(a, "--set") == 0 || strcmp(a, "--out") == 0 || strcmp(a, "--format") == 0 ||
         strcmp(a, "--progress-interval") == 0 || run_input_by_flag(a) != NULL;
}

typedef struct {
  int format, want_progress;
  double interval; /* s between progress lines */
} run_options;

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  run_options *opt = user;
  const run_input *in = run_input_by_flag(argv[*i]);
  if (in) {
    const char *s = cli_string_arg(cmd, argc, argv, i);
    if (!s) return -1;
    int rc = run_input_apply(c->params, in, s);
    if (rc && in->unit != 0.0 && rc == VTG_E_PARSE)
      cli_usage_error(cmd, "option %s: '%s' is not a number", in->flag, s);
    else if (rc) cli_fail(cmd, c->ctx, rc);
    return rc ? -1 : 1;
  }
  if (strcmp(argv[*i], "--format") == 0) {
    const char *s = cli_string_arg(cmd, argc, argv, i);
    if (!s) return -1;
    if (strcmp(s, "csv") == 0) opt->format = VTG_FORMAT_CSV;
    else if (strcmp(s, "h5") == 0 || strcmp(s, "hdf5") == 0) opt->format = VTG_FORMAT_HDF5;
    else if (strcmp(s, "vtgb") == 0 || strcmp(s, "binary") == 0) opt->format = VTG_FORMAT_BINARY;
    else {
      cli_error(cmd, "--format '%s': expected csv, vtgb or h5", s);
      return -1;
    }
    return 1;
  }
  if (strcmp(argv[*i], "--progress") == 0) {
    opt->want_progress = 1;
    return 1;
  }
  if (strcmp(argv[*i], "--progress-interval") != 0) return 0;
  if (cli_double_arg(cmd, argc, argv, i, &opt->interval)) return -1;
  if (!(opt->interval > 0)) {
    cli_error(cmd, "--progress-interval %g: expected seconds > 0", opt->interval);
    return -1;
  }
  opt->want_progress = 1;
  return 1;
}

/* The table view of the result rows: every summary figure (the JSON's "wheelset" and "provenance" aside). */
static void print_table(const cli_rows *o, const char *wheelset, const char *out_dir, int format, size_t rows)
{
  printf("motor car-track run (%s wheelsets)\n", wheelset);
  for (size_t i = 0; i < o->n; ++i)
    if (o->row[i].kind == CLI_ROW_NUMBER) printf("  %-32s %.6g\n", o->row[i].name, o->row[i].value);
  if (out_dir)
    printf("wrote %s/summary.json and %s/channels.%s (%zu rows)\n", out_dir, out_dir, run_output_ext(format), rows);
}

int cmd_run(int argc, char **argv)
{
  static const char *cmd = "run";
  cli_common c;
  vtg_vehicle_run *run = NULL;
  int status = 1;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  int has_case = 0; /* without a case file the embedded default case is the base of the options */
  for (int i = 1; i < argc; ++i) {
    if (takes_value(argv[i])) ++i;
    else if (argv[i][0] != '-') has_case = 1;
  }
  if (!has_case)
    if (vtg_vehicle_default_case(c.params)) {
      cli_fail(cmd, c.ctx, vtg_context_last_error(c.ctx));
      goto done;
    }
  run_options opt = {VTG_FORMAT_CSV, 0, 10.0};
  if (cli_parse_options(&c, cmd, argc, argv, option, &opt, CLI_CASE | CLI_PARSE_STOP)) goto done;
  char wheelset[32] = "";
  vtg_params_get_text(c.params, "wheelset.model", wheelset, sizeof wheelset, NULL);
  int rc = vtg_vehicle_run_create(c.ctx, c.params, &run);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto done;
  }
  if (opt.format == VTG_FORMAT_HDF5 && !vtg_output_has_hdf5()) {
    cli_error(cmd, "--format h5: this libvtgear was built without HDF5 (VTG_WITH_HDF5=OFF)");
    goto done;
  }
  cli_progress prog;
  cli_progress_begin(&prog, cmd, c.quiet || c.json, opt.want_progress, opt.interval);
  rc = vtg_vehicle_run_execute(run, cli_progress_report, &prog);
  cli_progress_end(&prog);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto done;
  }
  size_t rows = vtg_vehicle_run_rows(run);
  if (c.out_dir && (cli_make_out_dir(&c, cmd) ||
                    run_output_write(cmd, c.out_dir, opt.format, run, c.params, wheelset, &rows)))
    goto done;
  cli_rows o;
  run_output_rows(&o, run, c.params, wheelset);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, wheelset, c.out_dir, opt.format, rows);
  status = 0;
done:
  vtg_vehicle_run_destroy(run);
  cli_end(&c);
  return status;
}
