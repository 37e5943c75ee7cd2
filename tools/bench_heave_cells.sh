#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The certified run's cost in one session (docs/benchmarks.md, "Cells in heave" and "Cells scaled with
# heave"): wall time of the slice search (timings.wall_s) and pose evaluations of
#  (a) the full paper run (swz run: 2951 slices, 0.5 mm, 0.125 deg, S1+S2+S3, 2 threads), alternating
#      with a baseline binary when one is given (two runs each);
#  (b) the same at --z-step 0.2, 0.1 and 0.05 mm (the cost against the number of slices), for both;
#  (c) the same at --tolerance 0.1 and 0.001 deg;
#  (d) the mesh robot against the box robot, --ignore-joint-limits, --z-step 25mm.
# Every run is --no-cylinders (the baseline must know it: tree 4b4a7ee or later).
#
#   tools/bench_heave_cells.sh SWZ_BINARY [BASELINE_SWZ_BINARY]
#
# Prints one markdown table row per run: what, binary, slices, wall (s), pose evaluations.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 SWZ_BINARY [BASELINE_SWZ_BINARY]" >&2
  exit 2
fi
new="$(realpath "$1")"
base="${2:+$(realpath "$2")}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$root"

# run LABEL BINARY ARGS...: one run, one table row.
run() {
  local label="$1" bin="$2"
  shift 2
  "$bin" run "$@" --no-cylinders --yes --out "$tmp/out" > /dev/null
  /usr/bin/python3 - "$tmp/out/summary.json" "$label" "$bin" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
t = s["timings"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {s['slices']} | {t['wall_s']:.2f} | {t['pose_evaluations']} |")
PY
}

echo "| run | binary | slices | wall (s) | pose evaluations |"
echo "| --- | --- | ---: | ---: | ---: |"
for i in 1 2; do
  if [[ -n "$base" ]]; then run "full run ($i)" "$base"; fi
  run "full run ($i)" "$new"
done
for step in 0.2mm 0.1mm 0.05mm; do
  if [[ -n "$base" ]]; then run "--z-step $step" "$base" --z-step "$step"; fi
  run "--z-step $step" "$new" --z-step "$step"
done
for tol in 0.1deg 0.001deg; do run "--tolerance $tol" "$new" --tolerance "$tol"; done
for robot in robots/3rrs_iztech.urdf robots/3rrs_iztech_mesh.urdf; do
  run "$(basename "$robot") --ignore-joint-limits --z-step 25mm" "$new" "$robot" --ignore-joint-limits --z-step 25mm
  if [[ -n "$base" ]]; then
    run "$(basename "$robot") --ignore-joint-limits --z-step 25mm" "$base" "$robot" --ignore-joint-limits --z-step 25mm
  fi
done
