/* vtgear hertz: Hertz contact ellipse, approach and peak pressure from the relative curvatures. */
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear hertz --curvature-x A --curvature-y B --load N [--young E] [--poisson NU] [--json]\n"
         "  Hertz contact of two bodies of one material (docs/contact.md, Normal contact; ellipse from the elliptic integrals).\n"
         "  --curvature-x A  relative curvature in the rolling direction x, A = 1/2 (1/R_wx + 1/R_rx), 1/m\n"
         "  --curvature-y B  lateral relative curvature B = 1/2 (1/R_wy + 1/R_ry), 1/m\n"
         "  --load N         normal load, N\n"
         "  --young E        Young's modulus, Pa (default contact.material.young)\n"
         "  --poisson NU     Poisson's ratio (default contact.material.poisson)\n"
         "  output keys: a_m (semi-axis along x), b_m (along y), penetration_m (approach), p0_Pa (peak pressure),\n"
         "  m, n (Timoshenko-Goodier coefficients), stiffness_N_per_m1_5 (N = k delta^1.5)\n");
}

typedef struct {
  double A, B, N, E, nu;
  int have; /* bits: 1 --curvature-x, 2 --curvature-y, 4 --load */
} hertz_input;

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c;
  hertz_input *in = user;
  static const char *const flag[5] = {"--curvature-x", "--curvature-y", "--load", "--young", "--poisson"};
  double *dst[5] = {&in->A, &in->B, &in->N, &in->E, &in->nu};
  for (int k = 0; k < 5; ++k)
    if (strcmp(argv[*i], flag[k]) == 0) {
      if (cli_double_arg(cmd, argc, argv, i, dst[k])) return -1;
      if (k < 3) in->have |= 1 << k;
      return 1;
    }
  return 0;
}

int cmd_hertz(int argc, char **argv)
{
  static const char *cmd = "hertz";
  cli_common c;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  hertz_input in = {-1, -1, -1, 0, 0, 0};
  vtg_params_get(c.params, "contact.material.young", &in.E);
  vtg_params_get(c.params, "contact.material.poisson", &in.nu);
  if (cli_parse_options(&c, cmd, argc, argv, option, &in, CLI_NO_OUT)) goto fail;
  if (in.have != 7) {
    cli_usage_error(cmd, "--curvature-x, --curvature-y and --load are required (see --help)");
    goto fail;
  }
  double a, b, d, p0, m, n, r, k;
  int rc = vtg_hertz_solve(c.ctx, in.A, in.B, in.N, in.E, in.nu, &a, &b, &d, &p0);
  if (!rc) rc = vtg_hertz_coefficients(c.ctx, in.A, in.B, &m, &n, &r);
  if (!rc) rc = vtg_hertz_stiffness(c.ctx, in.A, in.B, in.E, in.nu, &k);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  cli_rows rows;
  cli_rows_init(&rows);
  cli_rows_number(&rows, "a_m", "m", a);
  cli_rows_number(&rows, "b_m", "m", b);
  cli_rows_number(&rows, "penetration_m", "m", d);
  cli_rows_number(&rows, "p0_Pa", "Pa", p0);
  cli_rows_number(&rows, "m", "", m);
  cli_rows_number(&rows, "n", "", n);
  cli_rows_number(&rows, "stiffness_N_per_m1_5", "N/m^1.5", k);
  if (c.json) cli_rows_print_json(&rows);
  else if (!c.quiet) cli_rows_print_table(&rows, 22, "%.6g");
  cli_end(&c);
  return 0;
fail:
  cli_end(&c);
  return 1;
}
