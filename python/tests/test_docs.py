import os
import subprocess
import sys

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))


def test_python_md_is_the_docstrings():
    """docs/python.md is generated from the docstrings; a changed docstring needs scripts/python_docs.py."""
    made = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "python_docs.py")], check=True,
                          capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))).stdout
    with open(os.path.join(ROOT, "docs", "python.md"), encoding="utf-8") as f:
        assert f.read() == made, "docs/python.md is stale: PYTHONPATH=build/python python3 scripts/python_docs.py > docs/python.md"
