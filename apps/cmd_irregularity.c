/* vtgear irregularity --spectrum NAME --length L --step DX --seed S [--out DIR] [--json]:
 * a random track irregularity sample of a PSD (docs/track.md), written to DIR/irregularity.csv. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear irregularity --spectrum german-low|german-high|chinese-hsr|fra-1..fra-6\n"
         "                           [--length L] [--step DX] [--seed S] [--wavelength-min M] [--wavelength-max M]\n"
         "                           [--set key=value ...] [--out DIR] [--json] [CASE]\n"
         "  Random sample of the one-sided PSD (random phases from GSL mt19937 seeded with S, amplitudes\n"
         "  sqrt(2 S(Omega) dOmega), wavelengths in [M_min, M_max]; keys track.irregularity.*).\n"
         "  --out DIR writes DIR/irregularity.csv: x_m, vertical_m, alignment_m, crosslevel_rad, gauge_m,\n"
         "  left_vertical_m, right_vertical_m, left_lateral_m, right_lateral_m (samples x = 0, DX, ..., L).\n"
         "  Prints the RMS of each column; --json {\"spectrum\", \"length_m\", \"step_m\", \"samples\", \"seed\",\n"
         "  \"rms\": {column: value}, \"file\"}.\n");
}

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)user;
  static const char *const flag[5] = {"--length", "--step", "--seed", "--wavelength-min", "--wavelength-max"};
  static const char *const key[5] = {"track.irregularity.length", "track.irregularity.step", "track.irregularity.seed",
                                     "track.irregularity.wavelength_min", "track.irregularity.wavelength_max"};
  const char *a = argv[*i];
  if (strcmp(a, "--spectrum") == 0) {
    const char *s = cli_string_arg(cmd, argc, argv, i);
    if (!s) return -1;
    int st = vtg_params_set_text(c->params, "track.irregularity.spectrum", s);
    if (st) cli_fail(cmd, c->ctx, st);
    return st ? -1 : 1;
  }
  for (int k = 0; k < 5; ++k)
    if (strcmp(a, flag[k]) == 0) {
      double v;
      return cli_double_arg(cmd, argc, argv, i, &v) || cli_set(c, cmd, key[k], v) ? -1 : 1;
    }
  return 0;
}

static const char *const cols[9] = {"x_m", "vertical_m", "alignment_m", "crosslevel_rad", "gauge_m",
                                    "left_vertical_m", "right_vertical_m", "left_lateral_m", "right_lateral_m"};

/* Sample x = 0, dx, ..., (n - 1) dx: the sums of squares of the 8 columns, and each row to f when f is open. */
static int sample(cli_common *c, const char *cmd, vtg_irregularity *irr, size_t n, double dx, FILE *f, double ss[8])
{
  for (size_t i = 0; i < n; ++i) {
    double x = i * dx, o[VTG_IRR_COUNT];
    int st = vtg_irregularity_eval(irr, x, o);
    if (st) return cli_fail(cmd, c->ctx, st);
    for (int k = 0; k < 8; ++k) ss[k] += o[k] * o[k];
    if (f)
      fprintf(f, "%.6f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", x, o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7]);
  }
  return 0;
}

static void print_table(const cli_rows *o, const char *path)
{
  printf("spectrum %s, %zu samples over %g m at %g m, seed %.0f%s%s\n", cli_rows_str(o, "spectrum"),
         (size_t)cli_rows_value(o, "samples"), cli_rows_value(o, "length_m"), cli_rows_value(o, "step_m"),
         cli_rows_value(o, "seed"), path[0] ? ", written to " : "", path);
  printf("%-18s %14s\n", "column", "rms");
  for (int k = 0; k < 8; ++k) printf("%-18s %14.6e\n", cols[k + 1], cli_rows_value(o, cols[k + 1]));
}

int cmd_irregularity(int argc, char **argv)
{
  cli_common c;
  const char *cmd = "irregularity";
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  vtg_irregularity *irr = NULL;
  FILE *f = NULL;
  vtg__afile fa;
  int rc = 1;
  if (cli_parse_options(&c, cmd, argc, argv, option, NULL, CLI_CASE | CLI_PARSE_STOP)) goto done;
  char spec[64];
  vtg_params_get_text(c.params, "track.irregularity.spectrum", spec, sizeof spec, NULL);
  if (strcmp(spec, "none") == 0) {
    cli_usage_error(cmd, "choose a spectrum with --spectrum (see --help)");
    goto done;
  }
  int st = vtg_irregularity_create(c.ctx, c.params, &irr);
  if (st) {
    cli_fail(cmd, c.ctx, st);
    goto done;
  }
  double L, dx, seed;
  vtg_params_get(c.params, "track.irregularity.length", &L);
  vtg_params_get(c.params, "track.irregularity.step", &dx);
  vtg_params_get(c.params, "track.irregularity.seed", &seed);
  size_t n = (size_t)floor(L / dx + 1e-9) + 1;
  char path[4096] = "";
  if (c.out_dir) {
    if (cli_make_out_dir(&c, cmd)) goto done;
    f = cli_open_out(&c, cmd, "irregularity.csv", &fa);
    if (!f) goto done;
    snprintf(path, sizeof path, "%s/irregularity.csv", c.out_dir);
    for (int k = 0; k < 9; ++k) fprintf(f, "%s%s", cols[k], k < 8 ? "," : "\n");
  }
  double ss[8] = {0};
  if (sample(&c, cmd, irr, n, dx, f, ss)) goto done;
  if (f) {
    f = NULL;
    if (cli_close_out(cmd, &fa)) goto done;
  }
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_text(&o, "spectrum", spec);
  cli_rows_number(&o, "length_m", "m", L);
  cli_rows_number(&o, "step_m", "m", dx);
  cli_rows_int(&o, "samples", (long long)n);
  cli_rows_int(&o, "seed", (long long)seed);
  cli_rows_group(&o, "rms");
  for (int k = 0; k < 8; ++k) cli_rows_number(&o, cols[k + 1], k == 2 ? "rad" : "m", sqrt(ss[k] / n));
  cli_rows_group(&o, NULL);
  cli_rows_text(&o, "file", path[0] ? path : NULL);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, path);
  rc = 0;
done:
  if (f) cli_abort_out(&fa);
  vtg_irregularity_destroy(irr);
  cli_end(&c);
  return rc;
}
