#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# glTF scenes pass the Khronos glTF Validator (tools/validate_gltf.js; npm package gltf-validator, which
# tools/install-deps.sh installs): the box robot and the mesh robot, .gltf and .glb, at a tilted pose and
# with an interfering pose, and swz boundary's SWZ volume: 0 errors and 0 warnings each.
# Usage: tests/cli/gltf_validate_test.sh PATH/TO/swz   (from the repository root)
set -o pipefail
source "$(dirname "$0")/cli_common.sh"
if ! command -v node > /dev/null; then
  echo "SKIP: no Node.js (tools/install-deps.sh installs it)"
  exit 77
fi
if [ ! -f tools/node_modules/gltf-validator/package.json ]; then
  fail "the glTF validator is not installed in tools/node_modules (run tools/install-deps.sh)"
  report gltf_validate_test
  exit 1
fi
files=()
for robot in robots/3rrs_iztech.urdf robots/3rrs_iztech_mesh.urdf; do
  name=$(basename "$robot" .urdf)
  for ext in gltf glb; do
    "$swz" pose "$robot" --z 0.9 --alpha 20 --beta -5 --scene "$tmp/$name.$ext" > /dev/null
    check "$name.$ext written" '[ $? -eq 0 ] && [ -s "$tmp/$name.$ext" ]'
    files+=("$tmp/$name.$ext")
  done
done
# A pose with interfering shapes (red materials): the platform low, tilted into the base.
"$swz" pose --z 0.10 --alpha 25 --pairs --scene "$tmp/interfering.glb" > "$tmp/interfering.json"
check "interfering.glb written, of a pose with interfering pairs" \
  '[ -s "$tmp/interfering.glb" ] && grep -q "\"collide\": true" "$tmp/interfering.json"'
files+=("$tmp/interfering.glb")
# The SWZ volume of swz boundary: one closed mesh with vertex colours.
"$swz" boundary --z-min 0.8 --z-max 1.0 --z-step 0.1 --directions 24 --angle-step 1 --out "$tmp/b" > /dev/null
check "swz_volume.glb written" '[ $? -eq 0 ] && [ -s "$tmp/b/swz_volume.glb" ]'
files+=("$tmp/b/swz_volume.glb")
node tools/validate_gltf.js "${files[@]}" > "$tmp/report.txt" 2>&1
status=$?
cat "$tmp/report.txt"
check "the validator ran on every file and found no error and no warning" \
  '[ $status -eq 0 ] && [ "$(grep -c ": 0 errors, 0 warnings," "$tmp/report.txt")" -eq ${#files[@]} ]'
report gltf_validate_test
