"""Runs of the coupled motor car-track model from Python, without per-step callbacks.

    import vtgear
    res = vtgear.run(speed_kmh=250, pinion_eccentricity=50e-6, duration=0.5,
                     set=["vehicle.run.track=rigid"])
    res.summary["dmf_rms_N"]           # the figures of `vtgear run` (summary.json)
    res.channels["dmf_N"]              # recorded channels (list, or numpy array when numpy is present)

The case is built as `vtgear run` builds it: the registry defaults, then the case file (or, without one, the
library's reference case vtg_vehicle_default_case), then the study flags, then every `set` assignment in order.
"""
import ctypes
import json
import math
import os
import signal as _signal
import threading
import time

from . import _lib

_SIGNATURES = {
    "vtg_vehicle_default_case": (ctypes.c_int, [ctypes.c_void_p]),
    "vtg_vehicle_run_summary_count": (ctypes.c_size_t, []),
    "vtg_vehicle_run_summary_name": (ctypes.c_char_p, [ctypes.c_size_t]),
    "vtg_vehicle_run_create": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]),
    "vtg_vehicle_run_destroy": (None, [ctypes.c_void_p]),
    "vtg_vehicle_run_execute": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]),
    "vtg_vehicle_run_channel_unit": (ctypes.c_char_p, [ctypes.c_void_p, ctypes.c_size_t]),
    "vtg_vehicle_run_channel_count": (ctypes.c_size_t, [ctypes.c_void_p]),
    "vtg_vehicle_run_channel_name": (ctypes.c_char_p, [ctypes.c_void_p, ctypes.c_size_t]),
    "vtg_vehicle_run_rows": (ctypes.c_size_t, [ctypes.c_void_p]),
    "vtg_vehicle_run_channels": (ctypes.c_int, [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]),
    "vtg_vehicle_run_summary": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_char_p, ctypes.POINTER(ctypes.c_double)]),
}

# The study flags of `vtgear run` and the registry keys they set (apps/cmd_run.c).
_FLAGS = {
    "speed_kmh": ("vehicle.run.speed", lambda v: float(v) / 3.6),
    "pinion_eccentricity": ("gear.pinion.eccentricity", float),
    "gear_eccentricity": ("gear.wheel.eccentricity", float),
    "duration": ("vehicle.run.duration", float),
    "wheelset": ("wheelset.model", str),
    "integrator": ("solver.integrator", str),
}


# int progress(void *user, double t_done, double t_total): non-zero stops the run (include/vtgear/vehicle.h)
PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double)


class RunResult:
    """summary: dict of the run's figures; channels: dict name -> column; names: channel order; units: dict
    name -> SI unit; params: the vtgear.Params the run was built from; call: the run() call as text."""

    def __init__(self, summary, names, columns, units=None, params=None, call=None):
        self.summary = summary
        self.names = names
        self.channels = dict(zip(names, columns))
        self.units = dict(zip(names, units or [""] * len(names)))
        self.params, self.call = params, call

    def write(self, out_dir, format="csv", command_line=None):
        """out_dir/channels.<csv|vtgb|h5> and out_dir/summary.json as `vtgear run --out DIR [--format]` writes them
        (docs/outputs.md; out_dir is made when missing): t from the end of the settling (the first row one sample
        interval after it), the provenance with `command_line` (default: the run() call) and every parameter;
        summary.json last (a summary.json on disk means both files are whole). Returns the two paths."""
        from . import output
        if format not in ("csv", "vtgb", "h5"):
            raise ValueError("format %r: expected 'csv', 'vtgb' or 'h5'" % (format,))
        cmd = command_line if command_line is not None else (self.call or "")
        os.makedirs(out_dir, exist_ok=True)
        figures = {k: v for k, v in self.summary.items() if k != "wheelset"}
        chan = os.path.join(out_dir, "channels." + format)
        output.write(chan, self.names[1:], [self.channels[n] for n in self.names[1:]],
                     units=[self.units[n] for n in self.names[1:]], t0=self.sample_interval(),
                     sample_interval=self.sample_interval(), params=self.params, command_line=cmd, summary=figures)
        path = os.path.join(out_dir, "summary.json")
        _write_json_atomic(path, self.summary_object(cmd))
        return chan, path

    def sample_interval(self):
        """The rows' spacing: a whole number of steps dt_s (as `vtgear run` states it in the channel files)."""
        dt, t = self.summary["dt_s"], self.channels[self.names[0]]
        rows = len(t)
        if rows > 1:
            decim = math.floor((t[rows - 1] - t[0]) / (rows - 1) / dt + 0.5)
        else:
            decim = math.floor(1.0 / (self.params["vehicle.run.sample_rate"] * dt) + 0.5)
        return max(decim, 1) * dt

    def summary_object(self, command_line=""):
        """summary.json as a dict: every figure ("wheelset" after the first), then "provenance" (docs/outputs.md)."""
        from . import abi_version, build_id, registry, version
        out = {}
        for i, (k, v) in enumerate((k, v) for k, v in self.summary.items() if k != "wheelset"):
            out[k] = _json_number(v)
            if i == 0:
                out["wheelset"] = self.summary.get("wheelset", "")
        p = self.params
        params = {}
        for e in registry():
            v = p[e["key"]]
            params[e["key"]] = _json_number(v) if e["kind"] in ("real", "int") else v
        out["provenance"] = {"vtgear_version": version(), "abi_version": abi_version(), "build_id": build_id(),
                             "case_name": p["core.case_name"], "command_line": command_line,
                             "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "parameters": params}
        return out

    def __repr__(self):
        return "RunResult(%d channels x %d rows, dmf_rms_N=%s)" % (
            len(self.names), len(self.channels[self.names[0]]) if self.names else 0, self.summary.get("dmf_rms_N"))


def _json_number(v):
    """A number as `vtgear run` writes it in JSON: a whole value as an integer, a non-finite one as null."""
    v = float(v)
    if not math.isfinite(v):
        return None
    return int(v) if v.is_integer() and abs(v) < 1e15 else v


def _write_json_atomic(path, obj):
    tmp = "%s.tmp-%d" % (path, os.getpid())
    try:
        with open(tmp, "w") as f:
            json.dump(obj, f, separators=(",", ":"))
            f.write("\n")
        os.replace(tmp, path)
    except BaseException:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise



def _columns(flat, rows, cols):
    try:
        import numpy  # optional
        arr = numpy.ctypeslib.as_array(flat).reshape(rows, cols).copy()
        return [arr[:, j] for j in range(cols)]
    except ImportError:
        return [list(flat[j::cols]) for j in range(cols)]


class _Progress:
    """The C progress callback: calls the user's progress(t_done, t_total) (a true result stops the run) and
    stops the C loop on Ctrl-C. While the run lasts (in the main thread) SIGINT only sets a flag, which the
    callback reads; KeyboardInterrupt is raised once the C call has returned. The library calls the callback
    every 200 steps (a few ms of wall time), so Ctrl-C stops a run within milliseconds."""

    def __init__(self, user):
        self.user, self.error, self.interrupted = user, None, False
        self.fn = PROGRESS_FN(self)
        self._old = None

    def _on_sigint(self, signum, frame):
        self.interrupted = True

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self._old = _signal.signal(_signal.SIGINT, self._on_sigint)
        return self

    def __exit__(self, *exc):
        if self._old is not None:
            _signal.signal(_signal.SIGINT, self._old)
        return False

    def __call__(self, _user, t_done, t_total):
        try:
            if self.interrupted:
                return 1
            return 1 if self.user is not None and self.user(t_done, t_total) else 0
        except BaseException as exc:  # noqa: BLE001 - re-raised after the C call
            self.error = exc
            return 1

    def raise_pending(self):
        if self.interrupted:
            raise KeyboardInterrupt
        if self.error is not None:
            raise self.error


def _call_text(case, assignments, flags):
    args = ([repr(case)] if case is not None else []) + ["%s=%r" % kv for kv in sorted(flags.items())
                                                         if kv[1] is not None]
    if assignments:
        args.append("set=%r" % (list(assignments),))
    return "vtgear.run(%s)" % ", ".join(args)


def run(case=None, set=(), params=None, progress=None, **flags):
    """Build and run one case; return a RunResult. Flags: speed_kmh, wheelset ('flexible'|'rigid'),
    pinion_eccentricity (m), gear_eccentricity (m), duration (s), integrator ('zhai'|'newmark').
    `params` may be a vtgear.Params to start from instead of the defaults (it is not modified).
    `progress(t_done, t_total)` (simulated s, settling included) is called every few ms of wall time; a true
    result stops the run (VtgError). Ctrl-C stops the run within milliseconds with KeyboardInterrupt.
    Raises VtgError with the library's message on bad input or a failed run."""
    from . import _LIB, Params  # the package loads the library once
    _lib.declare(_LIB, _SIGNATURES)
    unknown = sorted(k for k in flags if k not in _FLAGS)
    if unknown:
        raise TypeError("run(): unknown flag(s) %s (known: %s)" % (", ".join(unknown), ", ".join(sorted(_FLAGS))))
    p = Params(params.context) if params is not None else Params()
    if params is not None:
        for key in params.keys():
            p[key] = params[key]
    ctx = p.context
    if case is None:
        ctx.check(_LIB.vtg_vehicle_default_case(p.handle))
    else:
        p.load(case)
    for name, value in flags.items():
        if value is not None:
            key, conv = _FLAGS[name]
            p[key] = conv(value)
    for assignment in set:
        p.set(assignment)
    handle = ctypes.c_void_p()
    ctx.check(_LIB.vtg_vehicle_run_create(ctx.handle, p.handle, ctypes.byref(handle)))
    try:
        with _Progress(progress) as prog:
            rc = _LIB.vtg_vehicle_run_execute(handle, prog.fn, None)
        prog.raise_pending()
        ctx.check(rc)
        cols = _LIB.vtg_vehicle_run_channel_count(handle)
        rows = _LIB.vtg_vehicle_run_rows(handle)
        names = [_LIB.vtg_vehicle_run_channel_name(handle, j).decode() for j in range(cols)]
        units = [_LIB.vtg_vehicle_run_channel_unit(handle, j).decode() for j in range(cols)]
        flat = (ctypes.c_double * (rows * cols))()
        ctx.check(_LIB.vtg_vehicle_run_channels(handle, flat, rows * cols))
        summary = {}
        value = ctypes.c_double()
        for i in range(_LIB.vtg_vehicle_run_summary_count()):
            name = _LIB.vtg_vehicle_run_summary_name(i).decode()
            ctx.check(_LIB.vtg_vehicle_run_summary(handle, name.encode(), ctypes.byref(value)))
            summary[name] = value.value
        summary["wheelset"] = p["wheelset.model"]
        return RunResult(summary, names, _columns(flat, rows, cols), units, p, _call_text(case, set, flags))
    finally:
        _LIB.vtg_vehicle_run_destroy(handle)
