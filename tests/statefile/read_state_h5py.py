"""Reads an Elaston state file with h5py the way docs/state_h5.md shows.

Runs the first ```python block of the document as written (with `path` set), then checks what it
produced against the values the C++ test passes: the sphere count, and the position and radius of the
spheres with sample ids 0 and N-1, to the bit (the numbers are passed with 17 significant digits).

usage: read_state_h5py.py STATE.h5 DOC.md N x0 y0 z0 r0 xl yl zl rl
exit 0 when everything matches, 1 (with a message) otherwise.
"""
import sys

import h5py
import numpy as np
from doc_block import run_first_python_block


def fail(msg):
    print("read_state_h5py: " + msg)
    sys.exit(1)


def main():
    path, doc = sys.argv[1], sys.argv[2]
    n = int(sys.argv[3])
    first = [float(v) for v in sys.argv[4:8]]
    last = [float(v) for v in sys.argv[8:12]]

    ns = run_first_python_block(doc, path, fail)

    positions, radii = ns["positions"], ns["radii"]
    if positions.shape != (n, 3) or positions.dtype != np.float64:
        fail("positions: shape %s dtype %s, expected (%d, 3) float64" % (positions.shape, positions.dtype, n))
    if radii.shape != (n,) or radii.dtype != np.float64:
        fail("radii: shape %s dtype %s, expected (%d,) float64" % (radii.shape, radii.dtype, n))
    for k, want in ((0, first), (n - 1, last)):
        got = list(positions[k]) + [radii[k]]
        if got != want:
            fail("sphere %d: got %r, expected %r" % (k, got, want))
    if ns["pressure"] != 2.0:
        fail("meta pressure %r, expected 2.0" % ns["pressure"])
    if not isinstance(ns["method"], str) or ns["method"] != "fire":
        fail("config/relaxation method %r, expected the str 'fire'" % ns["method"])

    with h5py.File(path, "r") as f:
        flag = f["run"].attrs["preload_done"]
        if not isinstance(flag, np.bool_) or flag:
            fail("run preload_done %r (%s), expected numpy.bool_ False" % (flag, type(flag)))
        if f["config/integration"].attrs["lanes"].dtype != np.int32:
            fail("config/integration lanes is not int32")
        if f["run"].attrs["sample_seed"].dtype != np.uint64:
            fail("run sample_seed is not uint64")
        if not isinstance(f.attrs["program_version"], str):
            fail("program_version is not a str")
        # Every non-empty dataset carries HDF5's Fletcher32 checksum (h5py verifies it on reading).
        unchecked = []
        f.visititems(lambda name, obj: unchecked.append(name) if isinstance(obj, h5py.Dataset)
                     and obj.size > 0 and not obj.fletcher32 else None)
        if unchecked:
            fail("datasets without Fletcher32: %s" % ", ".join(unchecked))
        if f.attrs["text_checksum"].dtype != np.uint64:
            fail("text_checksum is not uint64")
    print("read_state_h5py: ok (%d spheres)" % n)


if __name__ == "__main__":
    main()
