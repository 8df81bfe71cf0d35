/* The results of a subcommand as one list of rows (name, value, unit) that feeds both its table and its --json
 * object: the figures are computed once, into the list, and both outputs are views of it. */
#ifndef VTGEAR_APPS_ROWS_H
#define VTGEAR_APPS_ROWS_H

#include <stddef.h>
#include <stdio.h>
#include "json.h"

#define CLI_ROWS_MAX 96

enum { CLI_ROW_NUMBER, CLI_ROW_NUMBER_OR_NULL, CLI_ROW_INT, CLI_ROW_TEXT, CLI_ROW_JSON };

typedef void (*cli_row_json_fn)(json_writer *w, const void *user);

typedef struct {
  const char *name;  /* the JSON key and table label (SI unit suffix included, e.g. "a_m") */
  const char *unit;  /* unit of the value, "" for a ratio or text */
  const char *group; /* JSON: rows of one group sit in a nested object of that name; NULL at the top */
  int kind;          /* CLI_ROW_...: NUMBER (non-finite is an error), NUMBER_OR_NULL (null has a meaning),
                        INT, TEXT (NULL text: null), JSON (written by fn, e.g. an array) */
  int json;          /* written in the JSON object (1) or shown in the table only (0) */
  double value;
  const char *text;
  cli_row_json_fn fn;
  const void *user;
} cli_row;

typedef struct {
  cli_row row[CLI_ROWS_MAX];
  size_t n;
  const char *group; /* the group of the rows added next (cli_rows_group) */
} cli_rows;

void cli_rows_init(cli_rows *r);
/* Rows added from now on belong to JSON group `name` (NULL: the top level). */
void cli_rows_group(cli_rows *r, const char *name);
void cli_rows_number(cli_rows *r, const char *name, const char *unit, double v);
void cli_rows_number_or_null(cli_rows *r, const char *name, const char *unit, double v);
void cli_rows_int(cli_rows *r, const char *name, long long v);
void cli_rows_text(cli_rows *r, const char *name, const char *text);
void cli_rows_json_fn(cli_rows *r, const char *name, cli_row_json_fn fn, const void *user);
/* A figure of the table that the JSON object does not carry. */
void cli_rows_table_only(cli_rows *r, const char *name, const char *unit, double v);

/* The row called name (NULL when none) and its value (NaN when none); _in: the row of that name in a group. */
const cli_row *cli_rows_find(const cli_rows *r, const char *name);
const cli_row *cli_rows_find_in(const cli_rows *r, const char *group, const char *name);
double cli_rows_value_in(const cli_rows *r, const char *group, const char *name);
double cli_rows_value(const cli_rows *r, const char *name);
const char *cli_rows_str(const cli_rows *r, const char *name);

/* The JSON rows as one object on stdout (on f), with its final newline; _file: 0, or -1 on a write error. */
void cli_rows_print_json(const cli_rows *r);
int cli_rows_json_file(const cli_rows *r, FILE *f);
/* Write the JSON rows as key-value pairs into the object open on w. */
void cli_rows_write_json(const cli_rows *r, json_writer *w);
/* Every row of the list, "%-<width>s <value>\n": numbers through num_fmt (e.g. "%.6g"), text as it is. */
void cli_rows_print_table(const cli_rows *r, int width, const char *num_fmt);

#endif
