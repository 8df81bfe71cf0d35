"""The library's writer from Python (vtgear.output.write): every format (CSV, .vtgb, HDF5 when built) carries the
provenance of docs/outputs.md -- version, ABI, build id, case name, date, command line, every parameter, the
summary -- and vtgear.channels.read returns it with the data bit for bit. The .vtgb header block is also parsed
here by hand, as a reader in another language would."""
import os
import re
import struct
import tempfile
import threading

import vtgear
from harness import check, done, raises
from vtgear import channels, output

names, units = ["dmf_N", "carbody.z"], ["N", "m"]
cols = [[6241.143897629913, 6300.5, -1e-300], [0.1, 0.2 + 1e-17, 3.0]]
summary = {"dmf_rms_N": 8725.369738628022, "separations": 0.0}
cmd = "study.py --speed 300 --note 'two\twords'"

with tempfile.TemporaryDirectory() as tmp, vtgear.Params() as p:
    p["core.case_name"] = "vtgb provenance"
    p["gear.backlash"] = 1.5e-4
    p["vehicle.run.track"] = "rigid"
    try:
        import h5py  # noqa: F401 - the HDF5 part needs it (Debian python3-h5py)
        formats = ["csv", "vtgb"] + (["h5"] if vtgear.has_hdf5() else [])
    except ImportError:
        formats = ["csv", "vtgb"]
        print("# h5py not importable: the HDF5 part is not exercised")
    for fmt in formats:
        path = os.path.join(tmp, "run." + fmt)
        output.write(path, names, cols, units=units, t0=5e-5, sample_interval=5e-5, params=p, command_line=cmd,
                     summary=summary)
        rec = channels.read(path, use_numpy=False)
        pv = rec.provenance
        check(pv.get("vtgear_version") == vtgear.version() and pv.get("abi_version") == vtgear.abi_version()
              and pv.get("build_id") == vtgear.build_id(), "%s: version, ABI (int), build id (%s)" % (fmt, pv))
        check(pv.get("case_name") == "vtgb provenance" and re.match(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$",
                                                                    pv.get("date_utc", "")),
              "%s: case name and date_utc (%s)" % (fmt, pv.get("date_utc")))
        want_cmd = cmd if fmt == "h5" else cmd.replace("\t", " ")
        check(pv.get("command_line") == want_cmd, "%s: command line (%r)" % (fmt, pv.get("command_line")))
        check(len(rec.parameters) == len(vtgear.registry()) and rec.parameters.get("gear.backlash") == 1.5e-4
              and rec.parameters.get("vehicle.run.track") == "rigid",
              "%s: every parameter (%d), values as set" % (fmt, len(rec.parameters)))
        check(rec.summary == summary, "%s: summary figures exact (%s)" % (fmt, rec.summary))
        check(rec.names == ["t"] + names and rec.units == ["s"] + units and rec.t0 == 5e-5
              and rec.sample_interval == 5e-5, "%s: names, units, t0, sample interval" % fmt)
        exact = all(rec.data[r][c + 1] == cols[c][r] for r in range(3) for c in range(2))
        check(exact, "%s: every value read back bit for bit" % fmt)

    # the .vtgb header by hand: layout lines, then the provenance block, then the column lines
    with open(os.path.join(tmp, "run.vtgb"), "rb") as f:
        blob = f.read()
    (hlen,) = struct.unpack("<I", blob[8:12])
    lines = blob[12:12 + hlen].decode("utf-8").split("\n")
    check(lines[:4] == ["rows=3", "cols=3", "t0=5e-05", "sample_interval=5e-05"], "vtgb: layout lines %s" % lines[:4])
    keys = [ln.split("=", 1)[0] for ln in lines[4:10]]
    check(keys == ["vtgear_version", "abi_version", "build_id", "case_name", "date_utc", "command_line"],
          "vtgb: provenance block in the documented order (%s)" % keys)
    check(lines[10] == "summary dmf_rms_N=8725.369738628022" and lines[12].startswith("parameter "),
          "vtgb: summary lines, then parameter lines (%s, %s)" % (lines[10], lines[12]))
    tabbed = [ln for ln in lines if "\t" in ln]
    check(tabbed == ["t\ts", "dmf_N\tN", "carbody.z\tm"] and lines[-1] == "" and lines[-2] == "carbody.z\tm",
          "vtgb: the only lines with a tab are the column lines, last in the header (%s)" % tabbed)
    check(len(blob) == 12 + hlen + 8 * 3 * 3, "vtgb: header length %d, then 3 x 3 float64" % hlen)

    # a FIFO target (written directly, not through a temporary file): the same bytes as the file
    fifo = os.path.join(tmp, "pipe.vtgb")
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()))
    reader.start()
    output.write(fifo, names, cols, units=units, t0=5e-5, sample_interval=5e-5, params=p, command_line=cmd,
                 summary=summary)
    reader.join(10)
    same = got and len(got[0]) == len(blob) and got[0][:12] == blob[:12] and got[0][-72:] == blob[-72:]
    check(same, "vtgb into a FIFO: header length and data as in a file (%d bytes)" % (len(got[0]) if got else -1))

    # without a parameter set: version, ABI, build id, date, no parameters
    bare = os.path.join(tmp, "bare.vtgb")
    output.write(bare, names, cols, sample_interval=0.001)
    rec = channels.read(bare)
    check(rec.provenance.get("build_id") == vtgear.build_id() and rec.provenance.get("case_name") == ""
          and rec.parameters == {} and "command_line" not in rec.provenance and rec.units == ["s", "", ""],
          "vtgb without parameters: provenance without case name, command line and parameters (%s)" % rec.provenance)
    raises(lambda: output.write(os.path.join(tmp, "x.txt"), names, cols, sample_interval=1.0), ValueError,
           "a name without a known extension", contains=".vtgb")
    raises(lambda: output.write(os.path.join(tmp, "no", "x.vtgb"), names, cols, sample_interval=1.0),
           vtgear.VtgError, "a missing directory: VtgError naming the path", contains="x.vtgb")
    raises(lambda: output.write(bare, ["a\tb"], [[1.0]], sample_interval=1.0), vtgear.VtgError,
           "a channel name with a tab is refused in .vtgb", contains="tab")
    raises(lambda: output.write(bare, names, [[1.0], [1.0, 2.0]], sample_interval=1.0), ValueError,
           "columns of unequal length", contains="unequal")
done()
