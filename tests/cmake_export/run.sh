#!/usr/bin/env bash
# Installs the built swz into a scratch prefix, then builds and runs a separate project that uses
# find_package(swz) and calls the engine. Usage: run.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"; work="$2"; here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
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
