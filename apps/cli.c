/* Shared helpers of the vtgear subcommands. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "cli.h"

static void vreport(const char *cmd, const char *fmt, va_list ap)
{
  fprintf(stderr, "vtgear %s: ", cmd);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
}

int cli_error(const char *cmd, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vreport(cmd, fmt, ap);
  va_end(ap);
  return 1;
}

static int usage_failed;

int cli_usage_error(const char *cmd, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vreport(cmd, fmt, ap);
  va_end(ap);
  usage_failed = 1;
  return 2;
}

int cli_usage_failed(void) { return usage_failed; }
void cli_usage_clear(void) { usage_failed = 0; }

int cli_fail(const char *cmd, vtg_context *ctx, int status)
{
  return cli_error(cmd, "%s (%s)", ctx ? vtg_context_last_message(ctx) : "", vtg_status_string(status));
}

int cli_begin(cli_common *c, const char *cmd)
{
  memset(c, 0, sizeof *c);
  int rc = vtg_context_create(&c->ctx);
  if (rc) return cli_error(cmd, "cannot create context (%s)", vtg_status_string(rc));
  rc = vtg_params_create(c->ctx, &c->params);
  if (rc) return cli_fail(cmd, c->ctx, rc);
  return 0;
}

void cli_end(cli_common *c)
{
  vtg_params_destroy(c->params);
  vtg_context_destroy(c->ctx);
  c->params = NULL;
  c->ctx = NULL;
}

const char *cli_string_arg(const char *cmd, int argc, char **argv, int *i)
{
  if (*i + 1 >= argc) {
    cli_usage_error(cmd, "option %s needs a value", argv[*i]);
    return NULL;
  }
  ++*i;
  return argv[*i];
}

int cli_double_arg(const char *cmd, int argc, char **argv, int *i, double *out)
{
  const char *opt = argv[*i];
  const char *s = cli_string_arg(cmd, argc, argv, i);
  if (!s) return -1;
  errno = 0;
  char *end = NULL;
  double v = strtod(s, &end);
  if (end == s || *end || errno == ERANGE) {
    cli_usage_error(cmd, "option %s: '%s' is not a number", opt, s);
    return -1;
  }
  *out = v;
  return 0;
}

/* A --set assignment the command line cannot mean (exit 2): not key=value, or a value that is not a number for a
 * real or integer key. A value out of bounds, a choice not allowed and an unknown key are refused inputs (1). */
static int set_is_malformed(const char *s, int rc)
{
  if (rc != VTG_E_PARSE) return 0;
  const char *eq = strchr(s, '=');
  if (!eq || eq == s) return 1;
  char key[256];
  size_t n = (size_t)(eq - s), idx;
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) --n;
  if (n >= sizeof key) return 0;
  memcpy(key, s, n);
  key[n] = '\0';
  if (vtg_param_find(key, &idx)) return 0;
  return vtg_param_kind(idx) == VTG_PARAM_REAL || vtg_param_kind(idx) == VTG_PARAM_INT;
}

int cli_common_option(cli_common *c, const char *cmd, int argc, char **argv, int *i)
{
  const char *a = argv[*i];
  if (strcmp(a, "--json") == 0) {
    c->json = 1;
    return 1;
  }
  if (strcmp(a, "--quiet") == 0) {
    c->quiet = 1;
    return 1;
  }
  if (strcmp(a, "--out") == 0) {
    c->out_dir = cli_string_arg(cmd, argc, argv, i);
    if (c->out_dir && !c->out_dir[0]) {
      cli_error(cmd, "option --out: the directory name is empty");
      return -1;
    }
    return c->out_dir ? 1 : -1;
  }
  if (strcmp(a, "--set") == 0) {
    const char *s = cli_string_arg(cmd, argc, argv, i);
    if (!s) return -1;
    int rc = vtg_params_assign(c->params, s);
    if (rc) {
      if (set_is_malformed(s, rc)) cli_usage_error(cmd, "--set '%s': %s", s, vtg_context_last_message(c->ctx));
      else cli_fail(cmd, c->ctx, rc);
      return -1;
    }
    return 1;
  }
  return 0;
}

int cli_parse_options(cli_common *c, const char *cmd, int argc, char **argv, cli_option_fn fn, void *user, int flags)
{
  for (int i = 1; i < argc; ++i) {
    int r = cli_common_option(c, cmd, argc, argv, &i);
    if (r == 0 && fn) r = fn(c, cmd, argc, argv, &i, user);
    if (r < 0) return 1;
    if (r > 0) continue;
    if (argv[i][0] == '-' || !(flags & CLI_CASE)) {
      cli_usage_error(cmd, "unknown option '%s' (see --help)", argv[i]);
      return 1;
    }
    if (cli_load_case(c, cmd, argv[i])) return 1;
  }
  if ((flags & CLI_NO_OUT) && cli_refuse_out(c, cmd)) return 1;
  if ((flags & CLI_PARSE_STOP) && cli_parse_only) return 1; /* the fuzz harness stops after the command line */
  return 0;
}

int cli_load_case(cli_common *c, const char *cmd, const char *path)
{
  c->case_file = path;
  int rc = vtg_params_load_file(c->params, path);
  return rc ? cli_fail(cmd, c->ctx, rc) : 0;
}

int cli_set(cli_common *c, const char *cmd, const char *key, double value)
{
  int rc = vtg_params_set(c->params, key, value);
  return rc ? cli_fail(cmd, c->ctx, rc) : 0;
}

int cli_mkdirs(const char *path)
{
  char buf[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf) {
    errno = n ? ENAMETOOLONG : ENOENT;
    return -1;
  }
  memcpy(buf, path, n + 1);
  for (size_t k = 1; k <= n; ++k) {
    if (buf[k] == '/' || buf[k] == '\0') {
      char saved = buf[k];
      buf[k] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
      buf[k] = saved;
    }
  }
  struct stat st;
  if (stat(path, &st) != 0) return -1;
  if (!S_ISDIR(st.st_mode)) errno = ENOTDIR;
  return S_ISDIR(st.st_mode) ? 0 : -1;
}

int cli_parse_only = 0;

int cli_make_out_dir(cli_common *c, const char *cmd)
{
  if (!c->out_dir) return 0;
  if (cli_parse_only) return cli_error(cmd, "no output in parse-only mode");
  if (cli_mkdirs(c->out_dir) != 0) return cli_error(cmd, "cannot create output directory '%s' (%s)", c->out_dir, strerror(errno));
  return 0;
}

int cli_refuse_out(const cli_common *c, const char *cmd)
{
  return c->out_dir ? cli_error(cmd, "option --out: this command writes no file") : 0;
}

FILE *cli_open_out(cli_common *c, const char *cmd, const char *name, vtg__afile *a)
{
  if (cli_parse_only) {
    cli_error(cmd, "no output in parse-only mode");
    return NULL;
  }
  char path[4096];
  int n = snprintf(path, sizeof path, "%s/%s", c->out_dir ? c->out_dir : ".", name);
  int err = n < 0 || (size_t)n >= sizeof path ? ENAMETOOLONG : vtg__afile_open(a, path, "w");
  if (err) {
    a->f = NULL;
    a->tmp[0] = '\0';
    cli_error(cmd, "cannot write '%s' (%s)", path, strerror(err));
  }
  return a->f;
}

FILE *cli_open_table(cli_common *c, const char *cmd, const char *name, const char *header, vtg__afile *a)
{
  if (cli_make_out_dir(c, cmd)) return NULL;
  FILE *f = cli_open_out(c, cmd, name, a);
  if (f) fprintf(f, "%s\n", header);
  return f;
}

int cli_close_out(const char *cmd, vtg__afile *a)
{
  int err = vtg__afile_commit(a);
  return err ? cli_error(cmd, "cannot write '%s' (%s)", a->path, strerror(err)) : 0;
}

void cli_abort_out(vtg__afile *a) { vtg__afile_abort(a); }

int cli_int_value(const char *cmd, const char *opt, double v, double lo, double hi)
{
  if (v == floor(v) && v >= lo && v <= hi) return 0;
  cli_error(cmd, "option %s: %g is not a whole number in [%g, %g]", opt, v, lo, hi);
  return -1;
}

int cli_is_help(const char *arg) { return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0; }

int cli_help_requested(int argc, char **argv, void (*help)(void))
{
  for (int i = 1; i < argc; ++i)
    if (cli_is_help(argv[i])) {
      help();
      return 1;
    }
  return 0;
}
