"""vtgear.Params as a mapping and a context manager (docs/python.md §2): `in`, iteration in registry order, len,
KeyError (UnknownKeyError, also a VtgError) for an unknown key, collections.abc.Mapping methods, `with` closing the
set; vtgear.__version__ equal to the library's version."""
import collections.abc
import os

import vtgear
from harness import check, done, raises

check(vtgear.__version__ == vtgear.version() == os.environ["VTG_EXPECT_VERSION"],
      "vtgear.__version__ = %s, the library's version" % vtgear.__version__)
keys = [e["key"] for e in vtgear.registry()]
with vtgear.Params() as p:
    check(isinstance(p, collections.abc.Mapping), "Params is a collections.abc.Mapping")
    check("solver.dt" in p and "no.such.key" not in p and 3 not in p, "`in`: a registry key, not an unknown one "
          "or a non-string")
    check(len(p) == len(keys) and list(p) == keys and list(p.keys()) == keys,
          "len and iteration: the %d registry keys in registry order" % len(keys))
    raises(lambda: p["no.such.key"], KeyError, "an unknown key raises KeyError", contains="no.such.key")
    raises(lambda: p["no.such.key"], vtgear.VtgError, "... which is also a VtgError")
    dt_default = vtgear.registry()[keys.index("solver.dt")]["default"]
    check(p.get("no.such.key", 42) == 42 and p.get("solver.dt") == dt_default,
          "Mapping.get: the default for an unknown key, the value for a known one")
    p["gear.backlash"] = 1.5e-4
    check(dict(p.items())["gear.backlash"] == 1.5e-4 and p.as_dict()["gear.backlash"] == 1.5e-4,
          "items() and as_dict() see a value set")
    raises(lambda: p.__setitem__("gear.backlash", -1.0), vtgear.VtgError, "a value out of bounds is refused at once",
           contains="gear.backlash")
    check(p["gear.backlash"] == 1.5e-4, "... and leaves the value as it was")
check(p.handle is None, "leaving `with` frees the set")
done()
