"""Reads an Elaston network file with h5py the way docs/network_vtkhdf.md shows.

Runs the first ```python block of the document as written (with `path` set), then checks what it
produced against the values the C++ test passes: the sphere count N, the contact count M, the number of
wall contacts, and the sum of the energies (17 significant digits; compared to the bit).

usage: read_network_h5py.py NETWORK.vtkhdf DOC.md N M WALLS ENERGY_SUM
exit 0 when everything matches, 1 (with a message) otherwise.
"""
import sys

import h5py
import numpy as np
from doc_block import run_first_python_block


def fail(msg):
    print("read_network_h5py: " + msg)
    sys.exit(1)


def main():
    path, doc = sys.argv[1], sys.argv[2]
    n, m, walls = int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
    energy_sum = float(sys.argv[6])
    ns = run_first_python_block(doc, path, fail)
    points, lines, energy, force = ns["points"], ns["lines"], ns["energy"], ns["force"]
    if ns["n"] != n:
        fail("spheres: %d, expected %d" % (ns["n"], n))
    if points.shape != (n + walls, 3):
        fail("points: shape %s, expected (%d, 3)" % (points.shape, n + walls))
    if lines.shape != (m, 2) or energy.shape != (m,) or force.shape != (m,):
        fail("lines %s, energy %s, force %s: expected %d contacts" % (lines.shape, energy.shape, force.shape, m))
    if int(np.count_nonzero(~ns["sphere_contacts"])) != walls:
        fail("wall contacts: %d, expected %d" % (np.count_nonzero(~ns["sphere_contacts"]), walls))
    total = 0.0
    for e in energy:  # in file order, as the C++ test summed them
        total += float(e)
    if total != energy_sum:
        fail("sum of energies %.17g, expected %.17g" % (total, energy_sum))
    if ns["branch"].shape != (m, 3):
        fail("branch: shape %s" % (ns["branch"].shape,))
    with h5py.File(path, "r") as f:
        unchecked = []
        f.visititems(lambda name, obj: unchecked.append(name) if isinstance(obj, h5py.Dataset)
                     and obj.size > 0 and not obj.fletcher32 else None)
        if unchecked:
            fail("datasets without Fletcher32: %s" % ", ".join(unchecked))
        if int(f["elaston"].attrs["format_version"]) != 2:
            fail("/elaston format_version %r, expected 2" % f["elaston"].attrs["format_version"])
    print("read_network_h5py: ok (%d spheres, %d contacts, %d with walls)" % (n, m, walls))


main()
