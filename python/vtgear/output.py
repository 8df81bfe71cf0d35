"""Writing channel files through the library's writer (vtg_output_write, include/vtgear/output.h): CSV, the
binary .vtgb and HDF5, each with the provenance of docs/outputs.md (version, ABI, build id, case name, date,
command line, every parameter of `params`, the summary figures).

    from vtgear import output
    output.write("run.vtgb", ["dmf_N"], [dmf], units=["N"], t0=5e-5, sample_interval=5e-5,
                 params=p, command_line="my_script.py --speed 300", summary={"dmf_rms_N": 8725.4})
    vtgear.channels.read("run.vtgb").provenance["case_name"]

The format follows the file name (.csv, .vtgb, .h5) unless `format` ('csv', 'vtgb', 'h5') is given.
"""
import math

from ._arrays import _np
from ._base import PD, P, c_char_p, c_double, c_int, c_size_t, c_void_p, lib

FORMATS = {"csv": 0, "vtgb": 1, "h5": 2}
_SIG = {
    "vtg_output_write": (c_int, [c_void_p, c_char_p, c_int, c_size_t, c_size_t, PD, P(c_char_p), P(c_char_p),
                                 c_double, c_double, c_void_p, c_char_p, c_size_t, P(c_char_p), PD]),
}


def _format_of(path, format):
    if format is None:
        for name in FORMATS:
            if path.endswith("." + name):
                return FORMATS[name]
        raise ValueError("%s: no format given and the name ends in none of .csv, .vtgb, .h5" % path)
    if format not in FORMATS:
        raise ValueError("format %r is not one of %s" % (format, ", ".join(FORMATS)))
    return FORMATS[format]


def _texts(values, what):
    from . import _c_text
    return (c_char_p * max(1, len(values)))(*[_c_text(v, what) for v in values])


def _row_major(columns, rows):
    """The columns as one row-major ctypes double buffer (numpy when importable)."""
    if _np is not None and columns:
        a = _np.ascontiguousarray(_np.column_stack([_np.asarray(c, dtype=float) for c in columns]))
        return a.ctypes.data_as(PD), a  # the pair keeps `a` alive while the pointer is used
    flat = (c_double * max(1, rows * len(columns)))()
    for c, col in enumerate(columns):
        flat[c::len(columns)] = [float(v) for v in col]
    return flat, flat


def write(path, names, columns, units=None, t0=0.0, sample_interval=None, format=None, params=None,
          command_line=None, summary=None):
    """Write len(names) channels (`columns`: one sequence of samples each, all of one length) on the time base
    t = t0 + r * sample_interval (s). `params` (a vtgear.Params) adds the case name and every parameter,
    `summary` (dict name -> number) the figures. Raises VtgError with the library's message (bad path: VTG_E_IO;
    HDF5 without HDF5: VTG_E_NOT_BUILT), ValueError for columns of unequal length."""
    from . import Context
    L = lib(_SIG)
    names, columns = list(names), list(columns)
    if len(columns) != len(names):
        raise ValueError("%d names but %d columns" % (len(names), len(columns)))
    rows = len(columns[0]) if columns else 0
    if any(len(col) != rows for col in columns):
        raise ValueError("columns of unequal length: %s" % sorted({len(col) for col in columns}))
    if sample_interval is None or not (sample_interval > 0) or math.isinf(sample_interval):
        raise ValueError("sample_interval must be a time > 0 in s, not %r" % (sample_interval,))
    flat, _keep = _row_major(columns, rows)
    units = list(units) if units is not None else [""] * len(names)
    if len(units) != len(names):
        raise ValueError("%d names but %d units" % (len(names), len(units)))
    summary = dict(summary or {})
    ctx = params.context if params is not None else Context()
    sv = (c_double * max(1, len(summary)))(*[float(v) for v in summary.values()])
    ctx.check(L.vtg_output_write(ctx.handle, path.encode(), _format_of(path, format), rows, len(names), flat,
                                 _texts(names, "channel name"), _texts(units, "unit"), float(t0),
                                 float(sample_interval), params.handle if params is not None else None,
                                 command_line.encode() if command_line is not None else None, len(summary),
                                 _texts(list(summary), "summary name"), sv))
