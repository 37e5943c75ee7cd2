#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Every tracked C++ file is clean under the project's .clang-format (clang-format 14, Debian's
# clang-format package). Exits 1 and names the files that are not; `tools/check_format.sh --fix` formats
# them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.h.in' | grep -v '\.h\.in$')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_format: ${#bad[@]} of ${#files[@]} C++ files are not clean under .clang-format (tools/check_format.sh --fix):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check_format: ${#files[@]} C++ files clean"
