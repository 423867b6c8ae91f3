"""Runs a ```python block of a document as written, with `path` set, and returns its names.

Shared by read_state_h5py.py, edit_state_h5py.py and read_network_h5py.py: the examples in docs/ are
the code the tests run.
"""


def run_python_block(doc, path, fail, index):
    """Runs the index-th (0 = first) ```python block of `doc`."""
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    blocks = text.split("```python\n")[1:]
    if len(blocks) <= index:
        fail("%s has %d ```python blocks; the test runs block %d" % (doc, len(blocks), index + 1))
    block = blocks[index].split("```", 1)[0]
    ns = {"path": path}
    exec(compile(block, doc, "exec"), ns)
    return ns


def run_first_python_block(doc, path, fail):
    return run_python_block(doc, path, fail, 0)
