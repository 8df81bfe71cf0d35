/**
 * @file output.h
 * @brief Output channels of a system, CSV and binary writers, statistics after a settling time.
 *
 * Channels of a built system, in this order:
 * - every DOF: `<dof>` displacement (its unit), `<dof>.vel` velocity, `<dof>.acc` acceleration;
 * - every force element: `<elem>.fx/.fy/.fz` (spring-damper), `<elem>.force` (Maxwell, piecewise-
 *   linear, bump stop; plus `<elem>.deflection` of the Maxwell series spring), `<elem>.moment` (torsion):
 *   force or moment acting on the element's first marker/DOF, track frame;
 * - every callback element and component output under the name it declared (e.g. `dmf_N`).
 *
 * A channel value describes the last evaluated state: the integrators leave the system evaluated
 * after each step (Newmark: at the last iterate, within the tolerance).
 *
 * Files (docs/outputs.md; every writer lays its format out one way, whoever calls it):
 * - CSV: a first comment line `# vtgear channels; sample_interval_s=...; t0_s=...; rows=...`, the
 *   provenance as comment lines (`# vtgear_version=...; abi_version=...; build_id=...; case_name=...;
 *   date_utc=...`, `# command_line=...`, `# summary <name>=<value>` per summary figure, `# parameter
 *   <key>=<value>` per registry key when a parameter set is given), a header row `t,<name>,...`, a
 *   comment row `# s,<unit>,...`, then one row per sample (shortest round-trip numbers, vtg_format_double).
 * - HDF5 (`channels.h5`, when built with HDF5: vtg_output_has_hdf5): `/channels/t` and one float64 dataset
 *   `/channels/<name>` per channel with a `unit` attribute; the provenance, t0_s, sample_interval_s and
 *   `columns` as root attributes; groups `/summary` and `/parameters` of attributes.
 * - Binary (`.vtgb`): magic "VTGB0001" (8 bytes), then little-endian uint32 header_len, and a UTF-8
 *   header of header_len bytes: lines `rows=<n>`, `cols=<n>`, `t0=<s>`, `sample_interval=<s>`, the
 *   provenance block (`vtgear_version=`, `abi_version=`, `build_id=`, `case_name=`, `date_utc=`, one a line,
 *   then `command_line=`, `summary <name>=<value>`, `parameter <key>=<value>` as in the CSV comments), then
 *   one `<name>\t<unit>` line per column (the first column is `t`/`s`); then rows*cols little-endian
 *   float64, row-major. python/vtgear/channels.py reads it with struct (numpy optional).
 */
#ifndef VTGEAR_OUTPUT_H
#define VTGEAR_OUTPUT_H

#include <stddef.h>
#include "vtgear/core.h"
#include "vtgear/params.h"
#include "vtgear/system.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Number of output channels of a system. @since 0.1 */
VTG_API size_t vtg_system_channel_count(const vtg_system *sys);
/** Name of channel @p i, NULL when out of range. Owned by the system. @since 0.1 */
VTG_API const char *vtg_system_channel_name(const vtg_system *sys, size_t i);
/** SI unit of channel @p i ("m", "m/s", "N", ...), NULL when out of range. @since 0.1 */
VTG_API const char *vtg_system_channel_unit(const vtg_system *sys, size_t i);
/**
 * Index of a channel by name.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_UNKNOWN_KEY.
 * @since 0.1
 */
VTG_API int vtg_system_find_channel(const vtg_system *sys, const char *name, size_t *index);

/**
 * Sample channels of the last evaluated state into @p values (n values).
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (index out of range).
 * @since 0.1
 */
VTG_API int vtg_system_sample(const vtg_system *sys, size_t n, const size_t *channels, double *values);

/**
 * Write rows x cols samples (row-major) with a time column t = t0 + r*sample_interval as CSV (see the
 * file comment for the layout; vtg_output_write with no parameters).
 * @param names, units cols strings each (units may be NULL: written empty).
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL), VTG_E_RANGE (sample_interval <= 0), VTG_E_IO (names the path).
 * @since 0.1
 */
VTG_API int vtg_output_write_csv(vtg_context *ctx, const char *path, size_t rows, size_t cols, const double *data,
                                 const char *const *names, const char *const *units, double t0,
                                 double sample_interval);

/**
 * Write the same data in the binary channel format (see the file comment; vtg_output_write with no parameters:
 * the provenance block holds version, ABI, build id and date).
 * @return as vtg_output_write_csv.
 * @since 0.1
 */
VTG_API int vtg_output_write_binary(vtg_context *ctx, const char *path, size_t rows, size_t cols,
                                    const double *data, const char *const *names, const char *const *units,
                                    double t0, double sample_interval);

/** Formats of vtg_output_write and vtg_system_write_channels. */
#define VTG_FORMAT_CSV 0
#define VTG_FORMAT_BINARY 1
#define VTG_FORMAT_HDF5 2

/** 1 when this library writes HDF5 (built with VTG_WITH_HDF5), else 0. @since 0.1 */
VTG_API int vtg_output_has_hdf5(void);

/**
 * Write rows x cols samples (row-major) with a time column t = t0 + r*sample_interval in @p format, with the
 * provenance: library version, ABI, build id (vtg_build_id), the date (UTC, ISO 8601), @p command_line, the
 * case name (`core.case_name`) and every value of @p params, and @p n_summary named figures.
 * @param params may be NULL (no case name, no parameters); @param command_line may be NULL;
 * @param summary_names, summary_values n_summary entries each (NULL when n_summary is 0).
 * @return VTG_OK, VTG_E_INVALID_ARG (NULL, unknown format, an HDF5 channel name with '/' or named 't'),
 *         VTG_E_RANGE (sample_interval <= 0), VTG_E_IO (names the path), VTG_E_NOT_BUILT (HDF5 without HDF5).
 * @since 0.1
 */
VTG_API int vtg_output_write(vtg_context *ctx, const char *path, int format, size_t rows, size_t cols,
                             const double *data, const char *const *names, const char *const *units, double t0,
                             double sample_interval, const vtg_params *params, const char *command_line,
                             size_t n_summary, const char *const *summary_names, const double *summary_values);

/**
 * Write channels of a system (names and units from the system) in @p format (VTG_FORMAT_CSV 0, _BINARY 1,
 * _HDF5 2), without parameters (vtg_output_write takes them).
 * @param channels the cols channel indices the buffer was filled with.
 * @return as vtg_output_write_csv, plus VTG_E_DIM (bad channel index).
 * @since 0.1
 */
VTG_API int vtg_system_write_channels(const vtg_system *sys, const char *path, int format, size_t rows,
                                      size_t cols, const size_t *channels, const double *data, double t0,
                                      double sample_interval);

/**
 * Statistics of column @p col of a row-major buffer over the samples with time t0 + r*sample_interval
 * >= t_settle: RMS (about zero), maximum, minimum, mean. Any output may be NULL.
 * @return VTG_OK, VTG_E_INVALID_ARG, VTG_E_DIM (col >= cols, or no sample after t_settle),
 *         VTG_E_RANGE (sample_interval <= 0), VTG_E_NONFINITE (a NaN in the data, names the row).
 * @since 0.1
 */
VTG_API int vtg_output_stats(vtg_context *ctx, size_t rows, size_t cols, const double *data, size_t col,
                             double t0, double sample_interval, double t_settle, double *rms, double *max,
                             double *min, double *mean);

#ifdef __cplusplus
}
#endif

#endif /* VTGEAR_OUTPUT_H */
