"""setup.py (pip install .) reuses a build folder CMake configured for this Python, and only such a one."""
import ast
import os
import re
import sys

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))


def _functions(root):
    """setup.py's two functions, with its ROOT set to `root` (a folder of the test's own)."""
    tree = ast.parse(open(os.path.join(ROOT, "setup.py"), encoding="utf-8").read())
    ns = {"os": os, "re": re, "sys": sys, "ROOT": root}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in ("configured_for_this_python", "default_build_dir"):
            exec(compile(ast.Module([node], []), "setup.py", "exec"), ns)
    return ns


def test_pip_reuses_build_when_configured_for_this_python(tmp_path):
    ns = _functions(str(tmp_path))
    assert ns["default_build_dir"]() == str(tmp_path / "build" / "pip")  # nothing configured yet
    (tmp_path / "build").mkdir()
    cache = tmp_path / "build" / "CMakeCache.txt"
    cache.write_text("Python_EXECUTABLE:FILEPATH=/nowhere/python9\n")
    assert ns["default_build_dir"]() == str(tmp_path / "build" / "pip")  # another Python's build
    cache.write_text(f"CMAKE_BUILD_TYPE:STRING=Release\nPython_EXECUTABLE:UNINITIALIZED={sys.executable}\n")
    assert ns["default_build_dir"]() == str(tmp_path / "build")
