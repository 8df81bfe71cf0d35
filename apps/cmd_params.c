/* vtgear params [--json] [--set k=v ...] [CASE]: the registry as a table or JSON. */
#include <math.h>
#include <string.h>
#include "cli.h"
#include "json.h"

static const char *kind_name(int kind)
{
  switch (kind) {
  case VTG_PARAM_REAL: return "real";
  case VTG_PARAM_INT: return "int";
  case VTG_PARAM_CHOICE: return "choice";
  default: return "string";
  }
}

static void help(void)
{
  printf("usage: vtgear params [CASE] [--set key=value ...] [--json] [--markdown]\n"
         "  List every parameter: key, SI unit, default, bounds, description (and source).\n"
         "  With CASE or --set the 'value' column shows the resulting set.\n"
         "  --json      {\"params\": [{\"key\", \"unit\", \"kind\", \"default\", \"min\", \"max\", \"value\",\n"
         "              \"choices\", \"description\", \"source\"}, ...]}; unbounded limits are null\n"
         "  --markdown  the table of docs/parameters.md\n");
}

/* One Markdown table cell: '|' inside the text would split the row, so it is written as '\|'. */
static void md_cell(const char *text)
{
  fputs(" ", stdout);
  for (const char *c = text; *c; ++c) {
    if (*c == '|') fputc('\\', stdout);
    fputc(*c, stdout);
  }
  fputs(" |", stdout);
}

static void print_markdown(void)
{
  printf("| key | unit | default | min | max | description | source |\n|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < vtg_param_count(); ++i) {
    int k = vtg_param_kind(i);
    char key[256], def[128] = "", lo[64] = "", hi[64] = "";
    if (k == VTG_PARAM_REAL || k == VTG_PARAM_INT) {
      snprintf(def, sizeof def, "%.6g", vtg_param_default(i));
      if (isfinite(vtg_param_min(i))) snprintf(lo, sizeof lo, "%.6g", vtg_param_min(i));
      if (isfinite(vtg_param_max(i))) snprintf(hi, sizeof hi, "%.6g", vtg_param_max(i));
    } else if (k == VTG_PARAM_CHOICE) {
      snprintf(def, sizeof def, "%s", vtg_param_default_text(i));
    } else {
      snprintf(def, sizeof def, "\"%.60s\"", vtg_param_default_text(i));
    }
    snprintf(key, sizeof key, "`%s`", vtg_param_key(i));
    fputs("|", stdout);
    md_cell(key);
    md_cell(vtg_param_unit(i));
    md_cell(def);
    md_cell(lo);
    md_cell(k == VTG_PARAM_CHOICE ? vtg_param_choices(i) : hi);
    md_cell(vtg_param_description(i));
    md_cell(vtg_param_source(i));
    fputs("\n", stdout);
  }
}

static int option(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user)
{
  (void)c, (void)cmd, (void)argc;
  if (strcmp(argv[*i], "--markdown") != 0) return 0;
  *(int *)user = 1;
  return 1;
}

int cmd_params(int argc, char **argv)
{
  cli_common c;
  int markdown = 0;
  if (cli_help_requested(argc, argv, help)) return 0;
  if (cli_begin(&c, "params")) return 1;
  if (cli_parse_options(&c, "params", argc, argv, option, &markdown, CLI_CASE | CLI_NO_OUT)) goto fail;
  if (markdown) {
    print_markdown();
  } else if (c.json) {
    json_writer w;
    json_begin(&w, stdout);
    json_object_begin(&w);
    json_key(&w, "params");
    json_array_begin(&w);
    for (size_t i = 0; i < vtg_param_count(); ++i) {
      int k = vtg_param_kind(i);
      const char *key = vtg_param_key(i);
      json_object_begin(&w);
      json_kv_string(&w, "key", key);
      json_kv_string(&w, "unit", vtg_param_unit(i));
      json_kv_string(&w, "kind", kind_name(k));
      char text[1024];
      vtg_params_get_text(c.params, key, text, sizeof text, NULL);
      if (k == VTG_PARAM_REAL || k == VTG_PARAM_INT) {
        double v = 0;
        vtg_params_get(c.params, key, &v);
        json_kv_number(&w, "default", vtg_param_default(i));
        json_kv_number_or_null(&w, "min", vtg_param_min(i)); /* +-inf -> null */
        json_kv_number_or_null(&w, "max", vtg_param_max(i));
        json_kv_number(&w, "value", v);
      } else {
        json_kv_string(&w, "default", vtg_param_default_text(i));
        json_key(&w, "min");
        json_null(&w);
        json_key(&w, "max");
        json_null(&w);
        json_kv_string(&w, "value", text);
      }
      if (k == VTG_PARAM_CHOICE) json_kv_string(&w, "choices", vtg_param_choices(i));
      json_kv_string(&w, "description", vtg_param_description(i));
      json_kv_string(&w, "source", vtg_param_source(i));
      json_object_end(&w);
    }
    json_array_end(&w);
    json_object_end(&w);
    json_end(&w);
  } else {
    printf("%-40s %-10s %-7s %-14s %-12s %-12s %s\n", "key", "unit", "kind", "value", "min", "max", "description");
    for (size_t i = 0; i < vtg_param_count(); ++i) {
      int k = vtg_param_kind(i);
      char text[1024], lo[32] = "-", hi[32] = "-";
      vtg_params_get_text(c.params, vtg_param_key(i), text, sizeof text, NULL);
      if (k == VTG_PARAM_REAL || k == VTG_PARAM_INT) {
        double v;
        vtg_params_get(c.params, vtg_param_key(i), &v);
        snprintf(text, sizeof text, "%.6g", v);
        if (isfinite(vtg_param_min(i))) snprintf(lo, sizeof lo, "%.6g", vtg_param_min(i));
        if (isfinite(vtg_param_max(i))) snprintf(hi, sizeof hi, "%.6g", vtg_param_max(i));
      }
      printf("%-40s %-10s %-7s %-14s %-12s %-12s %s\n", vtg_param_key(i), vtg_param_unit(i), kind_name(k), text, lo, hi,
             vtg_param_description(i));
    }
  }
  cli_end(&c);
  return 0;
fail:
  cli_end(&c);
  return 1;
}
