/* Provenance of an output file: version, ABI, build id, case name, date, command line, parameters. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "solver/provenance.h"
#include "vtgear/core.h"
#include "vtgear/output.h"

void vtg__provenance_init(vtg__provenance *pv, const vtg_params *params, const char *command_line, size_t n_summary,
                          const char *const *summary_names, const double *summary_values)
{
  memset(pv, 0, sizeof *pv);
  pv->params = params;
  pv->command_line = command_line;
  if (summary_names && summary_values) {
    pv->n_summary = n_summary;
    pv->summary_names = summary_names;
    pv->summary_values = summary_values;
  }
  time_t now = time(NULL);
  struct tm tm;
  if (gmtime_r(&now, &tm)) strftime(pv->date_utc, sizeof pv->date_utc, "%Y-%m-%dT%H:%M:%SZ", &tm);
  if (!params || vtg_params_get_text(params, "core.case_name", pv->case_name, sizeof pv->case_name, NULL))
    pv->case_name[0] = '\0';
}

void vtg__provenance_param(const vtg__provenance *pv, size_t i, char *buf, size_t size)
{
  if (size) buf[0] = '\0';
  if (!pv->params || vtg_params_get_text(pv->params, vtg_param_key(i), buf, size, NULL)) {
    if (size) buf[0] = '\0';
  }
}

/* A value on one line: newlines and tabs become spaces (a tab would end a binary header's name field). */
static int put_line_text(FILE *f, const char *s)
{
  for (; s && *s; ++s)
    if (fputc(*s == '\n' || *s == '\r' || *s == '\t' ? ' ' : *s, f) == EOF) return 0;
  return 1;
}

int vtg__provenance_lines(FILE *f, const vtg__provenance *pv, const char *lead, const char *join)
{
  int ok = fprintf(f, "%svtgear_version=%s%sabi_version=%d%sbuild_id=%s%scase_name=", lead, vtg_version_string(),
                   join, vtg_abi_version(), join, vtg_build_id(), join) > 0;
  ok = ok && put_line_text(f, pv->case_name) && fprintf(f, "%sdate_utc=%s\n", join, pv->date_utc) > 0;
  if (ok && pv->command_line)
    ok = fprintf(f, "%scommand_line=", lead) > 0 && put_line_text(f, pv->command_line) && fputc('\n', f) != EOF;
  char num[40];
  for (size_t i = 0; i < pv->n_summary && ok; ++i) {
    vtg_format_double(pv->summary_values[i], num, sizeof num);
    ok = fprintf(f, "%ssummary ", lead) > 0 && put_line_text(f, pv->summary_names[i]) && fprintf(f, "=%s\n", num) > 0;
  }
  if (pv->params) {
    char text[4096];
    for (size_t i = 0; i < vtg_param_count() && ok; ++i) {
      vtg__provenance_param(pv, i, text, sizeof text);
      ok = fprintf(f, "%sparameter %s=", lead, vtg_param_key(i)) > 0 && put_line_text(f, text) && fputc('\n', f) != EOF;
    }
  }
  return ok;
}
