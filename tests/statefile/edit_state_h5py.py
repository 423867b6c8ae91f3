"""Edits a string attribute of an Elaston state file with h5py the way docs/state_h5.md shows.

Runs the second ```python block of the document ("Integrity": set /meta sample_id, recompute
text_checksum) as written, with `path` set. The C++ test then loads the edited file.

usage: edit_state_h5py.py STATE.h5 DOC.md
exit 0 when the block ran, 1 (with a message) otherwise.
"""
import sys

from doc_block import run_python_block


def fail(msg):
    print("edit_state_h5py: " + msg)
    sys.exit(1)


def main():
    path, doc = sys.argv[1], sys.argv[2]
    run_python_block(doc, path, fail, 1)
    print("edit_state_h5py: ok")


if __name__ == "__main__":
    main()
