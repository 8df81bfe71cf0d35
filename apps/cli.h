/* Shared helpers of the vtgear subcommands: option parsing, --set/case handling, errors, output dir. */
#ifndef VTGEAR_APPS_CLI_H
#define VTGEAR_APPS_CLI_H

#include <stdio.h>
#include "vtgear/vtgear.h"
#include "core/atomic_file.h" /* the library's atomic output files, compiled into the command too */

#define VTG_COMMAND(name, fn, summary) int fn(int argc, char **argv);
#include "commands.def"
#undef VTG_COMMAND

/* The common options every computing subcommand accepts. */
typedef struct {
  int json;            /* --json */
  int quiet;           /* --quiet */
  const char *out_dir; /* --out DIR */
  const char *case_file;
  vtg_context *ctx;
  vtg_params *params;  /* defaults, then the case file, then every --set in order */
} cli_common;

/* Set by the command-line fuzz harness (tests/fuzz/fuzz_cli.c): every subcommand that computes more than a
 * formula stops right after parsing its options (returning as for an error), and cli_make_out_dir and
 * cli_open_out refuse, so that no file is written. 0 in the vtgear command. */
extern int cli_parse_only;

/* The vtgear command: dispatch argv[1] to its subcommand (main.c calls it; so does the fuzz harness). */
int cli_main(int argc, char **argv);

/* Print "vtgear <cmd>: <message>" to stderr; returns 1 (the exit status to use). */
int cli_error(const char *cmd, const char *fmt, ...);
/* A usage error (unknown option, missing or malformed option value): reported as cli_error, and the command's
 * failure exits with status 2 instead of 1 (main asks cli_usage_failed). Returns 2. */
int cli_usage_error(const char *cmd, const char *fmt, ...);
int cli_usage_failed(void);
/* Forget an earlier usage error (cli_main calls it first: the fuzz harness dispatches many command lines). */
void cli_usage_clear(void);
/* The failure recorded on ctx: status text and message to stderr; returns 1. */
int cli_fail(const char *cmd, vtg_context *ctx, int status);

/* Make the context and parameter set. Returns 0 or an exit status. */
int cli_begin(cli_common *c, const char *cmd);
void cli_end(cli_common *c);

/* Try to consume one common option at argv[*i] (--json, --quiet, --out DIR, --set k=v).
 * Returns 1 when consumed (advancing *i past its value), 0 when not a common option, -1 on error
 * (already reported). */
int cli_common_option(cli_common *c, const char *cmd, int argc, char **argv, int *i);

/* A command's own options, tried by cli_parse_options after the common ones: 1 when argv[*i] is one (consumed,
 * *i advanced past its value), 0 when it is not, -1 on an error (already reported). */
typedef int (*cli_option_fn)(cli_common *c, const char *cmd, int argc, char **argv, int *i, void *user);

enum {
  CLI_CASE = 1,       /* a positional argument is the case file (else it is an unknown option) */
  CLI_NO_OUT = 2,     /* the command writes no file: --out is refused after the loop */
  CLI_PARSE_STOP = 4  /* stop (return 1) in the fuzz harness's parse-only mode, after the loop (cli_parse_only) */
};

/* The option loop every command shares: each argument is a common option (cli_common_option), else one of the
 * command's (fn, may be NULL), else the shared tail: an unknown option is a usage error, a positional argument is
 * the case file (CLI_CASE). Then the checks of flags. --help is handled before (cli_help_requested) and
 * --name=value split before (main.c). Returns 0, or 1 after the error was reported. */
int cli_parse_options(cli_common *c, const char *cmd, int argc, char **argv, cli_option_fn fn, void *user, int flags);

/* Parse a value following option argv[*i] as a double; reports and returns -1 on failure. */
int cli_double_arg(const char *cmd, int argc, char **argv, int *i, double *out);
/* The string following option argv[*i]; reports and returns NULL when missing. */
const char *cli_string_arg(const char *cmd, int argc, char **argv, int *i);

/* Load the case file (positional argument) into c->params; 0 or an exit status. */
int cli_load_case(cli_common *c, const char *cmd, const char *path);
/* Apply a parameter by key from an option (e.g. --speed-kmh sets a key); 0 or an exit status. */
int cli_set(cli_common *c, const char *cmd, const char *key, double value);

/* Create a directory and its parents (like mkdir -p); 0 or -1 with errno. */
int cli_mkdirs(const char *path);
/* Create the output directory (and parents) when c->out_dir is set; 0 or an exit status. */
int cli_make_out_dir(cli_common *c, const char *cmd);
/* Refuse --out in a command that writes no file; 0 or an exit status. */
int cli_refuse_out(const cli_common *c, const char *cmd);
/* Open DIR/name for writing, atomically (a temporary file renamed by cli_close_out); reports and returns NULL on
 * failure. */
FILE *cli_open_out(cli_common *c, const char *cmd, const char *name, vtg__afile *a);
/* Flush, check and close the file of cli_open_out, then put it in place; on a failed write reports
 * "cannot write 'DIR/name' (reason)", removes the temporary file and returns 1; else 0. */
int cli_close_out(const char *cmd, vtg__afile *a);
/* The output directory made (cli_make_out_dir), DIR/name opened (cli_open_out) and its header line written (header
 * without the newline); NULL after the error was reported. */
FILE *cli_open_table(cli_common *c, const char *cmd, const char *name, const char *header, vtg__afile *a);
/* Drop a file of cli_open_out after an error (nothing is left behind); safe when never opened. */
void cli_abort_out(vtg__afile *a);
/* Check an integer option: v a whole number in [lo, hi]; reports and returns -1 otherwise. */
int cli_int_value(const char *cmd, const char *opt, double v, double lo, double hi);

/* True when the argument asks for help. */
int cli_is_help(const char *arg);
/* When any argument is --help or -h: call help() and return 1 (the command then exits 0). */
int cli_help_requested(int argc, char **argv, void (*help)(void));

#endif
