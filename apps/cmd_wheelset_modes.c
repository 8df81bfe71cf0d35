/* vtgear wheelset-modes [CASE] [--set k=v ...] [--json] [--save FILE]: the wheelset's free-free modes. */
#include <math.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

static void help(void)
{
  printf("usage: vtgear wheelset-modes [CASE] [--set key=value ...] [--json] [--save FILE]\n"
         "  Build the wheelset (built-in FE model from the wheelset.* keys, or wheelset.modes_file) and list its\n"
         "  elastic free-free modes: frequency, type (bending, torsion, axial, umbrella, rocking, web-radial,\n"
         "  web-torsion) and dominant motion, with the rigid-body mass and inertias of the model.\n"
         "  --json       one object: {\"model\", \"mass_kg\", \"Ixx_kg_m2\", \"Iyy_kg_m2\", \"Izz_kg_m2\",\n"
         "               \"y_com_m\", \"table3\": {...}, \"modes\": [{\"index\", \"f_Hz\", \"type\", \"dominant\"}, ...]}\n"
         "  --save FILE  also write the modes in the modal file format (docs/wheelset.md)\n");
}

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c;
  const char **save = user;
  if (strcmp(argv[*i], "--save") != 0) return 0;
  return (*save = cli_string_arg(cmd, argc, argv, i)) ? 1 : -1;
}

static void modes_json(json_writer *w, const void *user)
{
  const vtg_wheelset *ws = user;
  json_array_begin(w);
  for (size_t k = 0; k < vtg_wheelset_mode_count(ws); ++k) {
    double f = 0;
    vtg_wheelset_mode_frequency(ws, k, &f);
    json_object_begin(w);
    json_kv_int(w, "index", (long long)k + 1);
    json_kv_number(w, "f_Hz", f);
    json_kv_string(w, "type", vtg_wheelset_mode_type(ws, k));
    json_kv_string(w, "dominant", vtg_wheelset_mode_description(ws, k));
    json_object_end(w);
  }
  json_array_end(w);
}

static void print_table(const cli_rows *o, const vtg_wheelset *ws)
{
#define V(name) cli_rows_value(o, name)
#define T(name) cli_rows_value_in(o, "table3", name)
  printf("wheelset (%s): mass %.1f kg, Ixx %.1f, Iyy %.1f, Izz %.1f kg m^2 "
         "(paper Table 3: %.0f kg, %.0f, %.0f, %.0f)\n",
         cli_rows_str(o, "model"), V("mass_kg"), V("Ixx_kg_m2"), V("Iyy_kg_m2"), V("Izz_kg_m2"), T("mass_kg"),
         T("Ixx_kg_m2"), T("Iyy_kg_m2"), T("Izz_kg_m2"));
  if (isfinite(V("y_com_m"))) printf("centre of mass at y = %+.4f m (toward the gear side when > 0)\n", V("y_com_m"));
#undef V
#undef T
  printf("%4s %10s  %-12s %s\n", "mode", "f_Hz", "type", "dominant motion");
  for (size_t k = 0; k < vtg_wheelset_mode_count(ws); ++k) {
    double f = 0;
    vtg_wheelset_mode_frequency(ws, k, &f);
    printf("%4zu %10.2f  %-12s %s\n", k + 1, f, vtg_wheelset_mode_type(ws, k), vtg_wheelset_mode_description(ws, k));
  }
}

int cmd_wheelset_modes(int argc, char **argv)
{
  static const char *cmd = "wheelset-modes";
  cli_common c;
  const char *save = NULL;
  vtg_wheelset *ws = NULL;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  if (cli_parse_options(&c, cmd, argc, argv, option, &save, CLI_CASE | CLI_NO_OUT | CLI_PARSE_STOP)) goto fail;
  int rc = vtg_wheelset_create(c.ctx, c.params, &ws);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  if (save && (rc = vtg_wheelset_save_modes(ws, save))) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  double mp[5], t3[4] = {NAN, NAN, NAN, NAN};
  vtg_wheelset_model_mass_properties(ws, mp);
  vtg_params_get(c.params, "wheelset.mass", &t3[0]);
  vtg_params_get(c.params, "wheelset.inertia_xx", &t3[1]);
  vtg_params_get(c.params, "wheelset.inertia_yy", &t3[2]);
  vtg_params_get(c.params, "wheelset.inertia_zz", &t3[3]);
  static const char *const mass_name[4] = {"mass_kg", "Ixx_kg_m2", "Iyy_kg_m2", "Izz_kg_m2"};
  static const char *const mass_unit[4] = {"kg", "kg m^2", "kg m^2", "kg m^2"};
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_text(&o, "model", vtg_wheelset_is_rigid(ws) ? "rigid" : "flexible");
  for (int k = 0; k < 4; ++k) cli_rows_number(&o, mass_name[k], mass_unit[k], mp[k]);
  cli_rows_number_or_null(&o, "y_com_m", "m", mp[4]); /* null: a modes file gives no centre of mass */
  cli_rows_group(&o, "table3");
  for (int k = 0; k < 4; ++k) cli_rows_number(&o, mass_name[k], mass_unit[k], t3[k]);
  cli_rows_group(&o, NULL);
  cli_rows_json_fn(&o, "modes", modes_json, ws);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, ws);
  vtg_wheelset_destroy(ws);
  cli_end(&c);
  return 0;
fail:
  vtg_wheelset_destroy(ws);
  cli_end(&c);
  return 1;
}
