"""Builds soc's Python package for pip: CMake builds the module _soc (the C++ core and its bindings) and
the package gets it, the Python files of python/soc, and the configurations and mazes under soc/share.

The CMake build folder is $SOC_BUILD_DIR; else build/, when ./test.sh or ./run.sh configured it for this
Python; else build/pip. A folder CMake has already configured is only brought up to date, so installing
from a built tree takes seconds; otherwise it is configured for this Python, Release, without tests, and
built (a first build of the module takes several minutes on 2 cores; `pip install -v` shows CMake's
progress).
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(soc VERSION (\S+)", f.read()).group(1)


def configured_for_this_python(build_dir):
    """Whether CMake configured `build_dir` for the interpreter running this (the same file, followed
    through links: a virtual environment's python is Debian's)."""
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt"), encoding="utf-8") as f:
            found = re.search(r"^Python_EXECUTABLE:[A-Z]+=(.*)$", f.read(), re.M)
    except OSError:
        return False
    return bool(found) and os.path.realpath(found.group(1)) == os.path.realpath(sys.executable)


def default_build_dir():
    main = os.path.join(ROOT, "build")
    return main if configured_for_this_python(main) else os.path.join(ROOT, "build", "pip")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("SOC_BUILD_DIR") or default_build_dir())
        print(f"setup.py: the module _soc from CMake's build in {build_dir}", file=sys.stderr)
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            subprocess.run(["cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DSOC_BUILD_TESTS=OFF", f"-DPython_EXECUTABLE={os.path.realpath(sys.executable)}"],
                           check=True)
        subprocess.run(["cmake", "--build", build_dir, "--target", "_soc", "--parallel"], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(build_dir, "python", "soc", "_soc" + suffix)
        if not os.path.exists(built):
            sys.exit(f"setup.py: CMake built no {built} (is {build_dir} configured for another Python?)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(built, target)


class WithData(build_py):
    """The package's Python files, and soc/share/configs and soc/share/data (soc.data_file finds them)."""

    def run(self):
        super().run()
        for folder in ("configs", "data"):
            target = os.path.join(self.build_lib, "soc", "share", folder)
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(os.path.join(ROOT, folder), target)


setup(
    version=version(),
    packages=["soc"],
    package_dir={"soc": "python/soc"},
    ext_modules=[Extension("soc._soc", sources=[])],
    cmdclass={"build_ext": CMakeBuild, "build_py": WithData},
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build"}},
    zip_safe=False,
)
