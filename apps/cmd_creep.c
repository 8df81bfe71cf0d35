/* vtgear creep: Kalker coefficients, and creep forces by the linear, SHE or FASTSIM model. */
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear creep --ab G [--poisson NU] [--json]\n"
         "       vtgear creep --semi-axis-a A --semi-axis-b B --load N --friction MU --shear-modulus G\n"
         "                    --poisson NU --xi X --eta Y --phi P [--model she|fastsim|linear] [--json]\n"
         "  Kalker's C11, C22, C23 (Table E.3, 1/C quadratic in nu) and C33 (secondary table, uncertain) for\n"
         "  a/b = G; with the semi-axes (m), load (N), friction, shear modulus (Pa) and creepages also the creep\n"
         "  forces on the wheel: Fx_N, Fy_N, Mz_N_m. Signs: creepage = velocity of the wheel relative to the rail\n"
         "  divided by the rolling speed; forces oppose it (Fx = -G a b C11 xi in the linear range), so xi < 0\n"
         "  (traction) gives Fx > 0. Spin phi in 1/m about the normal into the wheel. Default model: she.\n");
}

typedef struct {
  double g, nu, a, b, N, mu, G, xi, eta, phi;
  int model, have_g, have_forces; /* have_forces bits: 1 --semi-axis-a, 2 --semi-axis-b, 4 --load */
  const char *mname;
} creep_input;

static int model_option(const char *cmd, int argc, char **argv, int *i, creep_input *in)
{
  const char *s = cli_string_arg(cmd, argc, argv, i);
  if (!s) return -1;
  if (strcmp(s, "she") == 0) in->model = VTG_CREEP_SHE;
  else if (strcmp(s, "fastsim") == 0) in->model = VTG_CREEP_FASTSIM;
  else if (strcmp(s, "linear") == 0) in->model = VTG_CREEP_LINEAR;
  else {
    cli_error(cmd, "--model: unknown model '%s' (she, fastsim, linear)", s);
    return -1;
  }
  in->mname = s;
  return 1;
}

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c;
  creep_input *in = user;
  const char *o = argv[*i];
  double *dst = NULL;
  if (strcmp(o, "--ab") == 0) dst = &in->g, in->have_g = 1;
  else if (strcmp(o, "--poisson") == 0) dst = &in->nu;
  else if (strcmp(o, "--semi-axis-a") == 0) dst = &in->a, in->have_forces |= 1;
  else if (strcmp(o, "--semi-axis-b") == 0) dst = &in->b, in->have_forces |= 2;
  else if (strcmp(o, "--load") == 0) dst = &in->N, in->have_forces |= 4;
  else if (strcmp(o, "--friction") == 0) dst = &in->mu;
  else if (strcmp(o, "--shear-modulus") == 0) dst = &in->G;
  else if (strcmp(o, "--xi") == 0) dst = &in->xi;
  else if (strcmp(o, "--eta") == 0) dst = &in->eta;
  else if (strcmp(o, "--phi") == 0) dst = &in->phi;
  else if (strcmp(o, "--model") == 0) return model_option(cmd, argc, argv, i, in);
  else return 0;
  return cli_double_arg(cmd, argc, argv, i, dst) ? -1 : 1;
}

/* The semi-axes and load complete and in range; a/b from them unless --ab is given. 0 or -1 (reported). */
static int check_forces(const char *cmd, creep_input *in)
{
  if (in->have_forces != 7) {
    cli_usage_error(cmd, "creep forces need --semi-axis-a, --semi-axis-b and --load (see --help)");
    return -1;
  }
  if (!(in->a > 0) || !(in->b > 0) || !(in->N >= 0)) {
    cli_error(cmd, "out of range: --semi-axis-a %g and --semi-axis-b %g must be > 0 m, --load %g must be >= 0 N", in->a,
              in->b, in->N);
    return -1;
  }
  if (!in->have_g) in->g = in->a / in->b;
  return 0;
}

int cmd_creep(int argc, char **argv)
{
  static const char *cmd = "creep";
  cli_common c;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  creep_input in = {.g = -1, .a = -1, .b = -1, .N = -1, .model = VTG_CREEP_SHE, .mname = "she"};
  vtg_params_get(c.params, "contact.material.poisson", &in.nu);
  vtg_params_get(c.params, "contact.creep.friction", &in.mu);
  double E;
  vtg_params_get(c.params, "contact.material.young", &E);
  in.G = E / (2.0 * (1.0 + in.nu));
  if (cli_parse_options(&c, cmd, argc, argv, option, &in, CLI_NO_OUT)) goto fail;
  if (in.have_forces && check_forces(cmd, &in)) goto fail;
  if (!in.have_g && !in.have_forces) {
    cli_usage_error(cmd, "give --ab, or the semi-axes, load and creepages (see --help)");
    goto fail;
  }
  double C[4], F[3] = {0, 0, 0};
  int rc = vtg_kalker_coefficients(c.ctx, in.g, in.nu, C);
  if (!rc && in.have_forces)
    rc = vtg_creep_forces(c.ctx, in.model, in.a, in.b, in.N, in.mu, in.G, in.nu, in.xi, in.eta, in.phi, F);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  for (int k = 0; k < 3; ++k) F[k] += 0.0; /* no "-0" in the output */
  cli_rows rows;
  cli_rows_init(&rows);
  cli_rows_number(&rows, "ab", "", in.g);
  cli_rows_number(&rows, "poisson", "", in.nu);
  cli_rows_number(&rows, "C11", "", C[0]);
  cli_rows_number(&rows, "C22", "", C[1]);
  cli_rows_number(&rows, "C23", "", C[2]);
  cli_rows_number(&rows, "C33", "", C[3]);
  if (in.have_forces) {
    cli_rows_text(&rows, "model", in.mname);
    cli_rows_number(&rows, "Fx_N", "N", F[0]);
    cli_rows_number(&rows, "Fy_N", "N", F[1]);
    cli_rows_number(&rows, "Mz_N_m", "N m", F[2]);
  }
  if (c.json) cli_rows_print_json(&rows);
  else if (!c.quiet) cli_rows_print_table(&rows, 8, "%.6g");
  cli_end(&c);
  return 0;
fail:
  cli_end(&c);
  return 1;
}
