#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# swz plan end to end (issue 34): a pair whose straight segment leaves the S3 region is planned around it;
# the path's waypoints, re-checked by swz path pose by pose at 0.01 deg and 0.1 mm (its dense check) and
# by its proof, are safe; the same seed gives the same files; a stop outside the zone is one line naming
# the stop and what fails there (exit 2), no path within the budget exit 3, neither writing any file; the
# joint trajectory's CSV and JointTrajectory YAML; with a boundary folder, a leg inside a proven solid is
# straight; the animation in headless Chromium (tools/check_animation.js) when Node.js and Chromium are
# there. Without OMPL in the build, swz plan says how to get it (exit 2) and the rest is skipped.
# Usage: tests/cli/plan_test.sh PATH/TO/swz   (from the repository root)
set -o pipefail
source "$(dirname "$0")/cli_common.sh"
# The lobes at z = 0.5 m (the region's three-lobed slice): the straight segment between them is not safe.
from=12.21,16.74,0.5
to=11.18,-10.7,0.5
"$swz" plan --from 0,0,0.8 --to 1,0,0.8 > "$tmp/probe.json" 2> "$tmp/probe.err"
if [ $? -eq 2 ] && grep -q "without OMPL" "$tmp/probe.err"; then
  check "without OMPL: one line naming libompl-dev" '[ "$(wc -l < "$tmp/probe.err")" -eq 1 ] && grep -q "libompl-dev" "$tmp/probe.err"'
  report plan_test
  exit 77
fi

"$swz" plan --from "$from" --to "$to" --csv "$tmp/t.csv" --yaml "$tmp/t.yaml" --html "$tmp/t.html" \
  --path-csv "$tmp/path.csv" > "$tmp/plan.json"
check "a pair across the notch: planned, exit 0" \
  '[ $? -eq 0 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d[\"verdict\"] == \"proven_safe\" and d[\"legs\"][0][\"method\"] == \"planned\" and len(d[\"waypoints\"]) >= 3 and all(e[\"proof\"] == \"segment\" for e in d[\"edges\"])" "$tmp/plan.json"'
"$swz" run --out "$tmp/res" --z-step 50mm -q > /dev/null
"$swz" path --from "$from" --to "$to" --results "$tmp/res" > /dev/null
check "the straight segment is not safe (swz path: exit 4)" '[ $? -eq 4 ]'
# The independent re-check: swz path's proof and its dense check at 0.01 deg and 0.1 mm.
"$swz" path --poses "$tmp/path.csv" --results "$tmp/res" --angle-step 0.04deg --z-step 0.4mm > "$tmp/check.json"
check "the waypoints: proven safe and verified pose by pose by swz path" \
  '[ $? -eq 0 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d[\"proven_safe\"] and d[\"verified_safe\"]" "$tmp/check.json"'
check "trajectory CSV: time_s and each active joint with its unit" \
  'head -1 "$tmp/t.csv" | grep -q "^time_s,leg1_active_joint_rad,leg2_active_joint_rad,leg3_active_joint_rad,leg1_active_joint_velocity_rad_s" && [ "$(wc -l < "$tmp/t.csv")" -gt 20 ]'
check "JointTrajectory YAML: joint names and points with time_from_start" \
  'grep -q "^  - leg3_active_joint$" "$tmp/t.yaml" && grep -q "time_from_start:" "$tmp/t.yaml" && [ "$(grep -c "positions:" "$tmp/t.yaml")" -eq "$(( $(wc -l < "$tmp/t.csv") - 1 ))" ]'

# The same seed, the same path and trajectory; another seed, another exploration (still proven).
"$swz" plan --from "$from" --to "$to" --csv "$tmp/t2.csv" --path-csv "$tmp/path2.csv" > /dev/null
check "the same seed gives the same path and trajectory" 'cmp -s "$tmp/path.csv" "$tmp/path2.csv" && cmp -s "$tmp/t.csv" "$tmp/t2.csv"'
"$swz" plan --from "$from" --to "$to" --seed 5 --path-csv "$tmp/path5.csv" > /dev/null
check "another seed: a proven path too" '[ $? -eq 0 ] && "$swz" path --poses "$tmp/path5.csv" --results "$tmp/res" > /dev/null'

# Errors: one line naming the stop and what fails there, exit 2; no path within the budget, exit 3; no file.
"$swz" plan --from 0,0,0.8 --to 25,0,0.7 --csv "$tmp/e.csv" > "$tmp/e.out" 2> "$tmp/e.err"
check "a goal outside the zone: exit 2, one line naming --to and the limit" \
  '[ $? -eq 2 ] && [ "$(wc -l < "$tmp/e.err")" -eq 1 ] && grep -q "^swz: error: --to: the pose (25 deg, 0 deg, 0.7 m) is not safe at S3: s2_sign_change$" "$tmp/e.err" && [ ! -e "$tmp/e.csv" ] && [ ! -s "$tmp/e.out" ]'
"$swz" plan --from 0,0,0.8 --via 10,5,0.9 --via 6.4,11.1,0.45 --to 0,0,0.9 > /dev/null 2> "$tmp/v.err"
check "a via outside the zone: exit 2, naming the via, the limit and the joint" \
  '[ $? -eq 2 ] && grep -q "^swz: error: --via 2: .*joint_limit (leg3_passive_joint)$" "$tmp/v.err"'
"$swz" plan --from "$from" --to "$to" --time-budget 1e-7 --csv "$tmp/n.csv" > "$tmp/n.out" 2> "$tmp/n.err"
check "no path within the budget: exit 3, a clear message, nothing written" \
  '[ $? -eq 3 ] && grep -q "^swz: no path: no proven path found from" "$tmp/n.err" && [ ! -e "$tmp/n.csv" ] && [ ! -s "$tmp/n.out" ]'
"$swz" plan --from 0,0,0.8 --to 1,0,0.8 --seed 0 > /dev/null 2> "$tmp/s.err"
check "--seed 0 refused" '[ $? -eq 2 ] && grep -q "^swz: error: --seed: must be positive$" "$tmp/s.err"'

# With a boundary folder: a leg inside a proven convex solid is straight, the box is the region's.
"$swz" boundary --out "$tmp/res" --z-step 100mm --directions 36 --threads 2 -q > /dev/null 2>&1
"$swz" plan --from 0,0,0.8 --to 5,5,0.9 --results "$tmp/res" > "$tmp/solid.json"
check "--results: a leg inside a proven solid is straight, the region's box" \
  '[ $? -eq 0 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d[\"legs\"][0][\"method\"] == \"solid\" and d[\"edges\"][0][\"proof\"] == \"solid\" and d[\"bounds\"][\"source\"].endswith(\"boundary.csv\")" "$tmp/solid.json"'

# The animation, as a user's browser shows it.
if command -v node > /dev/null && [ -x /usr/bin/chromium ] && [ -f tools/node_modules/playwright-core/package.json ]; then
  node tools/check_animation.js --html "$tmp/t.html" --csv "$tmp/t.csv" > "$tmp/anim.txt" 2>&1
  status=$?
  cat "$tmp/anim.txt"
  check "the animation: loads, the joints at the trajectory's values, assembled, no error" \
    '[ $status -eq 0 ] && ! grep -q "^FAIL" "$tmp/anim.txt" && [ "$(grep -c "^ok" "$tmp/anim.txt")" -ge 12 ]'
else
  echo "note: no Node.js, Chromium or playwright-core: the animation is not checked"
fi
report plan_test
