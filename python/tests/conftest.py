import os
import sys

# The module is built into build/python (CTest sets PYTHONPATH); fall back to that for a manual run.
ROOT = os.environ.get("SOC_SOURCE", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
if not any(os.path.isdir(os.path.join(p, "soc")) and p.endswith("python") for p in sys.path):
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))
