"""Runs the first ```python block of a document as written, with `path` set, and returns its names.

Shared by read_state_h5py.py and read_network_h5py.py: the examples in docs/ are the code the tests run.
"""


def run_first_python_block(doc, path, fail):
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    if "```python\n" not in text:
        fail(doc + " has no ```python block")
    block = text.split("```python\n", 1)[1].split("```", 1)[0]
    ns = {"path": path}
    exec(compile(block, doc, "exec"), ns)
    return ns
