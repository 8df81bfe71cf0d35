/* Channel files with their provenance: the CSV layout and the format dispatcher (include/vtgear/output.h,
 * docs/outputs.md). The binary writer is in output.c, HDF5 in output_hdf5.c, the provenance lines of CSV and
 * binary in provenance.c. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/atomic_file.h"
#include "core/internal.h"
#include "solver/provenance.h"
#include "vtgear/output.h"

int vtg__output_check_args(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols,
                           const double *data, const char *const *names, double sample_interval)
{
  int rc = vtg__check_ptr(ctx, path, fn, "path");
  if (!rc) rc = vtg__check_ptr(ctx, names, fn, "names");
  if (!rc && rows && cols) rc = vtg__check_ptr(ctx, data, fn, "data");
  if (rc) return rc;
  if (!(sample_interval > 0.0) || !isfinite(sample_interval))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: sample_interval = %g must be > 0", fn, sample_interval);
  for (size_t c = 0; c < cols; ++c)
    if (!names[c]) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: names[%zu] is NULL", fn, c);
  return VTG_OK;
}

/* Output files are written atomically (core/atomic_file.h): a failed write leaves no half file. */
int vtg__output_open(vtg_context *ctx, const char *fn, const char *path, const char *mode, vtg__afile *a)
{
  int err = vtg__afile_open(a, path, mode);
  return err ? vtg__fail(ctx, VTG_E_IO, "%s: cannot open '%s' for writing (%s)", fn, path, strerror(err)) : VTG_OK;
}

int vtg__output_close(vtg_context *ctx, const char *fn, vtg__afile *a, int ok)
{
  if (!ok) {
    int err = errno ? errno : EIO;
    vtg__afile_abort(a);
    return vtg__fail(ctx, VTG_E_IO, "%s: write to '%s' failed (%s)", fn, a->path, strerror(err));
  }
  int err = vtg__afile_commit(a);
  return err ? vtg__fail(ctx, VTG_E_IO, "%s: write to '%s' failed (%s)", fn, a->path, strerror(err)) : VTG_OK;
}

static int write_csv(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols, const double *data,
                     const char *const *names, const char *const *units, double t0, double sample_interval,
                     const vtg__provenance *pv)
{
  vtg__afile a;
  int rc = vtg__output_open(ctx, fn, path, "w", &a);
  if (rc) return rc;
  FILE *f = a.f;
  errno = 0;
  char num[40], num2[40];
  vtg_format_double(sample_interval, num, sizeof num);
  vtg_format_double(t0, num2, sizeof num2);
  int ok = fprintf(f, "# vtgear channels; sample_interval_s=%s; t0_s=%s; rows=%zu\n", num, num2, rows) > 0;
  ok = ok && vtg__provenance_lines(f, pv, "# ", "; ");
  ok = ok && fputs("t", f) >= 0;
  for (size_t c = 0; c < cols && ok; ++c) ok = fprintf(f, ",%s", names[c]) > 0;
  ok = ok && fputs("\n# s", f) >= 0;
  for (size_t c = 0; c < cols && ok; ++c) ok = fprintf(f, ",%s", units && units[c] ? units[c] : "") > 0;
  ok = ok && fputs("\n", f) >= 0;
  for (size_t r = 0; r < rows && ok; ++r) {
    vtg_format_double(t0 + (double)r * sample_interval, num, sizeof num);
    ok = fputs(num, f) >= 0;
    for (size_t c = 0; c < cols && ok; ++c) {
      vtg_format_double(data[r * cols + c], num, sizeof num);
      ok = fputc(',', f) != EOF && fputs(num, f) >= 0;
    }
    ok = ok && fputs("\n", f) >= 0;
  }
  return vtg__output_close(ctx, fn, &a, ok);
}

int vtg_output_write_csv(vtg_context *ctx, const char *path, size_t rows, size_t cols, const double *data,
                         const char *const *names, const char *const *units, double t0, double sample_interval)
{
  VTG__REQUIRE_CTX(ctx);
  return vtg_output_write(ctx, path, VTG_FORMAT_CSV, rows, cols, data, names, units, t0, sample_interval, NULL, NULL,
                          0, NULL, NULL);
}

int vtg_output_has_hdf5(void)
{
#ifdef VTG_WITH_HDF5
  return 1;
#else
  return 0;
#endif
}

int vtg_output_write(vtg_context *ctx, const char *path, int format, size_t rows, size_t cols, const double *data,
                     const char *const *names, const char *const *units, double t0, double sample_interval,
                     const vtg_params *params, const char *command_line, size_t n_summary,
                     const char *const *summary_names, const double *summary_values)
{
  static const char *fn = "vtg_output_write";
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__output_check_args(ctx, fn, path, rows, cols, data, names, sample_interval);
  if (rc) return rc;
  if (n_summary && (!summary_names || !summary_values))
    return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: n_summary = %zu but summary_names or summary_values is NULL", fn,
                     n_summary);
  for (size_t i = 0; i < n_summary; ++i)
    if (!summary_names[i]) return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: summary_names[%zu] is NULL", fn, i);
  vtg__provenance pv;
  vtg__provenance_init(&pv, params, command_line, n_summary, summary_names, summary_values);
  switch (format) {
  case VTG_FORMAT_CSV: return write_csv(ctx, fn, path, rows, cols, data, names, units, t0, sample_interval, &pv);
  case VTG_FORMAT_BINARY:
    return vtg__output_write_binary(ctx, fn, path, rows, cols, data, names, units, t0, sample_interval, &pv);
  case VTG_FORMAT_HDF5:
    return vtg__output_write_hdf5(ctx, fn, path, rows, cols, data, names, units, t0, sample_interval, &pv);
  default: return vtg__fail(ctx, VTG_E_INVALID_ARG, "%s: format %d is not 0 (CSV), 1 (binary) or 2 (HDF5)", fn, format);
  }
}
