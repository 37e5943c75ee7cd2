#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Python package (pyproject.toml + setup.py, issue 36): pip installs it into a fresh venv without
# network (--no-build-isolation: the venv's own setuptools; --system-site-packages: Debian's NumPy), and
# the venv's python imports it from there and runs a slice, without PYTHONPATH.
# Usage: python_package_test.sh PYTHON WORK_DIR   (run from the repository root)
set -u
python="$1"
work="$2"
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "python_package: FAIL: $*"; exit 1; }
"$python" -m venv --system-site-packages "$work/venv" || fail "$python -m venv"
# The build folder in the work folder; ccache when the machine has it (the library's objects are the
# main build's).
launcher=""
command -v ccache > /dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
SWZ_BUILD_DIR="$work/build" SWZ_CMAKE_ARGS="$launcher" PIP_NO_INDEX=1 \
  "$work/venv/bin/pip" install --no-build-isolation --no-deps -q . > "$work/pip.txt" 2>&1 \
  || fail "pip install: $(tail -20 "$work/pip.txt")"
cd "$work" || exit 1
env -u PYTHONPATH "$work/venv/bin/python" - "$OLDPWD/robots/3rrs_iztech.urdf" <<'PY' || fail "the installed module"
import math, pathlib, sys
import swz
assert pathlib.Path(swz.__file__).is_relative_to(pathlib.Path(sys.prefix)), swz.__file__  # the venv's copy
robot = swz.load_robot(pathlib.Path(sys.argv[1]))
row = swz.search_slice(robot, 0.9, branch="out", angle_step_rad=math.radians(1))
assert row["s3"]["limit"] == "joint_limit" and row["s3"]["leg"].startswith("leg"), row
print("python_package: installed", swz.__file__, swz.__version__)
PY
echo "python_package: 1 passed, 0 failed"
