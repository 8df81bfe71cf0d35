/* Provenance of an output file (include/vtgear/output.h, docs/outputs.md): what made it, from what, when. */
#ifndef VTGEAR_SOLVER_PROVENANCE_H
#define VTGEAR_SOLVER_PROVENANCE_H

#include <stddef.h>
#include <stdio.h>
#include "core/atomic_file.h"
#include "vtgear/params.h"

typedef struct {
  const vtg_params *params;   /* may be NULL: no case_name, no parameters */
  const char *command_line;   /* may be NULL */
  size_t n_summary;
  const char *const *summary_names;
  const double *summary_values;
  char date_utc[32];          /* ISO 8601, e.g. 2026-12-18T09:30:00Z */
  char case_name[256];
} vtg__provenance;

void vtg__provenance_init(vtg__provenance *pv, const vtg_params *params, const char *command_line, size_t n_summary,
                          const char *const *summary_names, const double *summary_values);

/* Value of registry entry i of pv->params as text (shortest round-trip for numbers); "" on failure. */
void vtg__provenance_param(const vtg__provenance *pv, size_t i, char *buf, size_t size);

/* The provenance as text lines on f (docs/outputs.md): every line starts with `lead`; the first line carries
 * vtgear_version, abi_version, build_id, case_name and date_utc joined by `join` (CSV: lead "# ", join "; ";
 * the binary header: lead "", join "\n", one item a line); then `command_line=...` (when given),
 * `summary <name>=<value>` per figure and `parameter <key>=<value>` per registry key (when a parameter set is
 * given). Newlines and tabs in values become spaces. Returns 1, or 0 on a write error. */
int vtg__provenance_lines(FILE *f, const vtg__provenance *pv, const char *lead, const char *join);

/* Binary writer (output.c) with the provenance in its header. */
int vtg__output_write_binary(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols,
                             const double *data, const char *const *names, const char *const *units, double t0,
                             double sample_interval, const vtg__provenance *pv);

/* Argument checks shared by the writers (names the function). */
int vtg__output_check_args(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols,
                           const double *data, const char *const *names, double sample_interval);

/* Open an output file through the atomic writer (core/atomic_file.h), and commit it (ok) or remove it (!ok):
 * a failed write leaves no half file. VTG_E_IO names fn, the path and the cause. */
int vtg__output_open(vtg_context *ctx, const char *fn, const char *path, const char *mode, vtg__afile *a);
int vtg__output_close(vtg_context *ctx, const char *fn, vtg__afile *a, int ok);

/* HDF5 writer (output_hdf5.c); VTG_E_NOT_BUILT without HDF5. */
int vtg__output_write_hdf5(vtg_context *ctx, const char *fn, const char *path, size_t rows, size_t cols,
                           const double *data, const char *const *names, const char *const *units, double t0,
                           double sample_interval, const vtg__provenance *pv);

#endif
