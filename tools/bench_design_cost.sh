#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The per-design cost of a sweep (docs/benchmarks.md, "The per-design cost of sweeps", issue 33): user CPU
# of `swz sweep SPEC --threads 1` over its designs, in interleaved rounds of
#  (a) a baseline binary on the spec as written (when given),
#  (b) this binary on the spec as written (the design studies' defaults: tolerance 0.1 deg, ...),
#  (c) this binary with the spec's resolution.tolerance_deg set to 0.01 (swz run's default bracket).
# Each design runs on one thread, so user CPU / designs is the CPU cost per design; the spread is that of
# the journal's per-design wall times (wall_time_s: on a loaded machine an upper bound of the CPU).
#
#   tools/bench_design_cost.sh SWZ_BINARY [BASELINE_SWZ_BINARY [SPEC [ROUNDS]]]
#
# SPEC defaults to robots/sweep_lhs200.json, ROUNDS to 2. Prints one markdown table row per run.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $# -lt 1 || $# -gt 4 ]]; then
  echo "usage: $0 SWZ_BINARY [BASELINE_SWZ_BINARY [SPEC [ROUNDS]]]" >&2
  exit 2
fi
new="$(realpath "$1")"
base="${2:+$(realpath "$2")}"
spec="$(realpath "${3:-$root/robots/sweep_lhs200.json}")"
rounds="${4:-2}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The spec with its robot paths made absolute, and its copy at tolerance 0.01 deg.
/usr/bin/python3 - "$spec" "$tmp" <<'PY'
import json, os, sys
spec, tmp = sys.argv[1], sys.argv[2]
s = json.load(open(spec))
for key in ("robot", "srdf"):
    if key in s:
        s[key] = os.path.normpath(os.path.join(os.path.dirname(spec), s[key]))
json.dump(s, open(os.path.join(tmp, "spec.json"), "w"))
s["resolution"]["tolerance_deg"] = 0.01
json.dump(s, open(os.path.join(tmp, "spec_0.01.json"), "w"))
PY

# run LABEL BINARY SPEC: one sweep, one table row.
run() {
  local label="$1" bin="$2" file="$3"
  rm -rf "$tmp/out"
  /usr/bin/time -f "%U %e" -o "$tmp/time" "$bin" sweep "$file" --threads 1 --fresh --quiet --out "$tmp/out"
  /usr/bin/python3 - "$tmp/out" "$label" "$(cat "$tmp/time")" <<'PY'
import json, statistics, sys
out, label, (user, wall) = sys.argv[1], sys.argv[2], sys.argv[3].split()
walls = [json.loads(l)["wall_time_s"] for l in open(out + "/journal.jsonl").read().splitlines()[1:]]
n = len(walls)
print(f"| {label} | {n} | {float(user):.1f} | {float(user) / n:.3f} | {statistics.median(walls):.3f} "
      f"| {min(walls):.3f}-{max(walls):.3f} | {float(wall):.1f} |")
PY
}

echo "| run | designs | user CPU (s) | CPU per design (s) | design wall median (s) | design wall min-max (s) | wall (s) |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"
for ((r = 1; r <= rounds; ++r)); do
  [[ -n "$base" ]] && run "base, spec as written" "$base" "$tmp/spec.json"
  run "new, spec as written (defaults)" "$new" "$tmp/spec.json"
  run "new, tolerance_deg 0.01" "$new" "$tmp/spec_0.01.json"
done
