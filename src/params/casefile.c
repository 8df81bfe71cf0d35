/* Case files: a strict INI reader (format: docs/conventions.md "Case files"), and the writer.
 * Every line stands alone: blank, a comment (';' or '#' first), "[section]" or "key = value". Anything else
 * (a continuation line, another separator, a NUL byte, a key given twice, a directory) is an error naming
 * file:line. Lines may be of any length. */
#define _POSIX_C_SOURCE 200809L /* fileno */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/atomic_file.h"
#include "core/internal.h"
#include "params/param_def.h"
#include "params/params_impl.h"

typedef struct {
  vtg_params *p;
  const char *path;
  char *section;  /* current "[section]" (empty before the first) */
  int *first_line; /* per registry entry: the line that set it in this file, 0 when none */
} reader;

static int is_blank(char c) { return c == ' ' || c == '\t'; }

static char *trim(char *s)
{
  while (is_blank(*s)) ++s;
  size_t n = strlen(s);
  while (n > 0 && is_blank(s[n - 1])) s[--n] = '\0';
  return s;
}

static int line_fail(reader *r, int line, int code, const char *what)
{
  return vtg__fail(r->p->ctx, code, "%s:%d: %s", r->path, line, what);
}

static int on_section(reader *r, int line, char *s)
{
  char *close = strchr(s, ']');
  if (!close) return line_fail(r, line, VTG_E_PARSE, "section header without ']'");
  *close = '\0';
  char *rest = trim(close + 1);
  if (rest[0] && rest[0] != ';' && rest[0] != '#')
    return line_fail(r, line, VTG_E_PARSE, "text after the section header");
  char *name = trim(s + 1);
  if (!name[0] || strpbrk(name, " \t=[")) return line_fail(r, line, VTG_E_PARSE, "malformed section name");
  char *copy = vtg__strdup(r->p->ctx, name);
  if (!copy) return VTG_E_NOMEM;
  vtg__free(r->section);
  r->section = copy;
  return VTG_OK;
}

/* "key = value": an inline comment starts at ';' after a blank; the value is trimmed. */
static int on_assignment(reader *r, int line, char *s, int indented)
{
  char *eq = strchr(s, '=');
  if (!eq) {
    if (indented) return line_fail(r, line, VTG_E_PARSE, "indented line without '=' (continuation lines are not allowed)");
    if (strchr(s, ':')) return line_fail(r, line, VTG_E_PARSE, "unknown separator ':' (write key = value)");
    return line_fail(r, line, VTG_E_PARSE, "malformed line (expected [section], key = value or a ; comment)");
  }
  *eq = '\0';
  char *name = trim(s), *value = eq + 1;
  for (char *c = value; *c; ++c)
    if (*c == ';' && (c == value || is_blank(c[-1]))) {
      *c = '\0';
      break;
    }
  value = trim(value);
  if (!name[0] || strpbrk(name, " \t:[]"))
    return line_fail(r, line, VTG_E_PARSE, "malformed key (expected key = value)");
  size_t klen = strlen(r->section) + strlen(name) + 2;
  char *key = vtg__calloc(r->p->ctx, klen, 1);
  if (!key) return VTG_E_NOMEM;
  snprintf(key, klen, "%s%s%s", r->section, r->section[0] ? "." : "", name);
  size_t idx;
  int rc = VTG_OK;
  if (vtg_param_find(key, &idx) == VTG_OK && r->first_line[idx]) {
    rc = vtg__fail(r->p->ctx, VTG_E_PARSE, "%s:%d: duplicate key '%s' (first set on line %d)", r->path, line, key,
                   r->first_line[idx]);
  } else {
    rc = vtg__params_set_text_as(r->p, "case file", key, value);
    if (rc) {
      char msg[VTG_MESSAGE_MAX];
      snprintf(msg, sizeof msg, "%s", vtg_context_last_message(r->p->ctx));
      rc = line_fail(r, line, rc, msg);
    } else {
      r->first_line[idx] = line;
    }
  }
  vtg__free(key);
  return rc;
}

static int on_line(reader *r, int line, char *s)
{
  size_t n = strlen(s);
  if (n > 0 && s[n - 1] == '\r') s[--n] = '\0';
  int indented = is_blank(s[0]);
  char *t = trim(s);
  if (!t[0] || t[0] == ';' || t[0] == '#') return VTG_OK;
  if (t[0] == '[') return indented ? line_fail(r, line, VTG_E_PARSE, "indented section header") : on_section(r, line, t);
  return on_assignment(r, line, t, indented);
}

/* The whole file in memory, NUL-terminated; *len excludes the terminator. A NUL inside is reported. */
static int slurp(vtg_params *p, const char *path, char **out, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f) return vtg__fail(p->ctx, VTG_E_IO, "case file '%s': cannot open (%s)", path, strerror(errno));
  struct stat st;
  if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
    fclose(f);
    return vtg__fail(p->ctx, VTG_E_IO, "case file '%s': is a directory", path);
  }
  size_t cap = 4096, n = 0;
  char *buf = vtg__calloc(p->ctx, cap, 1);
  while (buf) {
    n += fread(buf + n, 1, cap - 1 - n, f);
    if (n < cap - 1) break;
    char *bigger = vtg__realloc(p->ctx, buf, cap * 2);
    if (!bigger) vtg__free(buf);
    buf = bigger;
    cap *= 2;
  }
  int err = ferror(f) ? errno : 0;
  fclose(f);
  if (!buf) return VTG_E_NOMEM;
  if (err) {
    vtg__free(buf);
    return vtg__fail(p->ctx, VTG_E_IO, "case file '%s': read error (%s)", path, strerror(err));
  }
  buf[n] = '\0';
  *out = buf;
  *len = n;
  return VTG_OK;
}

int vtg_params_load_file(vtg_params *p, const char *path)
{
  if (!p) return VTG_E_INVALID_ARG;
  if (!path) return vtg__fail(p->ctx, VTG_E_INVALID_ARG, "vtg_params_load_file: path is NULL");
  char *text = NULL;
  size_t len = 0;
  int rc = slurp(p, path, &text, &len);
  if (rc) return rc;
  vtg_params *work = NULL; /* all or nothing: the file is applied to a copy, which replaces p on success */
  rc = vtg_params_copy(p, &work);
  reader r = {work, path, vtg__strdup(p->ctx, ""), vtg__calloc(p->ctx, vtg__param_registry_size() + 1, sizeof(int))};
  if (!rc && (!r.section || !r.first_line)) rc = VTG_E_NOMEM;
  char *s = text;
  if (len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) s += 3; /* UTF-8 byte order mark */
  for (int line = 1; !rc && s <= text + len; ++line) {
    char *nl = memchr(s, '\n', (size_t)(text + len - s));
    char *end = nl ? nl : text + len;
    if (memchr(s, '\0', (size_t)(end - s))) {
      rc = line_fail(&r, line, VTG_E_PARSE, "NUL byte in the line (not a text file?)");
      break;
    }
    *end = '\0';
    rc = on_line(&r, line, s);
    if (!nl) break;
    s = nl + 1;
  }
  if (!rc) { /* swap the arrays: p takes the new values, work the old ones (freed below) */
    double *values = p->values;
    char **texts = p->texts;
    p->values = work->values, p->texts = work->texts;
    work->values = values, work->texts = texts;
  }
  vtg_params_destroy(work);
  vtg__free(r.first_line);
  vtg__free(r.section);
  vtg__free(text);
  return rc;
}

int vtg_params_save_file(const vtg_params *p, const char *path)
{
  if (!p) return VTG_E_INVALID_ARG;
  if (!path) return vtg__fail(p->ctx, VTG_E_INVALID_ARG, "vtg_params_save_file: path is NULL");
  vtg__afile a;
  int err = vtg__afile_open(&a, path, "w");
  if (err) return vtg__fail(p->ctx, VTG_E_IO, "cannot write case file '%s' (%s)", path, strerror(err));
  fprintf(a.f, "; libvtgear %s parameter set (SI units)\n", vtg_version_string());
  for (size_t i = 0; i < p->n; ++i) {
    const vtg_param_def *d = vtg__param_registry_entry(i);
    if (p->texts[i])
      fprintf(a.f, "%s = %s\n", d->key, p->texts[i]);
    else {
      char num[40];
      vtg_format_double(p->values[i], num, sizeof num); /* shortest text that reads back to the same double */
      fprintf(a.f, "%s = %s\n", d->key, num);
    }
  }
  err = vtg__afile_commit(&a);
  if (err) return vtg__fail(p->ctx, VTG_E_IO, "error writing case file '%s' (%s)", path, strerror(err));
  return VTG_OK;
}
