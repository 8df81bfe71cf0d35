/* vtgear contact-geometry: rigid wheel-rail contact table and equivalent conicity (EN 15302). */
#include <math.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear contact-geometry [--wheel-profile P] [--rail-profile P] [--wheel-radius R] [--gauge G]\n"
         "         [--back-to-back B] [--rail-inclination I] [--amplitude A] [--y-max Y] [--out DIR] [--json]\n"
         "         [--set key=value ...] [CASE]\n"
         "  Rigid contact of the wheelset on the track and the equivalent conicity at amplitude A (EN 15302\n"
         "  nonlinear method). P is a standard name (analytic: S1002; 60E1, CHN60; EN 15302 benchmark data files:\n"
         "  RUIC519A, RUIC519B, RUIC519H, RUIC519I wheels, SUIC519A rail, already inclined: use I = 0; searched in\n"
         "  $VTGEAR_DATA_DIR, the installed share/vtgear, the source tree's data/: docs/contact.md) or a two-column\n"
         "  file 'y z' in mm (y to the field side, z up; wheel origin on the taping line). The data file read for a\n"
         "  benchmark name is shown as wheel_data_file / rail_data_file. SI units: R, G, B, A, Y in m; I as a slope\n"
         "  (0.025 = 1:40). Defaults from contact.* keys; A = 0.003 m, Y = 0.012 m.\n"
         "  Writes DIR/contact_geometry.csv (y_m, r_left_m, r_right_m, delta_r_m, angle_left_rad, angle_right_rad,\n"
         "  roll_rad, wheel_curv_left_1pm, wheel_curv_right_1pm, rail_curv_left_1pm, rail_curv_right_1pm,\n"
         "  wheel_s_left_m, wheel_s_right_m) when --out is given: the rigid contact with the wheelset roll solved.\n"
         "  Key: equivalent_conicity. Its Delta r holds the roll at zero, as the EN 15302 reference results do;\n"
         "  --set contact.conicity.roll=1 uses the solved roll instead (docs/contact.md).\n");
}

static int load_profile(cli_common *c, int kind, const char *spec, vtg_profile **out)
{
  int rc = vtg_profile_create(c->ctx, c->params, kind, spec, out);
  return rc ? cli_fail("contact-geometry", c->ctx, rc) : 0;
}

/* The data file a benchmark profile name was read from, "" for any other specification. */
static void data_file(cli_common *c, const char *spec, char *buf, size_t size)
{
  if (vtg_profile_data_path(c->ctx, spec, buf, size) != VTG_OK) {
    buf[0] = '\0';
    vtg_context_clear_error(c->ctx);
  }
}

typedef struct {
  const char *wspec, *rspec;
  double A, ymax;
} geometry_input;

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  geometry_input *in = user;
  static const char *const flag[4] = {"--wheel-radius", "--gauge", "--back-to-back", "--rail-inclination"};
  static const char *const key[4] = {"wheelset.wheel.radius", "contact.track.gauge", "contact.wheelset.back_to_back",
                                     "contact.track.rail_inclination"};
  const char *o = argv[*i];
  double v;
  if (strcmp(o, "--wheel-profile") == 0) return (in->wspec = cli_string_arg(cmd, argc, argv, i)) ? 1 : -1;
  if (strcmp(o, "--rail-profile") == 0) return (in->rspec = cli_string_arg(cmd, argc, argv, i)) ? 1 : -1;
  for (int k = 0; k < 4; ++k)
    if (strcmp(o, flag[k]) == 0) return cli_double_arg(cmd, argc, argv, i, &v) || cli_set(c, cmd, key[k], v) ? -1 : 1;
  if (strcmp(o, "--amplitude") == 0) return cli_double_arg(cmd, argc, argv, i, &in->A) ? -1 : 1;
  if (strcmp(o, "--y-max") != 0) return 0;
  if (cli_double_arg(cmd, argc, argv, i, &in->ymax)) return -1;
  if (!(in->ymax > 0 && in->ymax <= 0.05)) {
    cli_error(cmd, "--y-max must be in (0, 0.05] m (got %g)", in->ymax);
    return -1;
  }
  return 1;
}

/* DIR/contact_geometry.csv: the rigid contact with the wheelset roll solved, every 0.1 mm of lateral shift in
 * [-Y, Y]; *rows receives the rows written. 0 or 1 (reported). */
static int write_table(cli_common *c, const char *cmd, vtg_contact_geometry *g, double ymax, size_t *rows)
{
  vtg__afile fa;
  FILE *f = cli_open_table(c, cmd, "contact_geometry.csv",
                           "y_m,r_left_m,r_right_m,delta_r_m,angle_left_rad,angle_right_rad,roll_rad,"
                           "wheel_curv_left_1pm,wheel_curv_right_1pm,rail_curv_left_1pm,rail_curv_right_1pm,"
                           "wheel_s_left_m,wheel_s_right_m",
                           &fa);
  if (!f) return 1;
  double step = 1e-4;
  long n = (long)floor(ymax / step + 0.5);
  for (long k = -n; k <= n; ++k) {
    double y = (double)k * step, o[VTG_RIGID_N];
    if (vtg_contact_geometry_rigid(g, y, 0.0, o)) {
      vtg_context_clear_error(c->ctx);
      continue;
    }
    fprintf(f, "%.6g,%.9g,%.9g,%.9g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n", y, o[VTG_RIGID_R_LEFT],
            o[VTG_RIGID_R_RIGHT], o[VTG_RIGID_R_LEFT] - o[VTG_RIGID_R_RIGHT], o[VTG_RIGID_ANGLE_LEFT],
            o[VTG_RIGID_ANGLE_RIGHT], o[VTG_RIGID_ROLL], o[VTG_RIGID_WCURV_LEFT], o[VTG_RIGID_WCURV_RIGHT],
            o[VTG_RIGID_RCURV_LEFT], o[VTG_RIGID_RCURV_RIGHT], o[VTG_RIGID_WHEEL_S_LEFT], o[VTG_RIGID_WHEEL_S_RIGHT]);
    ++*rows;
  }
  return cli_close_out(cmd, &fa);
}

/* The table view of the rows: the profiles and figures first, then the data files and the table written. */
static void print_table(const cli_rows *o, const char *out_dir)
{
  printf("%-20s %s\n%-20s %s\n%-20s %.6g\n%-20s %.6g\n", "wheel_profile", cli_rows_str(o, "wheel_profile"),
         "rail_profile", cli_rows_str(o, "rail_profile"), "amplitude_m", cli_rows_value(o, "amplitude_m"),
         "equivalent_conicity", cli_rows_value(o, "equivalent_conicity"));
  if (cli_rows_find(o, "wheel_data_file")) printf("%-20s %s\n", "wheel_data_file", cli_rows_str(o, "wheel_data_file"));
  if (cli_rows_find(o, "rail_data_file")) printf("%-20s %s\n", "rail_data_file", cli_rows_str(o, "rail_data_file"));
  if (out_dir)
    printf("%-20s %s/contact_geometry.csv (%zu rows)\n", "table", out_dir, (size_t)cli_rows_value(o, "table_rows"));
}

int cmd_contact_geometry(int argc, char **argv)
{
  const char *cmd = "contact-geometry";
  cli_common c;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  geometry_input in = {NULL, NULL, 0.003, 0.012};
  vtg_profile *w = NULL, *r = NULL;
  vtg_contact_geometry *g = NULL;
  int status = 1;
  if (cli_parse_options(&c, cmd, argc, argv, option, &in, CLI_CASE | CLI_PARSE_STOP)) goto done;
  const char *wspec = in.wspec, *rspec = in.rspec;
  char wbuf[1024], rbuf[1024];
  if (!wspec) {
    vtg_params_get_text(c.params, "contact.wheel.profile", wbuf, sizeof wbuf, NULL);
    wspec = wbuf;
  }
  if (!rspec) {
    vtg_params_get_text(c.params, "contact.rail.profile", rbuf, sizeof rbuf, NULL);
    rspec = rbuf;
  }
  if (load_profile(&c, VTG_PROFILE_WHEEL, wspec, &w) || load_profile(&c, VTG_PROFILE_RAIL, rspec, &r)) goto done;
  char wfile[4096], rfile[4096];
  data_file(&c, wspec, wfile, sizeof wfile);
  data_file(&c, rspec, rfile, sizeof rfile);
  int rc = vtg_contact_geometry_create(c.ctx, c.params, w, r, &g);
  double tg = NAN;
  if (!rc) rc = vtg_contact_geometry_conicity(g, in.A, &tg);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto done;
  }
  size_t rows = 0;
  if (c.out_dir && write_table(&c, cmd, g, in.ymax, &rows)) goto done;
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_text(&o, "wheel_profile", wspec);
  cli_rows_text(&o, "rail_profile", rspec);
  if (wfile[0]) cli_rows_text(&o, "wheel_data_file", wfile);
  if (rfile[0]) cli_rows_text(&o, "rail_data_file", rfile);
  cli_rows_number(&o, "amplitude_m", "m", in.A);
  cli_rows_number(&o, "equivalent_conicity", "", tg);
  if (c.out_dir) {
    cli_rows_text(&o, "table", "contact_geometry.csv");
    cli_rows_int(&o, "table_rows", (long long)rows);
  }
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, c.out_dir);
  status = 0;
done:
  vtg_contact_geometry_destroy(g);
  vtg_profile_destroy(w);
  vtg_profile_destroy(r);
  cli_end(&c);
  return status;
}
