/* Provenance of the command's outputs (apps/provenance.h). */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <time.h>
#include "provenance.h"

static char command_line[8192];

void cli_set_command_line(int argc, char **argv)
{
  size_t at = (size_t)snprintf(command_line, sizeof command_line, "vtgear");
  for (int i = 0; i < argc && at < sizeof command_line; ++i) {
    const char *a = argv[i];
    int plain = *a != '\0';
    for (const char *p = a; *p && plain; ++p)
      plain = strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=.,/:+@%", *p) != NULL;
    if (plain) {
      at += (size_t)snprintf(command_line + at, sizeof command_line - at, " %s", a);
      continue;
    }
    at += (size_t)snprintf(command_line + at, sizeof command_line - at, " '");
    for (const char *p = a; *p && at < sizeof command_line; ++p)
      at += (size_t)snprintf(command_line + at, sizeof command_line - at, *p == '\'' ? "'\\''" : "%c", *p);
    if (at < sizeof command_line) at += (size_t)snprintf(command_line + at, sizeof command_line - at, "'");
  }
}

const char *cli_command_line(void) { return command_line; }

void json_provenance(json_writer *w, const vtg_params *params)
{
  json_key(w, "provenance");
  json_provenance_value(w, params);
}

void json_provenance_value(json_writer *w, const vtg_params *params)
{
  char text[4096] = "", date[32] = "";
  time_t now = time(NULL);
  struct tm tm;
  if (gmtime_r(&now, &tm)) strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
  json_object_begin(w);
  json_kv_string(w, "vtgear_version", vtg_version_string());
  json_kv_int(w, "abi_version", vtg_abi_version());
  json_kv_string(w, "build_id", vtg_build_id());
  if (vtg_params_get_text(params, "core.case_name", text, sizeof text, NULL)) text[0] = '\0';
  json_kv_string(w, "case_name", text);
  json_kv_string(w, "command_line", command_line);
  json_kv_string(w, "date_utc", date);
  json_key(w, "parameters");
  json_object_begin(w);
  for (size_t i = 0; i < vtg_param_count(); ++i) {
    const char *key = vtg_param_key(i);
    double v;
    if (vtg_param_kind(i) == VTG_PARAM_REAL || vtg_param_kind(i) == VTG_PARAM_INT) {
      if (vtg_params_get(params, key, &v) == VTG_OK) json_kv_number(w, key, v);
    } else if (vtg_params_get_text(params, key, text, sizeof text, NULL) == VTG_OK) {
      json_kv_string(w, key, text);
    }
  }
  json_object_end(w);
  json_object_end(w);
}
