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
