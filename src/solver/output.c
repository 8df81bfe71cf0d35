/* Output channels of a system, the binary writer, statistics after a settling time (CSV, HDF5: output_write.c).
 * File layouts: include/vtgear/output.h and docs/outputs.md. */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic_file.h"
#include "core/internal.h"
#include "core/numerics.h"
#include "solver/provenance.h"
#include "solver/system_impl.h"
#include "vtgear/output.h"

size_t vtg_system_channel_count(const vtg_system *sys) { return sys ? sys->n_ch : 0; }
const char *vtg_system_channel_name(const vtg_system *sys, size_t i)
{
  return sys && i < sys->n_ch ? sys->ch[i].name : NULL;
}
const char *vtg_system_channel_unit(const vtg_system *sys, size_t i)
{
  return sys && i < sys->n_ch ? sys->ch[i].unit : NULL;
}

int vtg_system_find_channel(const vtg_system *sys, const char *name, size_t *index)
{
  static const char *fn = "vtg_system_find_channel";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  int rc = vtg__check_ptr(sys->m.ctx, name, fn, "name");
  if (!rc) rc = vtg__check_ptr(sys->m.ctx, index, fn, "index");
  if (rc) return rc;
  size_t i = vtg__system_find_channel_index(sys, name);
  if (i != VTG__NONE) {
    *index = i;
    return VTG_OK;
  }
  return vtg__fail(sys->m.ctx, VTG_E_UNKNOWN_KEY, "%s: no channel named '%s'", fn, name);
}

int vtg_system_sample(const vtg_system *sys, size_t n, const size_t *channels, double *values)
{
  static const char *fn = "vtg_system_sample";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  if (n == 0) return VTG_OK;
  int rc = vtg__check_ptr(sys->m.ctx, channels, fn, "channels");
  if (!rc) rc = vtg__check_ptr(sys->m.ctx, values, fn, "values");
  if (rc) return rc;
  for (size_t k = 0; k < n; ++k) {
    size_t c = channels[k];
    if (c >= sys->n_ch)
      return vtg__fail(sys->m.ctx, VTG_E_DIM, "%s: channels[%zu] = %zu, the system has %zu channels", fn, k, c,
                       sys->n_ch);
    const vtg__channel *ch = &sys->ch[c];
    switch (ch->kind) {
    case 0: values[k] = sys->q[ch->index]; break;
    case 1: values[k] = sys->qd[ch->index]; break;
    case 2: values[k] = sys->qdd[ch->index]; break;
    default: values[k] = sys->out[ch->index]; break;
    }
  }
  return VTG_OK;
}

static void put_le64(unsigned char *b, double v)
{
  uint64_t u;
  memcpy(&u, &v, 8);
  for (int i = 0; i < 8; ++i) b[i] = (unsigned char)(u >> (8 * i));
}

/* The header text of the binary layout (include/vtgear/output.h, docs/outputs.md): rows, cols, t0,
 * sample_interval, the provenance lines, one name<TAB>unit line per column. Built in memory (its length comes
 * first in the file, and the target may be a pipe); *text is malloc'ed. Returns 1, or 0 when out of memory. */
static int binary_header(char **text, size_t *len, size_t rows, size_t cols, const char *const *names,
                         const char *const *units, double t0, double sample_interval, const vtg__provenance *pv)
{
  *text = NULL;
  *len = 0;
  FILE *h = open_memstream(text, len);
  if (!h) return 0;
  char n1[40], n2[40];
  vtg_format_double(t0, n1, sizeof n1);
  vtg_format_double(sample_interval, n2, sizeof n2);
  int ok = fprintf(h, "rows=%zu\ncols=%zu\nt0=%s\nsample_interval=%s\n", rows, cols + 1, n1, n2) > 0;
  ok = ok && vtg__provenance_lines(h, pv, "", "\n") && fputs("t\ts\n", h) >= 0;
  for (size_t c = 0; c < cols && ok; ++c)
    ok = fprintf(h, "%s\t%s\n", names[c], units && units[c] ? units[c] : "") >= 0;
  if (fclose(h) != 0) ok = 0;
  if (!ok) {
    free(*text);
    *text = NULL;
  }
  return ok;
}

int vtg__output_write_binary(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols,
                             const double *data, const char *const *names, const char *const *units, double t0,
                             double sample_interval, const vtg__provenance *pv)
{
  for (size_t c = 0; c < cols; ++c)
    if (strpbrk(names[c], "\t\n") || (units && units[c] && strpbrk(units[c], "\t\n")))
      return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: channel name or unit %zu ('%s') contains a tab or newline", fn, c,
                       names[c]);
  char *header;
  size_t hlen;
  if (!binary_header(&header, &hlen, rows, cols, names, units, t0, sample_interval, pv))
    return vtg__fail(ctx, VTG_E_NOMEM, "%s: out of memory for the header of '%s'", fn, path);
  if (hlen > UINT32_MAX) {
    free(header);
    return vtg__fail(ctx, VTG_E_RANGE, "%s: header of %zu bytes exceeds the format's 4 GiB", fn, hlen);
  }
  vtg__afile a;
  int rc = vtg__output_open(ctx, fn, path, "wb", &a);
  if (rc) {
    free(header);
    return rc;
  }
  FILE *f = a.f;
  errno = 0;
  unsigned char lb[8];
  for (int i = 0; i < 4; ++i) lb[i] = (unsigned char)((uint32_t)hlen >> (8 * i));
  int ok = fwrite("VTGB0001", 1, 8, f) == 8 && fwrite(lb, 1, 4, f) == 4 && fwrite(header, 1, hlen, f) == hlen;
  free(header);
  for (size_t r = 0; r < rows && ok; ++r) {
    put_le64(lb, t0 + (double)r * sample_interval);
    ok = fwrite(lb, 1, 8, f) == 8;
    for (size_t c = 0; c < cols && ok; ++c) {
      put_le64(lb, data[r * cols + c]);
      ok = fwrite(lb, 1, 8, f) == 8;
    }
  }
  return vtg__output_close(ctx, fn, &a, ok);
}

int vtg_output_write_binary(vtg_context *ctx, const char *path, size_t rows, size_t cols, const double *data,
                            const char *const *names, const char *const *units, double t0, double sample_interval)
{
  VTG__REQUIRE_CTX(ctx);
  return vtg_output_write(ctx, path, VTG_FORMAT_BINARY, rows, cols, data, names, units, t0, sample_interval, NULL,
                          NULL, 0, NULL, NULL);
}

int vtg_system_write_channels(const vtg_system *sys, const char *path, int format, size_t rows, size_t cols,
                              const size_t *channels, const double *data, double t0, double sample_interval)
{
  static const char *fn = "vtg_system_write_channels";
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "%s: sys is NULL", fn);
  vtg_context *ctx = sys->m.ctx;
  if (cols && !channels) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: channels is NULL", fn);
  /* names/units: pointers to the system's strings (a writer is not a time step: it may allocate) */
  const char **nm = vtg__calloc(ctx, cols + 1, sizeof(char *));
  const char **un = vtg__calloc(ctx, cols + 1, sizeof(char *));
  if (!nm || !un) {
    vtg__free((void *)nm);
    vtg__free((void *)un);
    return VTG_E_NOMEM;
  }
  int rc = VTG_OK;
  for (size_t c = 0; c < cols; ++c) {
    if (channels[c] >= sys->n_ch) {
      rc = vtg__fail(ctx, VTG_E_DIM, "%s: channels[%zu] = %zu, the system has %zu channels", fn, c, channels[c],
                     sys->n_ch);
      break;
    }
    nm[c] = sys->ch[channels[c]].name;
    un[c] = sys->ch[channels[c]].unit;
  }
  if (!rc)
    rc = vtg_output_write(ctx, path, format, rows, cols, data, nm, un, t0, sample_interval, NULL, NULL, 0, NULL, NULL);
  vtg__free((void *)nm);
  vtg__free((void *)un);
  return rc;
}

int vtg_output_stats(vtg_context *ctx, size_t rows, size_t cols, const double *data, size_t col, double t0,
                     double sample_interval, double t_settle, double *rms, double *max, double *min, double *mean)
{
  static const char *fn = "vtg_output_stats";
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, data, fn, "data");
  if (rc) return rc;
  if (col >= cols) return vtg__fail(ctx, VTG_E_DIM, "%s: column %zu of %zu", fn, col, cols);
  if (!(sample_interval > 0.0) || !isfinite(sample_interval))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: sample_interval = %g must be > 0", fn, sample_interval);
  if (!isfinite(t0) || isnan(t_settle)) return vtg__fail(ctx, VTG_E_NONFINITE, "%s: t0 or t_settle is not finite", fn);
  /* the rows at or after t_settle: t grows with the row, so they are the table's tail from r0 */
  size_t r0 = 0;
  while (r0 < rows && t0 + (double)r0 * sample_interval < t_settle - 1e-9 * sample_interval) ++r0;
  for (size_t r = r0; r < rows; ++r)
    if (!isfinite(data[r * cols + col]))
      return vtg__fail(ctx, VTG_E_NONFINITE, "%s: sample at row %zu (t = %g s) is not finite", fn, r,
                       t0 + (double)r * sample_interval);
  if (r0 == rows)
    return vtg__fail(ctx, VTG_E_DIM, "%s: no sample at or after t_settle = %g s (%zu rows from t0 = %g s)", fn, t_settle,
                     rows, t0);
  vtg__stats st;
  vtg__stats_strided(data + r0 * cols + col, rows - r0, cols, &st);
  if (rms) *rms = vtg__stats_rms(&st);
  if (max) *max = st.max;
  if (min) *min = st.min;
  if (mean) *mean = vtg__stats_mean(&st);
  return VTG_OK;
}
