#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# What the boxes cost: runs swz on the box robot and on the mesh robot (same kinematics, same limits,
# meshes inside the boxes) over the full heave range, with the joint limits (the SWZ) and with
# interference alone (what the collision geometry allows), and prints the r_s3 table side by side with
# the run times; and the cross-check of FCL and the triangle test on the mesh robot (every pose,
# interference alone, at BOTH_Z_STEP). Usage: tools/compare_box_mesh.sh [SWZ] [Z_STEP] [BOTH_Z_STEP] [OUT_DIR]
set -euo pipefail
swz="${1:-build/src/swz}"
z_step="${2:-5mm}"
both_z_step="${3:-50mm}"
out="${4:-/tmp/swz_box_vs_mesh}"
mkdir -p "$out"
for robot in 3rrs_iztech 3rrs_iztech_mesh; do
  for mode in limits interference; do
    extra=()
    [ "$mode" = interference ] && extra=(--ignore-joint-limits)
    "$swz" run "robots/$robot.urdf" --z-step "$z_step" "${extra[@]}" --out "$out/${robot}_$mode" > /dev/null
  done
done
"$swz" run robots/3rrs_iztech_mesh.urdf --z-step "$both_z_step" --ignore-joint-limits --collision both \
  --out "$out/3rrs_iztech_mesh_interference_both" > /dev/null
/usr/bin/python3 - "$out" <<'PY'
import csv, json, os, sys
out = sys.argv[1]
def load(name):
    rows = list(csv.DictReader(open(os.path.join(out, name, "slices.csv"))))
    summary = json.load(open(os.path.join(out, name, "summary.json")))
    return rows, summary
runs = {k: load(k) for k in ["3rrs_iztech_limits", "3rrs_iztech_mesh_limits", "3rrs_iztech_interference",
                             "3rrs_iztech_mesh_interference", "3rrs_iztech_mesh_interference_both"]}
first = runs["3rrs_iztech_limits"][1]
print("resolution: z step %g m, angle step %g deg, %d slices, %d threads" % (
    first["resolution"]["z_step_m"], first["resolution"]["angle_step_deg"], first["slices"], first["timings"]["threads"]))
print()
print("| run | wall time (s) | pose evaluations | largest cylinder (deg x m) |")
print("|---|---|---|---|")
for k, (rows, s) in runs.items():
    c = s["cylinders"]["largest_volume"]
    cross = s["collision"].get("cross_check") if s["collision"] else None
    extra = "" if not cross else " (cross-check: %d pair checks, %d disagreements)" % (cross["pair_checks"], cross["disagreements"])
    step = " (z step %g m)" % s["resolution"]["z_step_m"] if s["resolution"]["z_step_m"] != first["resolution"]["z_step_m"] else ""
    print("| %s%s%s | %.2f | %d | %.2f x %.4f |" % (k, step, extra, s["timings"]["wall_s"], s["timings"]["pose_evaluations"],
                                              c["radius_deg"], c["height_m"]))
print()
print("| z_m | r_s3 box, limits | r_s3 mesh, limits | r_s3 box, interference only | r_s3 mesh, interference only | limit (box / mesh, interference only) |")
print("|---|---|---|---|---|---|")
box_l, mesh_l = runs["3rrs_iztech_limits"][0], runs["3rrs_iztech_mesh_limits"][0]
box_i, mesh_i = runs["3rrs_iztech_interference"][0], runs["3rrs_iztech_mesh_interference"][0]
for i in range(0, len(box_l)):
    z = float(box_l[i]["z_m"])
    if abs(round(z / 0.05) * 0.05 - z) > 1e-9:
        continue
    print("| %.2f | %s | %s | %s | %s | %s / %s |" % (z, box_l[i]["r_s3_deg"], mesh_l[i]["r_s3_deg"], box_i[i]["r_s3_deg"],
          mesh_i[i]["r_s3_deg"], (box_i[i]["s3_limit"] + " " + box_i[i]["s3_element"]).strip(),
          (mesh_i[i]["s3_limit"] + " " + mesh_i[i]["s3_element"]).strip()))
diff_l = [float(m["r_s3_deg"]) - float(b["r_s3_deg"]) for b, m in zip(box_l, mesh_l)]
diff_i = [float(m["r_s3_deg"]) - float(b["r_s3_deg"]) for b, m in zip(box_i, mesh_i)]
print()
print("mesh - box r_s3 over all %d slices: with limits min %.6f, max %.6f deg; interference only min %.6f, max %.6f, mean %.4f deg; slices where meshes gain > 0.125 deg: %d" % (
    len(diff_l), min(diff_l), max(diff_l), min(diff_i), max(diff_i), sum(diff_i) / len(diff_i), sum(d > 0.125 for d in diff_i)))
PY
