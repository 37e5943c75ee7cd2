# SPDX-License-Identifier: BSD-3-Clause
"""Builds the Python module `swz` (python/swz_python.cpp, pybind11) with CMake, for the interpreter that runs
this script (pip's), and installs it as a plain extension module. The C++ dependencies are the system's
(tools/install-deps.sh --run, plus pybind11-dev and the interpreter's headers); nothing is downloaded.
Environment: SWZ_CMAKE_ARGS (extra CMake arguments, e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache), SWZ_BUILD_JOBS
(default 2), SWZ_BUILD_DIR (where CMake and setuptools build; default build-python/ in the sources)."""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
BUILD = Path(os.environ.get("SWZ_BUILD_DIR") or ROOT / "build-python").resolve()


def version():
    match = re.search(r"project\(swz VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    if not match:
        sys.exit("setup.py: no 'project(swz VERSION ...)' in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = BUILD / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DSWZ_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}", "-DSWZ_BUILD_TESTS=OFF",
                     "-DSWZ_MPI=OFF"] + shlex.split(os.environ.get("SWZ_CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "swz_python", "-j",
                        os.environ.get("SWZ_BUILD_JOBS", "2")], check=True)
        built = sorted((build / "python").glob("swz*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one module swz*.so in {build / 'python'}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(version=version(), ext_modules=[Extension("swz", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(BUILD / "setuptools")}}, zip_safe=False)
