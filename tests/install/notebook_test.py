"""Executes examples/python/tour.ipynb with nbclient (a fresh kernel, every cell, in order); a cell that
raises, an assertion included, fails the test. Run by ctest with PYTHONPATH at the built module."""
import os
import sys

import nbclient
import nbformat

path = sys.argv[1]
nb = nbformat.read(path, as_version=4)
client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                 resources={"metadata": {"path": os.path.dirname(path)}})
client.execute()
images = sum(1 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
             if "image/png" in o.get("data", {}))
texts = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
assert images == 3, f"expected 3 figures, the notebook drew {images}"
assert "better arm" in texts and "steps per regime" in texts
print(f"ok   {os.path.basename(path)}: every cell ran, {images} figures")
