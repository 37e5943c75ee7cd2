#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Static analysis of src/: clang-tidy (checks in .clang-tidy: bugprone-*, performance-*, a few readability
# ones) over every library and command-line source, with the compile flags of a build's
# compile_commands.json, and cppcheck (warning, performance, portability). Exits 1 on any finding.
# Usage: tools/static_check.sh [--cppcheck-only] [BUILD_DIR]   (default build-tidy, configured here when
# missing). clang-tidy takes about 10 min on 2 cores (574 s; 13-48 s a file: the CLI11 and JSON headers are
# the dearest), past CI's budget, so .ci/run runs cppcheck only (5 s) and clang-tidy runs by hand before
# each landing (docs/reliability.md).
# Inline suppressions (NOLINT(check) / cppcheck-suppress) must say why on the same line.
set -euo pipefail
cd "$(dirname "$0")/.."
tidy=1
if [ "${1:-}" = "--cppcheck-only" ]; then
  tidy=0
  shift
fi
build="${1:-build-tidy}"
if [ ! -f "$build/src/generated/swz/version.h" ] || { [ "$tidy" -eq 1 ] && [ ! -f "$build/compile_commands.json" ]; }; then
  cmake -S . -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DSWZ_BUILD_TESTS=OFF > /dev/null
fi
sources=$(git ls-files 'src/*.cpp' 'src/**/*.cpp')
status=0
if [ "$tidy" -eq 1 ]; then
  echo "static_check: clang-tidy on $(echo "$sources" | wc -l) files"
  if ! echo "$sources" | xargs -P 2 -n 1 clang-tidy -p "$build" --quiet 2> /dev/null > "$build/clang-tidy.log"; then
    status=1
  fi
  if grep -E "(warning|error):" "$build/clang-tidy.log"; then status=1; fi
fi
echo "static_check: cppcheck"
if ! cppcheck --quiet --error-exitcode=1 --enable=warning,performance,portability --std=c++17 --language=c++ \
    --inline-suppr --suppress=missingIncludeSystem -I include -I src -I "$build/src/generated" $sources; then
  status=1
fi
[ "$status" -eq 0 ] && echo "static_check: clean" || echo "static_check: findings above"
exit $status
