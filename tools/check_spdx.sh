#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Every tracked source, header, script and CMake file says its licence in its first line (after a script's
# `#!` line): `SPDX-License-Identifier: BSD-3-Clause` (LICENSE, docs/licences.md). Exits 1 and names
# the files that do not. Run from anywhere; ctest `spdx_headers`.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files src include python tests bench tools cmake CMakeLists.txt .ci/run |
  grep -E '(\.(cpp|h|in|js|py|sh)|CMakeLists\.txt|^\.ci/run)$')
bad=()
for f in "${files[@]}"; do
  line=$(head -n 1 "$f")
  [[ $line == '#!'* ]] && line=$(sed -n 2p "$f")
  [[ $line =~ ^(//|#)\ SPDX-License-Identifier:\ BSD-3-Clause$ ]] || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check_spdx: ${#bad[@]} of ${#files[@]} files do not start with SPDX-License-Identifier: BSD-3-Clause:"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "check_spdx: ${#files[@]} files say SPDX-License-Identifier: BSD-3-Clause"
