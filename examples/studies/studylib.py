"""Sweep machinery of the paper's studies (docs/studies.md): grids, case folders, parallel runs, tables.

Standard library only, so that the runner works with any python3. A study is a grid file (JSON) that
expands into cases; each case is one run of the coupled model (the output contract of docs/vehicle.md §6.0) in its own
folder named from its parameters. A case is not rerun when its summary.json exists and the inputs recorded beside it
(case.json) equal the inputs asked for, and the summary's own inputs agree. Progress on stderr.

Two runners (docs/studies.md): by default the Python package (vtgear.run and vtgear.Params in this process: one
thread per job, the library's C calls run in parallel, docs/threading.md); with --vtgear PATH or $VTGEAR a
`vtgear` program, one child process per case (OPENBLAS_NUM_THREADS=1), for another build of the program, a
stand-in program (the tests' fake), or a case that must be killable and isolated.
"""
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))

# Inputs of one case and the `vtgear run` flag of each (the output contract of docs/vehicle.md §6.0).
RUN_FLAGS = (
    ("speed_kmh", "--speed-kmh"),
    ("wheelset", "--wheelset"),
    ("pinion_eccentricity_m", "--pinion-eccentricity"),
    ("gear_eccentricity_m", "--gear-eccentricity"),
    ("duration_s", "--duration"),
    ("integrator", "--integrator"),
)
INPUT_KEYS = tuple(k for k, _ in RUN_FLAGS) + ("seed", "set")
GRID_KEYS = ("speed_kmh", "wheelset", "pinion_eccentricity_m", "gear_eccentricity_m", "seed")

# summary.json keys fixed by the output contract of docs/vehicle.md §6.0 (in this order in the tables).
SUMMARY_KEYS = (
    "speed_kmh", "wheelset", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s", "dt_s",
    "bogie_lat_acc_rms_g", "bogie_vert_acc_rms_g", "gearbox_lat_acc_rms_g", "gearbox_vert_acc_rms_g",
    "dmf_rms_N", "dmf_max_N", "lcf_left_rms_N", "lcf_right_rms_N", "lcf_left_max_N", "lcf_right_max_N",
    "pinion_ang_acc_rms_rad_s2", "gear_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rms_rad_s2",
    "wheel_right_ang_acc_rms_rad_s2", "wall_time_s", "realtime_factor",
)

# channels.csv columns fixed by the output contract of docs/vehicle.md §6.0.
CHANNEL_KEYS = (
    "time_s", "speed_m_s", "dmf_N", "lcf_left_N", "lcf_right_N", "bogie_lat_acc_m_s2", "bogie_vert_acc_m_s2",
    "gearbox_lat_acc_m_s2", "gearbox_vert_acc_m_s2", "pinion_lat_acc_m_s2", "pinion_vert_acc_m_s2",
    "pinion_ang_acc_rad_s2", "gear_ang_acc_rad_s2", "wheel_left_ang_acc_rad_s2", "wheel_right_ang_acc_rad_s2",
)

# docs/vehicle.md §6.0 asks for the left/right wheel-rail longitudinal, lateral and vertical forces; the
# runner does not rely on their exact column names. The names below are the ones this runner expects first (docs/studies.md); any column whose
# name carries the side, the direction and the unit N is accepted as well.
WHEEL_RAIL = {}
for _side in ("left", "right"):
    for _dir, _words in (("long", ("long", "fx", "_x_")), ("lat", ("lat", "fy", "_y_")),
                         ("vert", ("vert", "fz", "_z_", "normal"))):
        WHEEL_RAIL["wr_%s_%s_N" % (_side, _dir)] = (_side, _words)

DEFAULT_SEED_KEY = "track.irregularity.seed"


class StudyError(Exception):
    """A study cannot run: bad grid file, no vtgear program, bad parameter set."""


# ---------------------------------------------------------------------------------------------- vtgear

def find_vtgear(option=None):
    """The vtgear program given by the option, else by $VTGEAR; None when neither is given (the studies then run
    through the Python package, api_runner()).

    The first of these that is given decides: a wrong --vtgear or $VTGEAR is an error, not a reason to run
    another program silently."""
    for where, cand in (("--vtgear", option), ("$VTGEAR", os.environ.get("VTGEAR"))):
        if not cand:
            continue
        path = shutil.which(cand) if os.sep not in cand else cand
        if path and os.path.isfile(path) and os.access(path, os.X_OK):
            return os.path.abspath(path)
        raise StudyError("vtgear program not found: %s %s is not an executable file; build it (scripts/build.sh) "
                         "or pass --vtgear PATH or set $VTGEAR" % (where, cand))
    return None


def import_vtgear():
    """The vtgear Python package: installed, else python/ of this source tree (it finds build/src/libvtgear.so).
    StudyError when it cannot load (not built)."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one simulation per thread: no idle BLAS threads
    try:
        import vtgear
        return vtgear
    except ImportError:
        sys.path.insert(0, os.path.join(SOURCE_DIR, "python"))
    try:
        import vtgear
        return vtgear
    except (ImportError, OSError) as exc:
        raise StudyError("the vtgear Python package does not load (%s); build the library (scripts/build.sh) "
                         "or pass --vtgear PATH to run a vtgear program instead" % exc)


def vtgear_command(vtgear):
    """argv prefix to start vtgear (a .py fake is started with this interpreter)."""
    if vtgear.endswith(".py"):
        return [sys.executable, vtgear]
    return [vtgear]


def set_args(overrides):
    args = []
    for k in sorted(overrides):
        args += ["--set", "%s=%s" % (k, format_value(overrides[k]))]
    return args


def format_value(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _api_params(overrides):
    """A vtgear.Params with the overrides (in key order, as set_args passes them); StudyError names a bad one."""
    vt = import_vtgear()
    p = vt.Params()
    for k in sorted(overrides):
        try:
            p.set("%s=%s" % (k, format_value(overrides[k])))
        except vt.VtgError as exc:
            raise StudyError("parameter override %s=%s: %s" % (k, format_value(overrides[k]), exc))
    return p


def _whole(v):
    return int(v) if isinstance(v, float) and v.is_integer() and abs(v) < 1e15 else v


def query_params(vtgear, overrides):
    """The registry with the overrides: {key: entry} (entry has 'value', 'unit', ...): from the Python package
    when vtgear is None, else from `vtgear params --json` of that program."""
    if vtgear is None:
        p = _api_params(overrides)
        return {e["key"]: dict(e, value=_whole(p[e["key"]]), default=_whole(e.get("default")))
                for e in import_vtgear().registry()}
    cmd = vtgear_command(vtgear) + ["params", "--json"] + set_args(overrides)
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except OSError as exc:
        raise StudyError("cannot start %s: %s" % (vtgear, exc))
    if res.returncode != 0:
        raise StudyError("`%s` failed (status %d): %s" % (" ".join(cmd), res.returncode, res.stderr.strip()))
    try:
        data = json.loads(res.stdout)
        return {e["key"]: e for e in data["params"]}
    except (ValueError, KeyError, TypeError) as exc:
        raise StudyError("`vtgear params --json` printed no parameter list: %s" % exc)


def params_text(vtgear, overrides):
    """The parameter set as text: the Python package's INI case file (every key; `vtgear run params.txt` runs
    it), or the table of `vtgear params` of the program."""
    if vtgear is None:
        p = _api_params(overrides)
        fd, tmp = tempfile.mkstemp(suffix=".ini")
        os.close(fd)
        try:
            p.save(tmp)
            with open(tmp) as f:
                return f.read()
        finally:
            os.remove(tmp)
    cmd = vtgear_command(vtgear) + ["params"] + set_args(overrides)
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    return res.stdout if res.returncode == 0 else res.stderr


def param_value(params, *keys):
    """First of the keys present in a `query_params` result (the value, not the entry)."""
    for k in keys:
        if k in params:
            return params[k]["value"]
    raise StudyError("none of the parameter keys %s is in the registry" % ", ".join(keys))


# ---------------------------------------------------------------------------------------------- grids

def load_grid(path):
    """Read and check a grid file. Returns a dict with study, description, set, duration_s, grid, cases."""
    try:
        with open(path) as f:
            g = json.load(f)
    except OSError as exc:
        raise StudyError("cannot read grid file %s: %s" % (path, exc))
    except ValueError as exc:
        raise StudyError("grid file %s is not valid JSON: %s" % (path, exc))
    if not isinstance(g, dict):
        raise StudyError("grid file %s: the top level must be an object" % path)
    for req in ("study", "duration_s"):
        if req not in g:
            raise StudyError("grid file %s: missing key '%s'" % (path, req))
    if "grid" not in g and "cases" not in g:
        raise StudyError("grid file %s: needs 'grid' (axes) or 'cases' (a list)" % path)
    known = {"study", "description", "set", "duration_s", "integrator", "seed_key", "grid", "cases", "quick",
             "figures"}
    for k in g:
        if k not in known:
            raise StudyError("grid file %s: unknown key '%s' (known: %s)" % (path, k, ", ".join(sorted(known))))
    if not isinstance(g.get("set", {}), dict):
        raise StudyError("grid file %s: 'set' must be an object of key: value" % path)
    for k, v in g.get("grid", {}).items():
        if k not in GRID_KEYS:
            raise StudyError("grid file %s: unknown grid axis '%s' (known: %s)" % (path, k, ", ".join(GRID_KEYS)))
        if not isinstance(v, list) or not v:
            raise StudyError("grid file %s: grid axis '%s' must be a non-empty list" % (path, k))
    if not isinstance(g.get("cases", []), list):
        raise StudyError("grid file %s: 'cases' must be a list of objects" % path)
    g.setdefault("description", "")
    g.setdefault("set", {})
    g.setdefault("grid", {})
    g.setdefault("cases", [])
    g["_path"] = os.path.abspath(path)
    return g


def apply_quick(grid):
    """The --quick variant: the grid's 'quick' block overrides duration and axes (a coarse smoke run)."""
    q = grid.get("quick", {})
    out = dict(grid)
    out["grid"] = dict(grid["grid"])
    if "duration_s" in q:
        out["duration_s"] = q["duration_s"]
    for k, v in q.get("grid", {}).items():
        out["grid"][k] = v
    if "cases" in q:
        out["cases"] = q["cases"]
    return out


def _check_case(c, where):
    s = c["speed_kmh"]
    if not isinstance(s, (int, float)) or isinstance(s, bool) or not (0 < s < 1000):
        raise StudyError("%s: speed_kmh %r is not a speed in km/h" % (where, s))
    if c["wheelset"] not in ("flexible", "rigid"):
        raise StudyError("%s: wheelset %r must be 'flexible' or 'rigid'" % (where, c["wheelset"]))
    for k in ("pinion_eccentricity_m", "gear_eccentricity_m"):
        e = c[k]
        if not isinstance(e, (int, float)) or isinstance(e, bool) or not (0 <= e < 0.01):
            raise StudyError("%s: %s %r must be a length in metres (0 to 0.01)" % (where, k, e))
    if not isinstance(c["seed"], int) or c["seed"] < 0:
        raise StudyError("%s: seed %r must be a non-negative integer" % (where, c["seed"]))
    d = c["duration_s"]
    if not isinstance(d, (int, float)) or not (d > 0):
        raise StudyError("%s: duration_s %r must be positive" % (where, d))


def expand(grid):
    """The cases of a grid: the product of its axes, then its explicit cases; duplicates removed."""
    base = {"speed_kmh": 300.0, "wheelset": "flexible", "pinion_eccentricity_m": 0.0, "gear_eccentricity_m": 0.0,
            "seed": 1, "duration_s": grid["duration_s"], "integrator": grid.get("integrator"),
            "set": dict(grid.get("set", {}))}
    combos = [{}]
    if grid["grid"]:
        for axis in GRID_KEYS:
            if axis in grid["grid"]:
                combos = [dict(c, **{axis: v}) for c in combos for v in grid["grid"][axis]]
    else:
        combos = []
    cases, seen = [], set()
    for i, extra in enumerate(combos + list(grid["cases"])):
        if not isinstance(extra, dict):
            raise StudyError("grid file %s: case %d is not an object" % (grid.get("_path"), i))
        c = dict(base)
        for k, v in extra.items():
            if k == "set":
                if not isinstance(v, dict):
                    raise StudyError("grid file %s: case %d: 'set' must be an object" % (grid.get("_path"), i))
                c["set"] = dict(c["set"], **v)
            elif k in INPUT_KEYS:
                c[k] = v
            else:
                raise StudyError("grid file %s: case %d: unknown key '%s'" % (grid.get("_path"), i, k))
        for k in ("speed_kmh", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s"):
            if isinstance(c[k], int) and not isinstance(c[k], bool):
                c[k] = float(c[k])
        _check_case(c, "grid file %s: case %d" % (grid.get("_path"), i))
        name = case_name(c)
        if name not in seen:
            seen.add(name)
            cases.append(c)
    return cases


def _num(x):
    s = ("%.6g" % x).replace(".", "p").replace("-", "m").replace("+", "")
    return s


def case_name(c):
    """Folder name from the parameters: v300_flexible_pe100um_ge0um_s1_d2s[_newmark][_x<hash of --set>]."""
    name = "v%s_%s_pe%sum_ge%sum_s%d_d%ss" % (
        _num(c["speed_kmh"]), c["wheelset"], _num(round(c["pinion_eccentricity_m"] * 1e6, 6)),
        _num(round(c["gear_eccentricity_m"] * 1e6, 6)), c["seed"], _num(c["duration_s"]))
    if c.get("integrator"):
        name += "_" + c["integrator"]
    if c.get("set"):
        h = hashlib.sha1(json.dumps(c["set"], sort_keys=True).encode()).hexdigest()[:8]
        name += "_x" + h
    return name


def case_inputs(c, seed_key):
    """What is recorded in case.json: exactly what decides the run."""
    return {"speed_kmh": c["speed_kmh"], "wheelset": c["wheelset"], "pinion_eccentricity_m": c["pinion_eccentricity_m"],
            "gear_eccentricity_m": c["gear_eccentricity_m"], "duration_s": c["duration_s"],
            "integrator": c.get("integrator"), "seed": c["seed"], "seed_key": seed_key,
            "set": dict(sorted(c.get("set", {}).items()))}


def run_argv(vtgear, c, seed_key, out_dir):
    argv = vtgear_command(vtgear) + ["run"]
    for key, flag in RUN_FLAGS:
        v = c.get(key)
        if v is None:
            continue
        argv += [flag, format_value(v)]
    overrides = dict(c.get("set", {}))
    overrides[seed_key] = c["seed"]
    argv += set_args(overrides)
    argv += ["--out", out_dir, "--json", "--quiet"]
    return argv


def run_call(c, seed_key):
    """The vtgear.run keyword arguments of a case: the same inputs as run_argv, in the same order (the flags,
    then the --set assignments in key order)."""
    flags = {"speed_kmh": "speed_kmh", "wheelset": "wheelset", "pinion_eccentricity_m": "pinion_eccentricity",
             "gear_eccentricity_m": "gear_eccentricity", "duration_s": "duration", "integrator": "integrator"}
    kw = {flags[key]: c[key] for key, _ in RUN_FLAGS if c.get(key) is not None}
    overrides = dict(c.get("set", {}))
    overrides[seed_key] = c["seed"]
    kw["set"] = ["%s=%s" % (k, format_value(overrides[k])) for k in sorted(overrides)]
    return kw


# ---------------------------------------------------------------------------------------------- resume

def _close(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))
    return a == b


def is_done(case_dir, inputs):
    """True when case_dir holds a summary.json of exactly these inputs (the case need not run again)."""
    try:
        with open(os.path.join(case_dir, "case.json")) as f:
            recorded = json.load(f)
        with open(os.path.join(case_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        return False
    if json.dumps(recorded, sort_keys=True) != json.dumps(inputs, sort_keys=True):
        return False
    for k in ("speed_kmh", "wheelset", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s"):
        if k in summary and not _close(summary[k], inputs[k]):
            return False
    return os.path.isfile(channels_path(case_dir))


# ---------------------------------------------------------------------------------------------- channels

# The runs through the Python package write channels.vtgb (binary doubles: written and read in milliseconds
# instead of about 1 s per case as text); `vtgear run --out` (VTGEAR=program) and the MPI sweep write channels.csv.
CHANNEL_FILES = ("channels.vtgb", "channels.csv")


def channels_path(case_dir):
    """The case's channel file: the first of CHANNEL_FILES that exists (the binary name when none does)."""
    for name in CHANNEL_FILES:
        path = os.path.join(case_dir, name)
        if os.path.isfile(path):
            return path
    return os.path.join(case_dir, CHANNEL_FILES[0])


def _read_binary(path):
    """A .vtgb file as (header, vtgear.channels record), 't' named 'time_s' in the header as in channels_header."""
    try:
        rec = import_vtgear().channels.read(path)
    except (OSError, ValueError) as exc:
        raise StudyError("%s: %s" % (path, exc))
    header = ["time_s" if n.strip() == "t" else n.strip() for n in rec.names]
    return header, rec


def _binary_columns(header, rec, columns=None):
    """{column: [float, ...]} of a record read by _read_binary (only the named columns when given)."""
    want = range(len(header)) if columns is None else [header.index(c) for c in columns if c in header]
    return {header[i]: [float(v) for v in rec.column(i)] for i in want}

def _data_lines(f):
    """The lines of a channel file that are not comments (the solver's CSV writer adds '# ...' lines
    before the header and a '# s,unit,...' line after it)."""
    for line in f:
        if line.strip() and not line.lstrip().startswith("#"):
            yield line


def channels_header(path):
    """Column names of a channel file, .csv or .vtgb ('t' is taken as 'time_s')."""
    if path.endswith(".vtgb"):
        return _read_binary(path)[0]
    with open(path, newline="") as f:
        for row in csv.reader(_data_lines(f)):
            return ["time_s" if h.strip() == "t" else h.strip() for h in row]
    raise StudyError("%s is empty" % path)


def read_channels(path, columns=None):
    """A channel file (.csv or .vtgb) as {column: [float, ...]} (only the named columns when given)."""
    if path.endswith(".vtgb"):
        return _binary_columns(*_read_binary(path), columns)
    header = channels_header(path)
    want = range(len(header)) if columns is None else [header.index(c) for c in columns if c in header]
    data = {header[i]: [] for i in want}
    with open(path, newline="") as f:
        reader = csv.reader(_data_lines(f))
        next(reader)
        for n, row in enumerate(reader):
            try:
                for i in want:
                    data[header[i]].append(float(row[i]))
            except (IndexError, ValueError):
                raise StudyError("%s: data row %d is not %d numbers" % (path, n + 1, len(header)))
    return data


def resolve_wheel_rail(header):
    """{wr_<side>_<dir>_N: column} for the wheel-rail force columns found in a channels.csv header.

    The expected names first; otherwise a column naming the side, the direction, the wheel-rail contact
    (wr, rail, contact, force: `vtgear run` writes wheel_left_long_force_N, ...) and ending in _N; among
    several, the one of wheelset 1 (a name without another
    wheelset number), the shortest first. LCF and DMF columns are never taken."""
    found = {}
    for key, (side, words) in WHEEL_RAIL.items():
        if key in header:
            found[key] = key
            continue
        cands = []
        for h in header:
            low = h.lower()
            if (side in low and low.endswith("_n") and not low.startswith(("lcf", "dmf"))
                    and any(w in low for w in words)
                    and any(w in low for w in ("wr", "rail", "contact", "force"))):
                other_ws = any(d in low for d in "234")
                cands.append((other_ws, len(h), h))
        if cands:
            found[key] = sorted(cands)[0][2]
    return found


def window(t, duration):
    """Index of the first sample of the last `duration` seconds (the statistics window after settling)."""
    if not t:
        return 0
    t0 = t[-1] - duration
    for i, ti in enumerate(t):
        if ti >= t0 - 1e-12:
            return i
    return 0


def rms(xs):
    return math.sqrt(sum(x * x for x in xs) / len(xs)) if xs else float("nan")


def std(xs):
    if not xs:
        return float("nan")
    m = sum(xs) / len(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / len(xs))


STD_CHANNELS = ("dmf_N", "lcf_left_N", "lcf_right_N")


def derived_metrics(case_dir, duration):
    """Over the statistics window (the last duration_s of the channel file), what summary.json does not hold:
    RMS and standard deviation of the wheel-rail forces, standard deviation of the DMF and LCFs."""
    path = channels_path(case_dir)
    if path.endswith(".vtgb"):  # one read of the file for the header and the columns
        header, rec = _read_binary(path)
        cols = resolve_wheel_rail(header)
        data = _binary_columns(header, rec, ["time_s"] + list(cols.values()) + list(STD_CHANNELS))
    else:
        cols = resolve_wheel_rail(channels_header(path))
        data = read_channels(path, ["time_s"] + list(cols.values()) + list(STD_CHANNELS))
    i0 = window(data.get("time_s", []), duration)
    out = {}
    for key, col in sorted(cols.items()):
        xs = data[col][i0:]
        out[key.replace("_N", "_rms_N")] = rms(xs)
        out[key.replace("_N", "_std_N")] = std(xs)
    for col in STD_CHANNELS:  # the fluctuation about the mean (the traction part removed)
        if col in data:
            out[col.replace("_N", "_std_N")] = std(data[col][i0:])
    return out


def cached_derived_metrics(case_dir, duration):
    """derived_metrics, kept in case_dir/derived.json while the channel file (size, mtime) and duration are the
    same: a resumed study does not parse every channel file again."""
    path = channels_path(case_dir)
    st = os.stat(path)
    stamp = {"size": st.st_size, "mtime_ns": st.st_mtime_ns, "duration_s": duration}
    cache = os.path.join(case_dir, "derived.json")
    try:
        with open(cache) as f:
            old = json.load(f)
        if old.get("stamp") == stamp:
            return old["metrics"]
    except (OSError, ValueError, KeyError, AttributeError):
        pass
    metrics = derived_metrics(case_dir, duration)
    with open(cache, "w") as f:
        json.dump({"stamp": stamp, "metrics": metrics}, f, indent=1)
    return metrics


# ---------------------------------------------------------------------------------------------- runner

class Progress:
    """One line on stderr per finished case: count, name, time, cases running, estimated time left."""

    def __init__(self, total, quiet=False, stream=None):
        self.total, self.done, self.quiet = total, 0, quiet
        self.stream = stream or sys.stderr
        self.t0 = time.time()
        self.lock = threading.Lock()
        self.running = 0

    def start(self):
        with self.lock:
            self.running += 1

    def finish(self, name, status, seconds):
        with self.lock:
            self.running -= 1
            self.done += 1
            el = time.time() - self.t0
            left = el / self.done * (self.total - self.done)
            if not self.quiet:
                self.stream.write("[%d/%d] %-7s %s (%.1f s; %d running; elapsed %.0f s, about %.0f s left)\n"
                                  % (self.done, self.total, status, name, seconds, self.running, el, left))
                self.stream.flush()


def _run_program(vtgear, c, seed_key, d, timeout):
    """One case as a `vtgear run` child process (its stderr into run.log, its stdout into run.json)."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", GOTO_NUM_THREADS="1")
    argv = run_argv(vtgear, c, seed_key, d)
    try:
        with open(os.path.join(d, "run.log"), "w") as log:
            log.write("$ %s\n" % " ".join(argv))
            log.flush()
            res = subprocess.run(argv, stdout=subprocess.PIPE, stderr=log, text=True, env=env, timeout=timeout)
        with open(os.path.join(d, "run.json"), "w") as f:
            f.write(res.stdout)
        if res.returncode != 0:
            return "failed", "vtgear run exited with status %d (see %s)" % (res.returncode, os.path.join(d, "run.log"))
    except subprocess.TimeoutExpired:
        return "failed", "vtgear run timed out after %s s" % timeout
    except OSError as exc:
        return "failed", "cannot start vtgear: %s" % exc
    return "ok", ""


_STOP = threading.Event()  # set when the runner is interrupted: the running vtgear.run calls stop


def _run_api(c, seed_key, d, timeout):
    """One case through vtgear.run in this thread: summary.json and channels.vtgb as `vtgear run --out --format vtgb`
    writes them (RunResult.write), run.log (the call, a failure's message), run.json (the summary, as `--json` prints
    it). A timeout stops the run at its next progress call (every 200 steps)."""
    vt = import_vtgear()
    kw = run_call(c, seed_key)
    call = "vtgear.run(%s)" % ", ".join("%s=%r" % kv for kv in kw.items())
    deadline = time.time() + timeout if timeout else None

    def stop(_done, _total):  # a true result stops the run: the timeout, or Ctrl-C in the main thread
        return _STOP.is_set() or (deadline is not None and time.time() > deadline)

    with open(os.path.join(d, "run.log"), "w") as log:
        log.write("$ %s\n" % call)
        try:
            res = vt.run(progress=stop, **kw)
            res.write(d, format="vtgb", command_line=call)
            with open(os.path.join(d, "run.json"), "w") as f:
                json.dump(res.summary_object(call), f, separators=(",", ":"))
                f.write("\n")
        except Exception as exc:  # noqa: BLE001 - a failing case stops nothing (reported, rerun next time)
            log.write("%s\n" % exc)
            if deadline and time.time() > deadline:
                return "failed", "vtgear.run timed out after %s s" % timeout
            return "failed", "vtgear.run failed: %s (see %s)" % (exc, os.path.join(d, "run.log"))
    return "ok", ""


def run_case(vtgear, c, seed_key, cases_dir, progress=None, timeout=None):
    """Run one case unless it is done (vtgear: a program, or None for the Python package). Returns a result dict
    (name, status ok|skipped|failed, dir, message)."""
    name = case_name(c)
    d = os.path.join(cases_dir, name)
    inputs = case_inputs(c, seed_key)
    if is_done(d, inputs):
        return {"name": name, "status": "skipped", "dir": d, "case": c, "message": ""}
    os.makedirs(d, exist_ok=True)
    for stale in ("summary.json",) + CHANNEL_FILES:
        try:
            os.remove(os.path.join(d, stale))
        except OSError:
            pass
    if progress:
        progress.start()
    t0 = time.time()
    if vtgear is None:
        status, msg = _run_api(c, seed_key, d, timeout)
    else:
        status, msg = _run_program(vtgear, c, seed_key, d, timeout)
    if status == "ok" and not os.path.isfile(os.path.join(d, "summary.json")):
        status, msg = "failed", "vtgear run wrote no summary.json into %s" % d
    elif status == "ok" and not os.path.isfile(channels_path(d)):
        status, msg = "failed", "vtgear run wrote no channel file (%s) into %s" % (" or ".join(CHANNEL_FILES), d)
    if status == "ok":
        with open(os.path.join(d, "case.json"), "w") as f:
            json.dump(inputs, f, indent=1, sort_keys=True)
    if progress:
        progress.finish(name, status, time.time() - t0)
    return {"name": name, "status": status, "dir": d, "case": c, "message": msg}


def run_cases(vtgear, cases, seed_key, cases_dir, jobs=None, quiet=False, timeout=None):
    """Run the cases in parallel (jobs at once, default os.cpu_count(): threads calling vtgear.run, or child
    processes of the program); a failing case stops nothing."""
    jobs = max(1, jobs or os.cpu_count() or 1)
    os.makedirs(cases_dir, exist_ok=True)
    todo = []
    results = {}
    for c in cases:
        name = case_name(c)
        if is_done(os.path.join(cases_dir, name), case_inputs(c, seed_key)):
            results[name] = {"name": name, "status": "skipped", "dir": os.path.join(cases_dir, name), "case": c,
                             "message": ""}
        else:
            todo.append(c)
    if not quiet:
        sys.stderr.write("%d cases: %d done before, %d to run on %d %s\n"
                         % (len(cases), len(cases) - len(todo), len(todo), jobs,
                            "threads (vtgear.run)" if vtgear is None else "processes (%s)" % vtgear))
    progress = Progress(len(todo), quiet)
    _STOP.clear()
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futs = [pool.submit(run_case, vtgear, c, seed_key, cases_dir, progress, timeout) for c in todo]
        try:
            for fu in concurrent.futures.as_completed(futs):
                r = fu.result()
                results[r["name"]] = r
                if r["status"] == "failed" and not quiet:
                    sys.stderr.write("  case %s failed: %s\n" % (r["name"], r["message"]))
        except KeyboardInterrupt:  # stop the in-process runs at their next progress call, start no more
            _STOP.set()
            for fu in futs:
                fu.cancel()
            raise
    return [results[case_name(c)] for c in cases]


def table_rows(results):
    """One row per case: case name, status, inputs, every summary.json key, derived wheel-rail RMS."""
    rows = []
    for r in results:
        c = r["case"]
        row = {"case": r["name"], "status": "ok" if r["status"] in ("ok", "skipped") else "failed",
               "seed": c["seed"]}
        if row["status"] == "ok":
            try:
                with open(os.path.join(r["dir"], "summary.json")) as f:
                    summary = json.load(f)
                summary.pop("provenance", None)  # in summary.json beside the case; not a table column
                row.update(summary)
                row.update(cached_derived_metrics(r["dir"], c["duration_s"]))
            except (OSError, ValueError, StudyError, IndexError) as exc:
                row["status"] = "failed"
                r["message"] = "unreadable output: %s" % exc
        for k in ("speed_kmh", "wheelset", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s"):
            row[k] = c[k]
        rows.append(row)
    return rows


def write_table(path, rows):
    keys = ["case", "status", "seed"] + list(SUMMARY_KEYS)
    extra = sorted({k for r in rows for k in r if k not in keys})
    keys += extra
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    return keys


def read_table(path):
    """A summary table back as a list of dicts, numbers as floats."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out = {}
            for k, v in r.items():
                try:
                    out[k] = float(v)
                except (TypeError, ValueError):
                    out[k] = v
            rows.append(out)
    return rows


def run_pool(grid_paths, out_root, vtgear=None, jobs=None, quick=False, quiet=False, timeout=None):
    """The cases of several grids in one pool (each case once, however many grids name it), so that no core waits
    at the end of one study while another study's cases are still to run. The studies then find them done.
    Returns the results (as run_cases)."""
    prog = find_vtgear(vtgear)
    by_key, seen = {}, set()
    for path in grid_paths:
        grid = load_grid(path)
        if quick:
            grid = apply_quick(grid)
        key = grid.get("seed_key", DEFAULT_SEED_KEY)
        for c in expand(grid):
            name = case_name(c)
            if name not in seen:
                seen.add(name)
                by_key.setdefault(key, []).append(c)
    results = []
    for key, cases in by_key.items():
        results += run_cases(prog, cases, key, os.path.join(out_root, "cases"), jobs, quiet, timeout)
    return results


def run_study(grid_path, out_root, vtgear=None, jobs=None, quick=False, quiet=False, timeout=None):
    """Everything for one study: params.json/params.txt, the cases, summary.csv. Returns (grid, results, rows).

    Layout: out_root/cases/<case>/ (shared by the studies, so a case two studies need runs once) and
    out_root/<study>/{params.json,params.txt,summary.csv,failed.txt}."""
    grid = load_grid(grid_path)
    if quick:
        grid = apply_quick(grid)
    cases = expand(grid)
    prog = find_vtgear(vtgear)
    study_dir = os.path.join(out_root, grid["study"])
    os.makedirs(study_dir, exist_ok=True)
    seed_key = grid.get("seed_key", DEFAULT_SEED_KEY)
    params = query_params(prog, grid["set"])  # also checks the study's overrides against the registry
    where = prog or "the vtgear Python package"
    if seed_key not in params:
        raise StudyError("grid file %s: the irregularity seed key '%s' is not in the registry of %s"
                         % (grid["_path"], seed_key, where))
    with open(os.path.join(study_dir, "params.json"), "w") as f:
        json.dump({"study": grid["study"], "vtgear": where, "set": grid["set"], "quick": quick,
                   "params": [params[k] for k in sorted(params)]}, f, indent=1)
    with open(os.path.join(study_dir, "params.txt"), "w") as f:
        if prog is None:
            f.write("# study %s: every parameter with the overrides %s (an INI case file)\n"
                    % (grid["study"], " ".join(set_args(grid["set"]))))
        else:
            f.write("# study %s: `vtgear params %s`\n" % (grid["study"], " ".join(set_args(grid["set"]))))
        f.write(params_text(prog, grid["set"]))
    if not quiet:
        sys.stderr.write("study %s: parameter set written to %s\n"
                         % (grid["study"], os.path.join(study_dir, "params.json")))
    results = run_cases(prog, cases, seed_key, os.path.join(out_root, "cases"), jobs, quiet, timeout)
    rows = table_rows(results)
    write_table(os.path.join(study_dir, "summary.csv"), rows)
    failed = [r for r in results if r["status"] == "failed"]
    with open(os.path.join(study_dir, "failed.txt"), "w") as f:
        for r in failed:
            f.write("%s: %s\n" % (r["name"], r["message"]))
    return grid, results, rows


def select(rows, **where):
    """Rows whose fields equal the given values (floats compared with a relative tolerance)."""
    out = []
    for r in rows:
        if r.get("status", "ok") != "ok":
            continue
        if all(_close(r.get(k), v) for k, v in where.items()):
            out.append(r)
    return out


# ---------------------------------------------------------------------------------------------- documents

def write_between_markers(path, text, begin, end):
    """Replace the text between the marker lines begin ... end of the file at path."""
    with open(path) as f:
        doc = f.read()
    i, j = doc.find(begin), doc.find(end)
    if i < 0 or j < 0 or j < i:
        raise StudyError("%s: the markers %s ... %s are missing" % (path, begin, end))
    with open(path, "w") as f:
        f.write(doc[:i + len(begin)] + "\n" + text + "\n" + doc[j:])


def emit_table(prog, text, counts, write, printed, begin, end):
    """Write a generated table between the markers of the file `write` (if given) and/or print it; the counts on
    stderr. Returns the exit status (1 when the file cannot be written)."""
    if write:
        try:
            write_between_markers(write, text, begin, end)
        except (OSError, StudyError) as exc:
            sys.stderr.write("%s: %s\n" % (prog, exc))
            return 1
    if printed or not write:
        print(text)
    sys.stderr.write("%s: %s\n" % (prog, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    return 0
