#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the built swz into a scratch prefix, then builds and runs a separate project that uses
# find_package(swz) and calls the engine. Usage: run.sh BUILD_DIR WORK_DIR [PYTHON PYTHON_DIR]
# (PYTHON_DIR: the Python module's folder under the prefix, when the build made the module.)
set -euo pipefail
build="$1"; work="$2"; python="${3:-}"; python_dir="${4:-}"; here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# The licence is installed with the documentation and beside the ROS manifest that names it.
cmp "$here/../../LICENSE" "$work/prefix/share/doc/swz/LICENSE"
cmp "$here/../../LICENSE" "$work/prefix/share/swz/LICENSE"
test -s "$work/prefix/share/doc/swz/licences.md"
grep -q '<license file="LICENSE">BSD-3-Clause</license>' "$work/prefix/share/swz/package.xml"
# The stateful pose prover is internal (src/margins/pose_evaluator.h): no installed header names it.
if grep -rnwE "PoseEvaluator|PairProofFallback|namespace internal" "$work/prefix/include/swz"; then
  echo "cmake_export: an installed header exposes the internal pose prover"; exit 1
fi
cmake -S "$here/consumer" -B "$work/consumer-build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/consumer-build" > "$work/build.log"
"$work/consumer-build/swz_consumer" "$work/prefix/share/swz/robots/3rrs_iztech.urdf"
# The installed swz finds its default robot, and the mesh robot's package://swz/meshes/ files, in
# PREFIX/share/swz from any working directory (here one without a robots/ folder).
mkdir -p "$work/elsewhere"
(cd "$work/elsewhere" && "$work/prefix/bin/swz" run --z-min 0.9 --z-max 0.9 --out out > /dev/null)
grep -q "\"file\": \"$work/prefix/share/swz/robots/3rrs_iztech.urdf\"" "$work/elsewhere/out/summary.json"
(cd "$work/elsewhere" && "$work/prefix/bin/swz" pose robots/3rrs_iztech_mesh.urdf --z 0.9 > pose.json)
grep -q "$work/prefix/share/swz/meshes/gearbox.stl" "$work/elsewhere/pose.json"
echo "cmake_export: the installed swz runs from any folder"
# The installed Python module (when the build made it): imported from PREFIX/PYTHON_DIR in a folder
# without the sources, it loads the installed mesh robot (package://swz/ meshes from share/swz) and
# solves a slice.
if [ -n "$python" ]; then
  module=$(find "$work/prefix/$python_dir" -maxdepth 1 -name 'swz*.so' 2> /dev/null | head -n 1 || true)
  [ -n "$module" ] || { echo "cmake_export: no Python module in PREFIX/$python_dir"; exit 1; }
  (cd "$work/elsewhere" && PYTHONPATH="$(dirname "$module")" "$python" -c "
import sys, swz
assert swz.__file__.startswith(sys.argv[1]), swz.__file__
robot = swz.load_robot(sys.argv[1] + '/share/swz/robots/3rrs_iztech_mesh.urdf')
row = swz.search_slice(robot, 0.9, angle_step_rad=0.02)
assert row['centre_reachable'] and row['s3']['radius_rad'] > 0.3, row
" "$work/prefix")
  echo "cmake_export: the installed Python module imports and runs"
fi
