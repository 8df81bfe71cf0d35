/* Provenance of the command's outputs: the command line as run, and the JSON object written into
 * summary.json and every --json output that carries one (docs/outputs.md). */
#ifndef VTGEAR_APPS_PROVENANCE_H
#define VTGEAR_APPS_PROVENANCE_H

#include "json.h"
#include "vtgear/vtgear.h"

/* "vtgear <argv[0]> <argv[1]> ..." with arguments quoted for a POSIX shell where needed; static storage
 * (set once by main, cli_command_line() returns it; "" before). */
void cli_set_command_line(int argc, char **argv);
const char *cli_command_line(void);

/* key "provenance": {vtgear_version, abi_version, build_id, case_name, command_line, date_utc,
 * parameters: {key: value}} (numbers for real and integer keys, strings otherwise). */
void json_provenance(json_writer *w, const vtg_params *params);
/* The same object without its key (a value of a result row, apps/rows.h). */
void json_provenance_value(json_writer *w, const vtg_params *params);

#endif
