"""libvtgear from Python: a pure-ctypes binding on the standard library (numpy optional).

    import vtgear
    print(vtgear.version())
    p = vtgear.Params()              # every registry default
    p["gear.backlash"] = 1.5e-4      # bounds checked at once; VtgError names the key
    p.load("examples/cases/reference_300.ini")  # INI case file, same keys
    for entry in vtgear.registry():  # key, unit, kind, default, min, max, description, source
        ...

Errors raise VtgError carrying the status code and the library's message (an unknown parameter key raises
UnknownKeyError, both a VtgError and a KeyError). The subsystems: vtgear.hertz, creep, contact_geometry,
mesh_stiffness, gear_rig, track_receptance, irregularity, wheelset_modes, signal (docs/python.md); vtgear.output
writes channel files with their provenance, vtgear.channels reads them.
"""
import collections.abc
import ctypes
import os

from . import _base
from . import _lib
from . import channels  # noqa: F401 - reader of channel files (vtgear.channels.read)
from ._version import __version__  # noqa: F401

__all__ = ["channels", "run", "VtgError", "UnknownKeyError", "Context", "Params", "version", "abi_version",
           "build_id", "blas_provider", "has_hdf5", "registry", "__version__", "hertz", "creep", "contact_geometry",
           "mesh_stiffness", "gear_rig", "track_receptance", "irregularity", "wheelset_modes", "signal", "output"]

_LIB = _lib.load()
_lib.declare(_LIB, _lib.SIGNATURES)
_lib.declare(_LIB, {"vtg_build_id": (ctypes.c_char_p, []), "vtg_output_has_hdf5": (ctypes.c_int, [])})

KINDS = {0: "real", 1: "int", 2: "choice", 3: "string"}


class VtgError(RuntimeError):
    """A libvtgear call failed: .status is the VTG_E_* code, .message the library's text."""

    def __init__(self, status, message):
        self.status = status
        self.message = message
        text = _LIB.vtg_status_string(status).decode()
        super().__init__("%s (%s)" % (message, text) if message else text)


def _c_text(text, what):
    """A str (or bytes) for a C string argument; a NUL would cut it short in C, so it is refused."""
    if isinstance(text, str):
        data = text.encode()
    elif isinstance(text, bytes):
        data = text
    else:
        raise TypeError("%s must be a str, not %s" % (what, type(text).__name__))
    if b"\0" in data:
        raise ValueError("%s %r contains a NUL character" % (what, text))
    return data
class UnknownKeyError(VtgError, KeyError):
    """A parameter key the registry does not know (Params[key], `in` is False for it)."""

    __str__ = RuntimeError.__str__


def _s(b):
    return b.decode("utf-8", "replace") if b is not None else None


def version():
    """The library version string, e.g. '0.1.0'."""
    return _s(_LIB.vtg_version_string())


def abi_version():
    """The ABI version (the shared library's SOVERSION)."""
    return _LIB.vtg_abi_version()


def build_id():
    """The build id of the library (git describe at configure time)."""
    return _s(_LIB.vtg_build_id())


def has_hdf5():
    """True when the library writes channels.h5."""
    return bool(_LIB.vtg_output_has_hdf5())


def blas_provider():
    """The CBLAS provider libvtgear runs on (OpenBLAS configuration string)."""
    return _s(_LIB.vtg_blas_provider())


class Context(_base.Handle):
    """A library context: owns the last error. Objects made from one context are used by one thread at a time.
    Closed by close(), `with`, or garbage collection (vtgear._base.Handle)."""

    _destroy = "vtg_context_destroy"

    def __init__(self):
        handle = ctypes.c_void_p()
        rc = _LIB.vtg_context_create(ctypes.byref(handle))
        if rc != 0:
            raise VtgError(rc, "cannot create a context")
        super().__init__(handle, None, _LIB)

    def check(self, rc):
        """Raise VtgError with the context's message when rc is a failure status."""
        if rc != 0:
            raise VtgError(rc, _s(_LIB.vtg_context_last_message(self._h)))
        return rc


def registry():
    """Every registry entry as a dict: key, unit, kind, default, min, max (None when unbounded), choices,
    description, source."""
    out = []
    for i in range(_LIB.vtg_param_count()):
        kind = KINDS[_LIB.vtg_param_kind(i)]
        entry = {"key": _s(_LIB.vtg_param_key(i)), "unit": _s(_LIB.vtg_param_unit(i)), "kind": kind,
                 "description": _s(_LIB.vtg_param_description(i)), "source": _s(_LIB.vtg_param_source(i))}
        if kind in ("real", "int"):
            lo, hi = _LIB.vtg_param_min(i), _LIB.vtg_param_max(i)
            entry["default"] = _LIB.vtg_param_default(i)
            entry["min"] = lo if lo != float("-inf") else None
            entry["max"] = hi if hi != float("inf") else None
        else:
            entry["default"] = _s(_LIB.vtg_param_default_text(i))
            entry["min"] = entry["max"] = None
        if kind == "choice":
            entry["choices"] = _s(_LIB.vtg_param_choices(i)).split("|")
        out.append(entry)
    return out


class Params(collections.abc.Mapping):
    """A parameter set holding one value per registry key, starting at the defaults.

    A mapping: p[key] returns a float for real/int keys and a str for choice/string keys (UnknownKeyError, a
    KeyError, for a key the registry does not know); `key in p`, iteration over the keys, len(p). p[key] = value
    checks bounds at once. set("key=value") applies a --set style assignment; load(path) reads an INI case file.
    A context manager: `with vtgear.Params() as p:` frees the set at the end.
    """

    def __init__(self, context=None):
        self.context = context if context is not None else Context()
        handle = ctypes.c_void_p()
        self.context.check(_LIB.vtg_params_create(self.context.handle, ctypes.byref(handle)))
        self._h = handle
        self._kinds = {}

    @property
    def handle(self):
        return self._h

    def _kind(self, key):
        if key not in self._kinds:
            idx = ctypes.c_size_t()
            rc = _LIB.vtg_param_find(_c_text(key, "key"), ctypes.byref(idx))
            if rc != 0:
                raise UnknownKeyError(rc, "unknown parameter key '%s'" % key)
            self._kinds[key] = KINDS[_LIB.vtg_param_kind(idx.value)]
        return self._kinds[key]

    def __getitem__(self, key):
        if self._kind(key) in ("real", "int"):
            v = ctypes.c_double()
            self.context.check(_LIB.vtg_params_get(self._h, key.encode(), ctypes.byref(v)))
            return v.value
        need = ctypes.c_size_t()
        self.context.check(_LIB.vtg_params_get_text(self._h, key.encode(), None, 0, ctypes.byref(need)))
        buf = ctypes.create_string_buffer(need.value)
        self.context.check(_LIB.vtg_params_get_text(self._h, key.encode(), buf, need.value, None))
        return _s(buf.value)

    def __setitem__(self, key, value):
        kind = self._kind(key)
        if isinstance(value, bool):  # bool is an int in Python: True would select choice 1 or set 1.0
            raise TypeError("%s: a bool is not a %s value (write the number or the choice name)" % (key, kind))
        if isinstance(value, str):
            self.context.check(_LIB.vtg_params_set_text(self._h, _c_text(key, "key"), _c_text(value, "value")))
        else:
            self.context.check(_LIB.vtg_params_set(self._h, _c_text(key, "key"), float(value)))

    def keys(self):
        return [_s(_LIB.vtg_param_key(i)) for i in range(_LIB.vtg_param_count())]

    def __iter__(self):
        return iter(self.keys())

    def __len__(self):
        return _LIB.vtg_param_count()

    def __contains__(self, key):
        if not isinstance(key, str):
            return False
        idx = ctypes.c_size_t()
        return _LIB.vtg_param_find(key.encode(), ctypes.byref(idx)) == 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def set(self, assignment):
        """Apply one 'key=value' assignment (the --set form)."""
        self.context.check(_LIB.vtg_params_assign(self._h, _c_text(assignment, "assignment")))

    def load(self, path):
        """Load an INI case file (errors name file, line and key)."""
        self.context.check(_LIB.vtg_params_load_file(self._h, _c_text(os.fspath(path), "path")))

    def save(self, path):
        """Write every value as an INI case file."""
        self.context.check(_LIB.vtg_params_save_file(self._h, _c_text(os.fspath(path), "path")))

    def as_dict(self):
        return {k: self[k] for k in self.keys()}

    def close(self):
        if getattr(self, "_h", None):
            _LIB.vtg_params_destroy(self._h)
            self._h = None

    def __del__(self):
        self.close()


from .run import run, RunResult  # noqa: E402 - needs the classes above
from . import (hertz, creep, contact_geometry, mesh_stiffness, gear_rig, track_receptance,  # noqa: E402,F401
               irregularity, wheelset_modes, signal, output)
