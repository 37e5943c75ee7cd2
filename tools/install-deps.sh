#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian packages swz needs to build, test and plot. Run as root (or with sudo).
# tools/install-deps.sh --run: only what building, running and plotting need (README, first command);
# without it, the test tools too (README, second command; .ci/run).
# Every package is one of Debian 12's; see README.md ("Dependencies") for why each is there.
set -euo pipefail
# What the main job needs (README, first command): build the library and the CLI, run it, plot its table.
run_packages=(
  build-essential cmake pkg-config       # compiler and build
  libeigen3-dev                          # linear algebra (kinematics, Jacobians)
  liburdfdom-dev                         # URDF parser
  libtinyxml2-dev                        # SRDF parser (collision list, ball cones)
  libfcl-dev libccd-dev                  # collision checking (interference, S3)
  libassimp-dev                          # mesh loading (STL, OBJ, DAE)
  libcli11-dev                           # command line
  nlohmann-json3-dev                     # JSON summary and pose output
  libcgal-dev                            # exact predicates of the triangle test; its exact test oracle
  python3-matplotlib                     # tools/plot_*.py
)
# What the test suite needs besides (README, second command), and the optional parts it tests.
test_packages=(
  liburdfdom-tools                       # check_urdf for the tests
  libgtest-dev libgmock-dev              # test suite
  libbenchmark-dev                       # bench/ (optional)
  libopenmpi-dev openmpi-bin             # swz sweep over MPI ranks (mpirun)
  libpagmo-dev                           # swz optimize (pagmo2: NSGA-II, MOEA/D, CMA-ES, SADE, DE; optional)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/) and its tests
  clang libclang-rt-14-dev               # libFuzzer targets (tools/run_fuzzers.sh), the sanitizer build
  clang-tidy cppcheck                    # tools/static_check.sh
  doxygen                                # the API reference (cmake --build build --target doc; ctest doxygen)
  libresource-retriever-dev libkdl-parser-dev liborocos-kdl-dev  # ROS consumers of the URDFs (tests/ros)
  chromium                               # headless browser of the three.js viewer test (tools/check_viewers.js)
  libompl-dev                            # swz plan's planners (optional at build time: -DSWZ_OMPL)
)
packages=("${run_packages[@]}")
scope=all
if [ "${1:-}" = "--run" ]; then
  scope=run
elif [ -n "${1:-}" ]; then
  echo "install-deps: usage: tools/install-deps.sh [--run]   (--run: only what building and running swz needs)" >&2
  exit 2
else
  packages+=("${test_packages[@]}")
fi
# Node.js and npm, for the glTF validator of the scene-export test (tests/cli/gltf_validate_test.sh),
# from Debian when the machine has no npm of its own.
[ "$scope" = all ] && ! command -v npm > /dev/null && packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# Test tools from npm, pinned, into tools/node_modules (nothing is written outside tools/): the Khronos glTF
# validator (tools/validate_gltf.js), and three.js, its URDF loader and playwright-core, which drives
# Debian's chromium, for the viewer test (tools/check_viewers.js). Installed together: npm drops
# packages of an earlier --no-save install.
npm_packages=(gltf-validator@2.0.0-dev.3.10 three@0.187.0 urdf-loader@0.13.1 playwright-core@1.66.1)
tools_dir="$(cd "$(dirname "$0")" && pwd)"
npm_missing=0
for p in "${npm_packages[@]}"; do
  [ -f "$tools_dir/node_modules/${p%@*}/package.json" ] || npm_missing=1
done
if [ "$scope" = all ] && command -v npm > /dev/null && [ $npm_missing -eq 1 ]; then
  echo "install-deps: npm install ${npm_packages[*]} (into tools/node_modules)"
  npm install --prefix "$tools_dir" --no-save --no-audit --no-fund --no-package-lock "${npm_packages[@]}" > /dev/null
fi
