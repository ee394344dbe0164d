"""Builds soc's Python package for pip: CMake builds the module _soc (the C++ core and its bindings) and
the package gets it, the Python files of python/soc, and the configurations and mazes under soc/share.

The CMake build folder is $SOC_BUILD_DIR, else build/pip. A folder CMake has already configured (such
as build/, which ./test.sh makes) is only brought up to date, so installing from a built tree takes
seconds; otherwise it is configured for this Python, Release, without tests.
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


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("SOC_BUILD_DIR", os.path.join(ROOT, "build", "pip")))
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
