#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# What a new user's three.js viewers show (tools/check_viewers.js, in headless Chromium): both shipped
# URDFs through urdf-loader at all-zero joints, assembled and upright; the home pose's GLB and OBJ scenes
# through GLTFLoader and OBJLoader, one part per collision shape named link#index, each where urdf-loader
# shows that part. A broken file or an unresolved package:// mesh fails it.
# Usage: tests/cli/viewers_test.sh PATH/TO/swz   (from the repository root)
set -o pipefail
source "$(dirname "$0")/cli_common.sh"
if ! command -v node > /dev/null || [ ! -x /usr/bin/chromium ]; then
  echo "SKIP: no Node.js or no /usr/bin/chromium (tools/install-deps.sh installs them)"
  exit 77
fi
for m in three urdf-loader playwright-core; do
  [ -f "tools/node_modules/$m/package.json" ] || { fail "npm package $m is not in tools/node_modules (run tools/install-deps.sh)"; report viewers_test; exit 1; }
done
for robot in robots/3rrs_iztech.urdf robots/3rrs_iztech_mesh.urdf; do
  name=$(basename "$robot" .urdf)
  # The home pose: the floating joint's origin (z = 0.9 m, level), where every URDF joint is zero.
  "$swz" pose "$robot" --z 0.9 --scene "$tmp/$name.glb" > /dev/null &&
    "$swz" pose "$robot" --z 0.9 --scene "$tmp/$name.obj" > /dev/null
  check "$name: home-pose scenes written" '[ $? -eq 0 ] && [ -s "$tmp/$name.glb" ] && [ -s "$tmp/$name.obj" ]'
  node tools/check_viewers.js --urdf "$robot" --gltf "$tmp/$name.glb" --obj "$tmp/$name.obj" > "$tmp/$name.txt" 2>&1
  status=$?
  cat "$tmp/$name.txt"
  check "$name: every viewer check passed" '[ $status -eq 0 ] && ! grep -q "^FAIL" "$tmp/$name.txt" && [ "$(grep -c "^ok" "$tmp/$name.txt")" -ge 10 ]'
done
# The check can fail: a URDF whose legs are not at home at zero (the passive origins turned back) is
# not assembled there.
sed 's/rpy="0 -1.8324109305406746 0"/rpy="0 0 0"/' robots/3rrs_iztech.urdf > "$tmp/flat.urdf"
node tools/check_viewers.js --urdf "$tmp/flat.urdf" > "$tmp/flat.txt" 2>&1
check "a URDF not assembled at zero joints fails the check" \
  '[ $? -eq 1 ] && grep -q "^FAIL urdf-loader at zero joints: assembled" "$tmp/flat.txt"'
report viewers_test
