/* vtgear mesh-stiffness [CASE] [--set gear.*=...] [--json] [--out DIR]: gear pair geometry and the
 * mesh stiffness over one mesh cycle. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "rows.h"

#define PI 3.14159265358979323846

static void help(void)
{
  printf("usage: vtgear mesh-stiffness [CASE] [--set gear.key=value ...] [--json] [--out DIR] [--quiet]\n"
         "  Geometry of the gear pair (ISO 21771) and its time-varying mesh stiffness over one mesh cycle\n"
         "  (model gear.mesh_stiffness_model; default potential-energy with face-width slicing), with the\n"
         "  ISO 6336-1 method B estimate for comparison. Every gear.* key can be set (see `vtgear params`).\n"
         "  --json     one object: helix_angle_deg, contact ratios, radii, mesh_stiffness_{mean,min,max}_N_per_m,\n"
         "             mesh_stiffness_iso6336_N_per_m, and the table (angle_rad, stiffness_N_per_m)\n"
         "  --out DIR  writes DIR/mesh_stiffness.csv (angle_rad, mesh_cycle_fraction, stiffness_N_per_m,\n"
         "             pairs_mid_face, contact_length_m) and DIR/tooth_pair.csv (the single-pair stiffness per\n"
         "             unit face width along the path of contact and its nine compliances)\n");
}

static const char *const quantities[] = {
  "helix_angle", "base_helix_angle", "transverse_module", "transverse_pressure_angle", "working_pressure_angle",
  "reference_radius_pinion", "reference_radius_wheel", "base_radius_pinion", "base_radius_wheel", "tip_radius_pinion",
  "tip_radius_wheel", "root_radius_pinion", "root_radius_wheel", "transverse_base_pitch", "length_of_contact",
  "contact_ratio_transverse", "contact_ratio_overlap", "contact_ratio_total", "ratio", "mesh_stiffness_mean",
  "mesh_stiffness_min", "mesh_stiffness_max", "mesh_stiffness_iso6336", "single_stiffness_iso6336", "mass_pinion",
  "mass_wheel", "inertia_pinion", "inertia_wheel", "equivalent_mass", "mesh_damping"};

/* JSON names with units */
static const char *const json_names[] = {
  "helix_angle_rad", "base_helix_angle_rad", "transverse_module_m", "transverse_pressure_angle_rad",
  "working_pressure_angle_rad", "reference_radius_pinion_m", "reference_radius_wheel_m", "base_radius_pinion_m",
  "base_radius_wheel_m", "tip_radius_pinion_m", "tip_radius_wheel_m", "root_radius_pinion_m", "root_radius_wheel_m",
  "transverse_base_pitch_m", "length_of_contact_m", "contact_ratio_transverse", "contact_ratio_overlap",
  "contact_ratio_total", "ratio", "mesh_stiffness_mean_N_per_m", "mesh_stiffness_min_N_per_m",
  "mesh_stiffness_max_N_per_m", "mesh_stiffness_iso6336_N_per_m", "single_stiffness_iso6336_N_per_m",
  "mass_pinion_kg", "mass_wheel_kg", "inertia_pinion_kg_m2", "inertia_wheel_kg_m2", "equivalent_mass_kg",
  "mesh_damping_N_s_per_m"};

/* SI units of the quantities (the suffixes of json_names) */
static const char *const units[] = {
  "rad", "rad", "m", "rad", "rad", "m", "m", "m", "m", "m", "m", "m", "m", "m", "m", "", "", "", "", "N/m", "N/m", "N/m",
  "N/m", "N/m", "kg", "kg", "kg m^2", "kg m^2", "kg", "N s/m"};

typedef struct {
  size_t n;
  const double *angle, *k;
} stiffness_table;

static void table_json(json_writer *w, const void *user)
{
  const stiffness_table *t = user;
  json_object_begin(w);
  json_key(w, "angle_rad");
  json_array_begin(w);
  for (size_t i = 0; i < t->n; ++i) json_number(w, t->angle[i]);
  json_array_end(w);
  json_key(w, "stiffness_N_per_m");
  json_array_begin(w);
  for (size_t i = 0; i < t->n; ++i) json_number(w, t->k[i]);
  json_array_end(w);
  json_object_end(w);
}

/* The table view of the rows: row 2 + i holds quantities[i] in SI units. */
static void print_table(const cli_rows *o, size_t n)
{
  double val[sizeof quantities / sizeof quantities[0]];
  for (size_t i = 0; i < sizeof val / sizeof val[0]; ++i) val[i] = o->row[2 + i].value;
  printf("gear pair (ISO 21771 geometry)\n");
  printf("  %-28s %12.4f deg\n", "helix angle", val[0] * 180.0 / PI);
  printf("  %-28s %12.4f deg\n", "base helix angle", val[1] * 180.0 / PI);
  printf("  %-28s %12.4f deg\n", "transverse pressure angle", val[3] * 180.0 / PI);
  printf("  %-28s %12.4f deg\n", "working pressure angle", val[4] * 180.0 / PI);
  for (size_t i = 5; i < 15; ++i) printf("  %-28s %12.4f mm\n", quantities[i], val[i] * 1e3);
  for (size_t i = 15; i < 19; ++i) printf("  %-28s %12.4f\n", quantities[i], val[i]);
  printf("mesh stiffness over one mesh cycle (%zu points)\n", n);
  for (size_t i = 19; i < 24; ++i) printf("  %-28s %12.4e N/m\n", quantities[i], val[i]);
  printf("  %-28s %12.4f\n", "mean / ISO 6336 method B", val[19] / val[22]);
  for (size_t i = 24; i < 26; ++i) printf("  %-28s %12.4f kg\n", quantities[i], val[i]);
  for (size_t i = 26; i < 28; ++i) printf("  %-28s %12.4f kg m^2\n", quantities[i], val[i]);
  printf("  %-28s %12.4f kg\n", quantities[28], val[28]);
  printf("  %-28s %12.4e N s/m\n", quantities[29], val[29]);
}

int cmd_mesh_stiffness(int argc, char **argv)
{
  cli_common c;
  const char *cmd = "mesh-stiffness";
  vtg_gear_pair *pair = NULL;
  double *ang = NULL, *k = NULL;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, cmd)) return 1;
  if (cli_parse_options(&c, cmd, argc, argv, NULL, NULL, CLI_CASE | CLI_PARSE_STOP)) goto fail;
  int rc = vtg_gear_pair_create(c.ctx, c.params, &pair);
  if (rc) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  size_t nq = sizeof quantities / sizeof quantities[0];
  double val[sizeof quantities / sizeof quantities[0]];
  for (size_t i = 0; i < nq; ++i) vtg_gear_pair_get(pair, quantities[i], &val[i]);
  size_t n = 0;
  vtg_gear_pair_stiffness_table(pair, NULL, NULL, 0, &n);
  ang = malloc(n * sizeof *ang);
  k = malloc(n * sizeof *k);
  if (!ang || !k) {
    cli_error(cmd, "out of memory");
    goto fail;
  }
  if ((rc = vtg_gear_pair_stiffness_table(pair, ang, k, n, NULL))) {
    cli_fail(cmd, c.ctx, rc);
    goto fail;
  }
  if (c.out_dir) {
    vtg__afile fa;
    FILE *f = cli_open_table(&c, cmd, "mesh_stiffness.csv",
                             "angle_rad,mesh_cycle_fraction,stiffness_N_per_m,pairs_mid_face,contact_length_m", &fa);
    if (!f) goto fail;
    for (size_t i = 0; i < n; ++i) {
      size_t pairs = 0;
      double len = 0;
      vtg_gear_pair_contact(pair, ang[i], &pairs, &len);
      fprintf(f, "%.10g,%.8f,%.8g,%zu,%.8g\n", ang[i], (double)i / (double)n, k[i], pairs, len);
    }
    if (cli_close_out(cmd, &fa)) goto fail;
    f = cli_open_table(&c, cmd, "tooth_pair.csv",
                       "s_m,k_pair_N_per_m_per_m,c_hertz,c_bending_pinion,c_shear_pinion,c_axial_pinion,"
                       "c_fillet_pinion,c_bending_wheel,c_shear_wheel,c_axial_wheel,c_fillet_wheel",
                       &fa);
    if (!f) goto fail;
    double ga = 0;
    vtg_gear_pair_get(pair, "length_of_contact", &ga);
    for (int i = 0; i <= 100; ++i) {
      double s = ga * i / 100.0, kp, parts[9];
      if (vtg_gear_pair_tooth_pair_stiffness(pair, s, &kp, parts)) continue;
      fprintf(f, "%.8g,%.8g", s, kp);
      for (int j = 0; j < 9; ++j) fprintf(f, ",%.6g", parts[j]);
      fprintf(f, "\n");
    }
    if (cli_close_out(cmd, &fa)) goto fail;
  }
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_number(&o, "helix_angle_deg", "deg", val[0] * 180.0 / PI);
  cli_rows_number(&o, "working_pressure_angle_deg", "deg", val[4] * 180.0 / PI);
  for (size_t i = 0; i < nq; ++i) cli_rows_number(&o, json_names[i], units[i], val[i]);
  stiffness_table tab = {n, ang, k};
  cli_rows_json_fn(&o, "table", table_json, &tab);
  if (c.json) cli_rows_print_json(&o);
  else if (!c.quiet) print_table(&o, n);
  free(ang);
  free(k);
  vtg_gear_pair_destroy(pair);
  cli_end(&c);
  return 0;
fail:
  free(ang);
  free(k);
  vtg_gear_pair_destroy(pair);
  cli_end(&c);
  return 1;
}
