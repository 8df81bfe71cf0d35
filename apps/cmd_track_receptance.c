/* vtgear track-receptance [--set ...] [--out DIR] [--json]: vertical and lateral point receptance of
 * the slab track model at a fastener and at mid-span (docs/track.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear track-receptance [--fmin F] [--fmax F] [--points N] [--slabs N] [--set key=value ...]\n"
         "                               [--out DIR] [--json] [CASE]\n"
         "  Point receptance (m/N) of the modal track model, exact frequency-domain solution, at a fastener\n"
         "  (x = 0) and at mid-span of the next bay, vertical and lateral, on N log-spaced frequencies\n"
         "  (defaults 20-5000 Hz, 150 points) of a window of --slabs slabs (default 6) centred on x = 0.\n"
         "  --out DIR writes DIR/receptance.csv (f_Hz and re/im/abs of the four receptances).\n"
         "  --json {\"fastener_spacing_m\", \"pinned_pinned_Hz\" (mid-span vertical peak near the span estimate, 0.25 Hz),\n"
         "  \"first_resonance_Hz\" (first vertical peak at the fastener), \"window_length_m\", \"frequencies\"}.\n");
}

/* Highest --fmax, Hz: the modal track model holds to a few kHz (docs/track.md); beyond 100 kHz the sweep is
 * meaningless and the trigonometric sums lose all accuracy. */
#define TR_FMAX_LIMIT 1.0e5

/* refine a peak of |H| on a 1 Hz grid around f */
static int refine(vtg_track *t, double x, int dir, double lo, double hi, double step, double *fpk)
{
  size_t m = (size_t)((hi - lo) / step) + 1;
  if (m > 4000) m = 4000;
  double *f = calloc(m, sizeof *f), *re = calloc(m, sizeof *re), *im = calloc(m, sizeof *im);
  if (!f || !re || !im) return VTG_E_NOMEM;
  for (size_t i = 0; i < m; ++i) f[i] = lo + (hi - lo) * i / (m > 1 ? m - 1 : 1);
  int rc = vtg_track_receptance(t, 1, &x, &dir, m, f, re, im);
  size_t b = 0;
  for (size_t i = 1; i < m && !rc; ++i)
    if (hypot(re[i], im[i]) > hypot(re[b], im[b])) b = i;
  *fpk = f[b];
  free(f), free(re), free(im);
  return rc;
}

typedef struct {
  double fmin, fmax, points, slabs;
} receptance_input;

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c;
  receptance_input *in = user;
  const char *a = argv[*i];
  double *dst = strcmp(a, "--fmin") == 0     ? &in->fmin
                : strcmp(a, "--fmax") == 0   ? &in->fmax
                : strcmp(a, "--points") == 0 ? &in->points
                : strcmp(a, "--slabs") == 0  ? &in->slabs
                                             : NULL;
  if (!dst) return 0;
  return cli_double_arg(cmd, argc, argv, i, dst) ? -1 : 1;
}

/* The table view: the figures, then every n/40-th frequency of the four receptances (re, im of n each). */
static void print_table(const cli_rows *o, const double *fr, const double *re, const double *im)
{
  const double fpp = cli_rows_value(o, "pinned_pinned_Hz"), f1 = cli_rows_value(o, "first_resonance_Hz");
  const size_t n = (size_t)cli_rows_value(o, "frequencies");
  printf("track receptance (m/N), window %g m, fastener spacing %g m: ", cli_rows_value(o, "window_length_m"),
         cli_rows_value(o, "fastener_spacing_m"));
  if (isfinite(fpp)) printf("pinned-pinned %.0f Hz, ", fpp);
  else printf("no pinned-pinned estimate, ");
  if (isfinite(f1)) printf("first resonance %.0f Hz\n", f1);
  else printf("no resonance in the sweep\n");
  printf("%10s %14s %14s %14s %14s\n", "f_Hz", "|vert fast|", "|vert mid|", "|lat fast|", "|lat mid|");
  for (size_t i = 0; i < n; i += (n > 40 ? n / 40 : 1)) {
    printf("%10.1f", fr[i]);
    for (int p = 0; p < 4; ++p) printf(" %14.4e", hypot(re[p * n + i], im[p * n + i]));
    printf("\n");
  }
}

int cmd_track_receptance(int argc, char **argv)
{
  cli_common c;
  const char *cmd = "track-receptance";
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  vtg_track *t = NULL;
  double *fr = NULL, *re = NULL, *im = NULL;
  FILE *f = NULL;
  vtg__afile fa;
  int rc = 1;
  receptance_input in = {20, 5000, 150, 6};
  if (cli_parse_options(&c, cmd, argc, argv, option, &in, CLI_CASE)) goto done;
  const double fmin = in.fmin, fmax = in.fmax, npts = in.points, slabs = in.slabs;
  if (!(fmin > 0 && fmax > fmin && fmax <= TR_FMAX_LIMIT)) {
    cli_error(cmd, "need 0 < --fmin < --fmax <= %g Hz (got %g, %g)", TR_FMAX_LIMIT, fmin, fmax);
    goto done;
  }
  if (cli_int_value(cmd, "--points", npts, 2, 10000) || cli_int_value(cmd, "--slabs", slabs, 1, 1000)) goto done;
  if (cli_parse_only) goto done; /* the fuzz harness stops after the command line (cli.h) */
  double d, nf;
  vtg_params_get(c.params, "track.fastener.spacing", &d);
  vtg_params_get(c.params, "track.slab.fasteners", &nf);
  if (cli_set(&c, cmd, "track.window_slabs", floor(slabs)) ||
      cli_set(&c, cmd, "track.window_start", -0.5 * floor(slabs) * nf * d))
    goto done;
  int st = vtg_track_create(c.ctx, c.params, &t);
  if (st) {
    cli_fail(cmd, c.ctx, st);
    goto done;
  }
  size_t n = (size_t)npts;
  fr = calloc(n, sizeof *fr), re = calloc(4 * n, sizeof *re), im = calloc(4 * n, sizeof *im);
  if (!fr || !re || !im) {
    cli_error(cmd, "out of memory");
    goto done;
  }
  for (size_t i = 0; i < n; ++i) fr[i] = fmin * pow(fmax / fmin, (double)i / (n - 1));
  double xs[4] = {0.0, 0.5 * d, 0.0, 0.5 * d};
  int dirs[4] = {VTG_TRACK_VERTICAL, VTG_TRACK_VERTICAL, VTG_TRACK_LATERAL, VTG_TRACK_LATERAL};
  st = vtg_track_receptance(t, 4, xs, dirs, n, fr, re, im);
  if (st) {
    cli_fail(cmd, c.ctx, st);
    goto done;
  }
  for (size_t i = 0; i < 4 * n; ++i)
    if (!isfinite(re[i]) || !isfinite(im[i])) {
      cli_error(cmd, "the receptance is not finite at %g Hz (a degenerate track.* parameter set?)", fr[i % n]);
      goto done;
    }
  /* pinned-pinned: the mid-span vertical peak, searched on a 2 Hz grid within +-10 % of the free rail's
   * mode of wavelength 2 d (the simply supported span estimate), then on a 0.25 Hz grid; the sweep grid
   * alone may step over this sharp peak. First resonance: first local maximum at the fastener. */
  double fpp = NAN, f1 = NAN, nfast = 0, nz = 0;
  vtg_track_info(t, "fasteners_per_rail", &nfast);
  vtg_track_info(t, "modes_vertical", &nz);
  if (nz >= nfast && nfast >= 1) {
    double *lo = calloc((size_t)nfast, sizeof *lo), fc = NAN;
    if (lo && !vtg_track_rail_frequencies(t, VTG_TRACK_VERTICAL, (size_t)nfast, lo, NULL)) {
      double est = lo[(size_t)nfast - 1];
      if (!refine(t, xs[1], VTG_TRACK_VERTICAL, 0.9 * est, 1.1 * est, 2.0, &fc))
        refine(t, xs[1], VTG_TRACK_VERTICAL, fc - 2.0, fc + 2.0, 0.25, &fpp);
    }
    free(lo);
    if (isnan(fpp)) goto fail_ctx;
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    double h0 = hypot(re[i - 1], im[i - 1]), h1 = hypot(re[i], im[i]), h2 = hypot(re[i + 1], im[i + 1]);
    if (h1 > h0 && h1 >= h2) {
      if (refine(t, 0.0, VTG_TRACK_VERTICAL, fr[i - 1], fr[i + 1], 1.0, &f1)) goto fail_ctx;
      break;
    }
  }
  static const char *names[4] = {"vertical_fastener", "vertical_midspan", "lateral_fastener", "lateral_midspan"};
  if (c.out_dir) {
    if (cli_make_out_dir(&c, cmd)) goto done;
    f = cli_open_out(&c, cmd, "receptance.csv", &fa);
    if (!f) goto done;
    fprintf(f, "f_Hz");
    for (int p = 0; p < 4; ++p) fprintf(f, ",%s_re_m_per_N,%s_im_m_per_N,%s_abs_m_per_N", names[p], names[p], names[p]);
    fprintf(f, "\n");
    for (size_t i = 0; i < n; ++i) {
      fprintf(f, "%.6g", fr[i]);
      for (int p = 0; p < 4; ++p)
        fprintf(f, ",%.9e,%.9e,%.9e", re[p * n + i], im[p * n + i], hypot(re[p * n + i], im[p * n + i]));
      fprintf(f, "\n");
    }
    f = NULL;
    if (cli_close_out(cmd, &fa)) goto done;
  }
  double L;
  vtg_track_info(t, "window_length_m", &L);
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_number(&o, "fastener_spacing_m", "m", d);
  cli_rows_number_or_null(&o, "pinned_pinned_Hz", "Hz", fpp); /* null: fewer vertical rail modes than fasteners */
  cli_rows_number_or_null(&o, "first_resonance_Hz", "Hz", f1); /* null: no peak in the sweep */
  cli_rows_number(&o, "window_length_m", "m", L);
  cli_rows_int(&o, "frequencies", (long long)n);
  cli_rows_number(&o, "static_vertical_fastener_m_per_N", "m/N", re[0]);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, fr, re, im);
  rc = 0;
  goto done;
fail_ctx:
  cli_fail(cmd, c.ctx, vtg_context_last_error(c.ctx));
done:
  if (f) cli_abort_out(&fa);
  free(fr), free(re), free(im);
  vtg_track_destroy(t);
  cli_end(&c);
  return rc;
}
