"""Read libvtgear channel files: the compact binary format (.vtgb) and the CSV format.

Standard library only (struct); when numpy is importable the data come back as a numpy array
(``use_numpy=None`` means "if available"). The formats are documented in include/vtgear/output.h
and docs/outputs.md:

binary: b"VTGB0001", uint32 little-endian header length, a UTF-8 header of lines
        ``rows=<n>``, ``cols=<n>``, ``t0=<s>``, ``sample_interval=<s>``, the provenance lines
        (``vtgear_version=``, ``abi_version=``, ``build_id=``, ``case_name=``, ``date_utc=``,
        ``command_line=``, ``summary <name>=<value>``, ``parameter <key>=<value>``), then one
        ``name<TAB>unit`` line per column (the first column is ``t`` in ``s``), then rows*cols
        little-endian float64, row-major.
CSV:    ``# vtgear channels; sample_interval_s=..; t0_s=..; rows=..``, the provenance comment lines,
        a header row ``t,name,...``, a comment row ``# s,unit,...``, then the rows.
HDF5:   channels.h5 (h5py): /channels/<name> datasets with a ``unit`` attribute, provenance attributes.

Every record has ``provenance`` (dict: vtgear_version, build_id, case_name, date_utc, command_line, ...),
``summary`` (dict of the run's figures) and ``parameters`` (dict key -> value) where the file carries them.

    from vtgear.channels import read
    rec = read("run.vtgb")
    rec.names, rec.units, rec.sample_interval
    z = rec["carbody.z"]          # one column (list, or numpy array)
"""
import struct

MAGIC = b"VTGB0001"

__all__ = ["Channels", "read", "read_binary", "read_csv", "read_hdf5", "unit_from_name", "MAGIC"]


def _numpy(use_numpy):
    if use_numpy is False:
        return None
    try:
        import numpy  # noqa: F401 - optional
        return numpy
    except ImportError:
        if use_numpy:
            raise
        return None


class Channels:
    """A record of sampled channels: names, units, t0, sample_interval and the data rows.

    ``data`` is a list of rows (tuples of floats) or a numpy array of shape (rows, cols); column 0 is
    the time. ``rec[name]`` returns one column, ``rec.column(i)`` by index.
    """

    def __init__(self, names, units, t0, sample_interval, data, np=None):
        self.names = list(names)
        self.units = list(units)
        self.t0 = t0
        self.sample_interval = sample_interval
        self.data = data
        self._np = np
        self.provenance, self.summary, self.parameters = {}, {}, {}

    @property
    def rows(self):
        return len(self.data)

    @property
    def cols(self):
        return len(self.names)

    @property
    def sample_rate_hz(self):
        return 1.0 / self.sample_interval

    def column(self, i):
        if self._np is not None:
            return self.data[:, i]
        return [row[i] for row in self.data]

    def __getitem__(self, name):
        try:
            i = self.names.index(name)
        except ValueError:
            raise KeyError("no channel %r (have: %s)" % (name, ", ".join(self.names))) from None
        return self.column(i)

    def unit(self, name):
        return self.units[self.names.index(name)]

    def __repr__(self):
        return "Channels(%d rows x %d cols, sample interval %g s: %s)" % (
            self.rows, self.cols, self.sample_interval, ", ".join(self.names[:6]) + (" ..." if self.cols > 6 else ""))


def read_binary(path, use_numpy=None):
    """Read a .vtgb file. Raises ValueError on a malformed file."""
    np = _numpy(use_numpy)
    with open(path, "rb") as f:
        magic = f.read(8)
        if magic != MAGIC:
            raise ValueError("%s: not a vtgear binary channel file (magic %r)" % (path, magic))
        raw_len = f.read(4)
        if len(raw_len) != 4:
            raise ValueError("%s: truncated header length" % path)
        (hlen,) = struct.unpack("<I", raw_len)
        raw = f.read(hlen)
        if len(raw) != hlen:
            raise ValueError("%s: header of %d bytes announced, %d present" % (path, hlen, len(raw)))
        try:
            header = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise ValueError("%s: header is not UTF-8 text (%s)" % (path, exc)) from None
        payload = f.read()
    meta, prov, summary, params = {}, {}, {}, {}
    names, units = [], []
    for line in header.split("\n"):
        if not line:
            continue
        if "\t" in line:  # only column lines have a tab (the writer turns tabs in values into spaces)
            name, unit = line.split("\t", 1)
            names.append(name)
            units.append(unit)
        elif line.startswith(("summary ", "parameter ")) and "=" in line:
            _provenance_line(line, meta, prov, summary, params)
        elif "=" in line:
            key, value = line.split("=", 1)
            (meta if key in _BINARY_LAYOUT_KEYS else prov)[key] = value
    _typed_provenance(prov)
    try:
        rows, cols = int(meta["rows"]), int(meta["cols"])
        t0, dt = float(meta["t0"]), float(meta["sample_interval"])
    except (KeyError, ValueError) as exc:
        raise ValueError("%s: header lacks rows/cols/t0/sample_interval (%s)" % (path, exc)) from None
    if rows < 0 or cols < 1:
        raise ValueError("%s: header gives rows=%d, cols=%d" % (path, rows, cols))
    if cols != len(names):
        raise ValueError("%s: header says %d columns but names %d" % (path, cols, len(names)))
    if len(payload) != 8 * rows * cols:
        raise ValueError("%s: %d data bytes, expected %d (rows=%d, cols=%d)" % (path, len(payload),
                                                                               8 * rows * cols, rows, cols))
    if np is not None:
        data = np.frombuffer(payload, dtype="<f8").reshape(rows, cols).astype(float)
    else:
        fmt = "<%dd" % cols
        data = [struct.unpack_from(fmt, payload, 8 * cols * r) for r in range(rows)]
    rec = Channels(names, units, t0, dt, data, np)
    rec.provenance, rec.summary, rec.parameters = prov, summary, params
    return rec


_BINARY_LAYOUT_KEYS = ("rows", "cols", "t0", "sample_interval")


def _typed_provenance(prov):
    """abi_version as an int, as the HDF5 reader returns it."""
    if "abi_version" in prov:
        try:
            prov["abi_version"] = int(prov["abi_version"])
        except ValueError:
            pass


# The unit suffixes of docs/outputs.md ("Names, units and numbers"), the longer before the shorter they end in.
_SUFFIX_UNITS = (("_N_s_per_m", "N s/m"), ("_N_per_m1_5", "N/m^1.5"), ("_N_per_m", "N/m"), ("_m_per_N", "m/N"),
                 ("_rad_s2", "rad/s^2"), ("_rad_s", "rad/s"), ("_m_s2", "m/s^2"), ("_m_s", "m/s"),
                 ("_kg_m2", "kg m^2"), ("_N_m", "N m"), ("_kmh", "km/h"), ("_deg", "deg"), ("_kg", "kg"),
                 ("_Pa", "Pa"), ("_N", "N"), ("_Hz", "Hz"), ("_rad", "rad"), ("_s", "s"), ("_m", "m"))


def unit_from_name(name):
    """The SI unit a channel name's suffix states (``dmf_N`` -> ``N``, ``bogie_lat_acc_m_s2`` -> ``m/s^2``),
    '' when it states none."""
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return ""


def _provenance_line(text, meta, prov, summary, params):
    if text.startswith("vtgear channels"):
        for part in text.split(";")[1:]:
            if "=" in part:
                key, value = part.strip().split("=", 1)
                meta[key] = value
    elif text.startswith("summary "):
        key, _, value = text[8:].partition("=")
        summary[key] = float(value)
    elif text.startswith("parameter "):
        key, _, value = text[10:].partition("=")
        params[key] = _number_or_text(value)
    elif text.startswith("command_line="):
        prov["command_line"] = text[len("command_line="):]
    elif text.startswith("vtgear_version="):
        for part in text.split("; "):
            key, _, value = part.partition("=")
            prov[key] = value
    else:
        return False
    return True


def _number_or_text(value):
    try:
        return float(value)
    except ValueError:
        return value


def read_csv(path, use_numpy=None):
    """Read a CSV channel file (docs/outputs.md): the comment line ``# vtgear channels; ...``, the provenance
    comment lines, the header row ``t,name,...``, the units row ``# s,unit,...``, then the rows. A file without
    the comment lines (a header row whose first column is ``t`` or ``time_s``) is read too: the units then come
    from the names' suffixes and the sample interval from the time column."""
    np = _numpy(use_numpy)
    meta, prov, summary, params = {}, {}, {}, {}
    names, units, rows = None, None, []
    with open(path, "r", encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\r\n")
            if line.startswith("#"):
                text = line[1:].strip()
                if names is not None and units is None:
                    units = [u.strip() for u in text.split(",")]
                else:
                    _provenance_line(text, meta, prov, summary, params)
            elif names is None:
                names = [h.strip() for h in line.split(",")]
            elif line:
                try:
                    rows.append(tuple(float(v) for v in line.split(",")))
                except ValueError:
                    raise ValueError("%s: line %d is not %d numbers" % (path, n, len(names))) from None
                if len(rows[-1]) != len(names):
                    raise ValueError("%s: line %d has %d values, the header %d" % (path, n, len(rows[-1]), len(names)))
    if names is None:
        raise ValueError("%s: no header row" % path)
    if units is None or len(units) != len(names):
        units = ["s" if i == 0 else unit_from_name(nm) for i, nm in enumerate(names)]
    if "sample_interval_s" in meta:
        dt, t0 = float(meta["sample_interval_s"]), float(meta.get("t0_s", "nan"))
    elif len(rows) > 1:
        dt, t0 = (rows[-1][0] - rows[0][0]) / (len(rows) - 1), rows[0][0]
    else:
        dt, t0 = float("nan"), rows[0][0] if rows else float("nan")
    data = np.array(rows, dtype=float).reshape(len(rows), len(names)) if np is not None else rows
    _typed_provenance(prov)
    rec = Channels(names, units, t0, dt, data, np)
    rec.provenance, rec.summary, rec.parameters = prov, summary, params
    return rec


def read_hdf5(path, use_numpy=None):
    """Read a channels.h5 file (needs h5py and numpy): the datasets of /channels in the order of the root
    attribute ``columns``, their ``unit`` attributes, the provenance (root attributes), /summary and /parameters."""
    import h5py  # optional: only this reader needs it
    import numpy as np  # h5py needs it; the data become lists below when use_numpy is False
    with h5py.File(path, "r") as f:
        names = str(f.attrs["columns"]).split(",")
        grp = f["channels"]
        cols = [grp[nm][()] for nm in names]
        units = [str(grp[nm].attrs.get("unit", "")) for nm in names]
        prov = {k: (v.item() if hasattr(v, "item") else v) for k, v in f.attrs.items()}
        summary = {k: float(v) for k, v in f["summary"].attrs.items()} if "summary" in f else {}
        params = {k: (v.item() if hasattr(v, "item") else v) for k, v in f["parameters"].attrs.items()} \
            if "parameters" in f else {}
    data = np.column_stack(cols) if cols else np.zeros((0, 0))
    if use_numpy is False:
        data = [tuple(float(x) for x in row) for row in data]
        np = None
    rec = Channels(names, units, float(prov["t0_s"]), float(prov["sample_interval_s"]), data, np)
    rec.provenance, rec.summary, rec.parameters = prov, summary, params
    return rec


HDF5_MAGIC = b"\x89HDF\r\n\x1a\n"


def read(path, use_numpy=None):
    """Read any of the formats (chosen by the file's first bytes): binary, HDF5 (h5py), CSV."""
    with open(path, "rb") as f:
        head = f.read(8)
    if head == MAGIC:
        return read_binary(path, use_numpy)
    if head == HDF5_MAGIC:
        return read_hdf5(path, use_numpy)
    return read_csv(path, use_numpy)
