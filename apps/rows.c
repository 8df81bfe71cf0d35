/* Result rows of a subcommand (apps/rows.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "rows.h"

void cli_rows_init(cli_rows *r)
{
  r->n = 0;
  r->group = NULL;
}

void cli_rows_group(cli_rows *r, const char *name) { r->group = name; }

/* The next row; the list is sized for the largest command (CLI_ROWS_MAX), a further row is dropped. */
static cli_row *add(cli_rows *r, const char *name, const char *unit, int kind)
{
  static cli_row spare;
  cli_row *row = r->n < CLI_ROWS_MAX ? &r->row[r->n++] : &spare;
  memset(row, 0, sizeof *row);
  row->name = name;
  row->unit = unit ? unit : "";
  row->group = r->group;
  row->kind = kind;
  row->json = 1;
  row->value = NAN;
  return row;
}

void cli_rows_number(cli_rows *r, const char *name, const char *unit, double v)
{
  add(r, name, unit, CLI_ROW_NUMBER)->value = v;
}

void cli_rows_number_or_null(cli_rows *r, const char *name, const char *unit, double v)
{
  add(r, name, unit, CLI_ROW_NUMBER_OR_NULL)->value = v;
}

void cli_rows_int(cli_rows *r, const char *name, long long v) { add(r, name, "", CLI_ROW_INT)->value = (double)v; }

void cli_rows_text(cli_rows *r, const char *name, const char *text) { add(r, name, "", CLI_ROW_TEXT)->text = text; }

void cli_rows_json_fn(cli_rows *r, const char *name, cli_row_json_fn fn, const void *user)
{
  cli_row *row = add(r, name, "", CLI_ROW_JSON);
  row->fn = fn;
  row->user = user;
}

void cli_rows_table_only(cli_rows *r, const char *name, const char *unit, double v)
{
  cli_row *row = add(r, name, unit, CLI_ROW_NUMBER);
  row->value = v;
  row->json = 0;
}

const cli_row *cli_rows_find(const cli_rows *r, const char *name)
{
  for (size_t i = 0; i < r->n; ++i)
    if (strcmp(r->row[i].name, name) == 0) return &r->row[i];
  return NULL;
}

const cli_row *cli_rows_find_in(const cli_rows *r, const char *group, const char *name)
{
  for (size_t i = 0; i < r->n; ++i)
    if (r->row[i].group && strcmp(r->row[i].group, group) == 0 && strcmp(r->row[i].name, name) == 0) return &r->row[i];
  return NULL;
}

double cli_rows_value_in(const cli_rows *r, const char *group, const char *name)
{
  const cli_row *row = cli_rows_find_in(r, group, name);
  return row ? row->value : NAN;
}

double cli_rows_value(const cli_rows *r, const char *name)
{
  const cli_row *row = cli_rows_find(r, name);
  return row ? row->value : NAN;
}

const char *cli_rows_str(const cli_rows *r, const char *name)
{
  const cli_row *row = cli_rows_find(r, name);
  return row && row->text ? row->text : "";
}

static void write_row(const cli_row *row, json_writer *w)
{
  json_key(w, row->name);
  switch (row->kind) {
  case CLI_ROW_NUMBER: json_number(w, row->value); break;
  case CLI_ROW_NUMBER_OR_NULL: json_number_or_null(w, row->value); break;
  case CLI_ROW_INT: json_int(w, (long long)row->value); break;
  case CLI_ROW_TEXT:
    if (row->text) json_string(w, row->text);
    else json_null(w);
    break;
  default: row->fn(w, row->user);
  }
}

void cli_rows_write_json(const cli_rows *r, json_writer *w)
{
  const char *open = NULL; /* the group whose object is open */
  for (size_t i = 0; i < r->n; ++i) {
    const cli_row *row = &r->row[i];
    if (!row->json) continue;
    const int same = open && row->group && strcmp(open, row->group) == 0;
    if (open && !same) {
      json_object_end(w);
      open = NULL;
    }
    if (row->group && !same) {
      json_key(w, row->group);
      json_object_begin(w);
      open = row->group;
    }
    write_row(row, w);
  }
  if (open) json_object_end(w);
}

int cli_rows_json_file(const cli_rows *r, FILE *f)
{
  json_writer w;
  json_begin(&w, f);
  json_object_begin(&w);
  cli_rows_write_json(r, &w);
  json_object_end(&w);
  json_end(&w);
  return ferror(f) ? -1 : 0;
}

void cli_rows_print_json(const cli_rows *r) { cli_rows_json_file(r, stdout); }

void cli_rows_print_table(const cli_rows *r, int width, const char *num_fmt)
{
  for (size_t i = 0; i < r->n; ++i) {
    const cli_row *row = &r->row[i];
    printf("%-*s ", width, row->name);
    if (row->kind == CLI_ROW_TEXT) printf("%s", row->text ? row->text : "");
    else printf(num_fmt, row->value);
    printf("\n");
  }
}
