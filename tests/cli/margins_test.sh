# SPDX-License-Identifier: BSD-3-Clause
# swz margins (the price of safety, issue 32) end to end at a coarse resolution: the table's columns carry
# their units, each margin's row at 0 is swz run's cylinders, a larger margin never gives a larger cylinder
# (up to the certified bracket, 0.01 deg: each row's radii are proven to within it of the true ones), and
# tools/plot_margins.py draws the table.
source "$(dirname "$0")/cli_common.sh"

coarse=(--z-min 0.4 --z-max 1.3 --z-step 20mm --angle-step 0.5 --cylinder-height 0.4m)   # 46 slices
[ "$checked_build" = 1 ] && coarse=(--z-min 0.4 --z-max 1.3 --z-step 50mm --angle-step 0.5 --cylinder-height 0.4m)   # 19
out="$tmp/margins"
"$swz" margins "${coarse[@]}" --clearance 0:20mm:3 --joint-margin 0:4deg:3 --pose-margin-angle 0:2deg:3 \
  --singularity-margin 0:0.2:3 --pose-margin-length 10mm --out "$out" --quiet && [ -f "$out/margins.csv" ] && [ -f "$out/margins_summary.json" ] \
  && pass || fail "swz margins exit code or outputs"
head -1 "$out/margins.csv" | grep -q "^varied,clearance_m,joint_margin_deg,pose_margin_deg,singularity_margin,pose_margin_m,largest_volume_radius_deg,largest_volume_height_m,largest_volume_z_min_m,largest_volume_z_max_m,largest_volume_volume_deg2_m,for_height_radius_deg" \
  && pass || fail "margins.csv header: $(head -1 "$out/margins.csv")"
[ "$(wc -l < "$out/margins.csv")" -eq 13 ] && pass || fail "3 values of 4 margins: 12 rows"

# Monotone: per margin, by increasing value, neither cylinder grows (radius within the bracket; volume
# within the bracket's share of it).
python3 - "$out/margins.csv" <<'PY' && pass || fail "a larger margin gave a larger cylinder"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
tol = 0.01
for kind, column in (("clearance", "clearance_m"), ("joint_margin", "joint_margin_deg"),
                     ("pose_margin", "pose_margin_deg"), ("singularity_margin", "singularity_margin")):
    rs = sorted((r for r in rows if r["varied"] == kind), key=lambda r: float(r[column]))
    assert len(rs) == 3 and float(rs[0][column]) == 0, rs
    for a, b in zip(rs, rs[1:]):
        for which in ("largest_volume", "for_height"):
            ra, rb = float(a[which + "_radius_deg"]), float(b[which + "_radius_deg"])
            assert rb <= ra + tol, (kind, which, a, b)
        va, vb = float(a["largest_volume_volume_deg2_m"]), float(b["largest_volume_volume_deg2_m"])
        ra = float(a["largest_volume_radius_deg"])
        assert vb <= va * (1 + 2 * tol / ra) + 1e-9, (kind, a, b)
# The margins bind on this robot: the joint, pose and singularity margins cost radius.
for kind in ("joint_margin", "pose_margin", "singularity_margin"):
    rs = [r for r in rows if r["varied"] == kind]
    assert float(rs[-1]["largest_volume_radius_deg"]) < float(rs[0]["largest_volume_radius_deg"]) - 0.5, rs
PY

# Each margin's row at 0 is swz run's cylinders (same resolution, --cylinder-height).
"$swz" run "${coarse[@]}" --out "$tmp/run" > /dev/null
python3 - "$out/margins.csv" "$tmp/run/summary.json" <<'PY' && pass || fail "the rows at 0 are not swz run's cylinders"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
c = json.load(open(sys.argv[2]))["cylinders"]
zero = [r for r in rows if float(r["clearance_m"]) == float(r["joint_margin_deg"]) == float(r["pose_margin_deg"]) ==
        float(r["singularity_margin"]) == 0]
assert len(zero) == 4, zero
# The pose margin's row at 0 deg keeps its 10 mm of heave: eroded (interval proofs), not the bare run's.
held = [r for r in zero if r["varied"] == "pose_margin"][0]
assert float(held["pose_margin_m"]) == 0.01, held
assert float(held["largest_volume_radius_deg"]) <= c["largest_volume"]["radius_deg"] + 1e-6, held
assert float(held["largest_volume_volume_deg2_m"]) < c["largest_volume"]["volume_deg2_m"] - 1, held
zero = [r for r in zero if r["varied"] != "pose_margin"]
for r in zero:
    for which in ("largest_volume", "for_height"):
        y = c[which]
        # The CSV rounds the proven radius down to 1e-6 deg, the summary to 12 digits.
        assert 0 <= y["radius_deg"] - float(r[which + "_radius_deg"]) < 1e-6, (which, y, r)
        assert abs(y["z_min_m"] - float(r[which + "_z_min_m"])) < 1e-9, (which, y, r)
        assert abs(y["z_max_m"] - float(r[which + "_z_max_m"])) < 1e-9, (which, y, r)
PY
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); m=d['margins']; \
assert sorted(m) == ['clearance', 'joint_margin', 'pose_margin', 'singularity_margin'] and len(m['joint_margin']) == 3, m; \
assert d['pose_margin_m'] == 0.01 and d['cylinder_height_m'] == 0.4, d" "$out/margins_summary.json" \
  && pass || fail "margins_summary.json"

# The plot: one panel per margin, radius and volume against it.
# Debian's python3 with matplotlib (tools/install-deps.sh), as tests/cli/plot_test.sh.
/usr/bin/python3 tools/plot_margins.py "$out" > /dev/null && [ -s "$out/margins.png" ] && [ -s "$out/margins.svg" ] \
  && pass || fail "tools/plot_margins.py"
/usr/bin/python3 tools/plot_margins.py "$tmp/nowhere" > /dev/null 2> "$tmp/err.txt"
[ $? -ne 0 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && grep -q "run swz margins first" "$tmp/err.txt" && pass \
  || fail "tools/plot_margins.py on a folder without margins.csv: $(cat "$tmp/err.txt")"

# The margins in a sweep spec: the design's curve is swz run's with the same flags on the design's URDF,
# and swz design --sweep prints those flags; a bad margin is one line naming its key (bad_input_test.sh).
root=$(pwd)
robot_rel=$(python3 -c "import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))" "$root/robots/3rrs_iztech.urdf" "$tmp")
cat > "$tmp/spec.json" <<EOF
{"robot": "$robot_rel", "parameters": {"a_m": {"value": 0.55}},
 "resolution": {"z_min_m": 0.6, "z_max_m": 1.0, "z_step_m": 0.05, "angle_step_deg": 1},
 "margins": {"clearance": "5mm", "joint_margin": "2deg", "pose_margin": "0.5deg,50mm"}}
EOF
"$swz" sweep "$tmp/spec.json" --out "$tmp/sweep" > /dev/null 2>&1 \
  && "$swz" design --sweep "$tmp/sweep" --id 0 --out "$tmp/d0.urdf" > "$tmp/design.txt" \
  && grep -q "the sweep's margins, to give swz run: --clearance 5mm --joint-margin 2deg --pose-margin 0.5deg,50mm" "$tmp/design.txt" \
  && pass || fail "sweep with margins and swz design --sweep: $(cat "$tmp/design.txt")"
# At the sweep's own settings (the design studies' bracket, cap and blocks: its summary's swz_run_flags).
read -r -a sweep_flags < <(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['resolution']['swz_run_flags'])" \
  "$tmp/sweep/summary.json")
"$swz" run "$tmp/d0.urdf" "${sweep_flags[@]}" --z-max 1.0 --clearance 5mm --joint-margin 2deg \
  --pose-margin 0.5deg,50mm --out "$tmp/d0_run" > /dev/null
python3 - "$tmp/sweep/curves.csv" "$tmp/d0_run/slices.csv" "$tmp/sweep/summary.json" "$tmp/sweep/designs.csv" \
  "$tmp/d0_run/summary.json" <<'PY' && pass || fail "the sweep's margins are not swz run's"
import csv, json, sys
curves = list(csv.DictReader(open(sys.argv[1])))
run = list(csv.DictReader(open(sys.argv[2])))
assert len(curves) == len(run) == 9, (len(curves), len(run))
for c, r in zip(curves, run):
    assert [c[k] for k in ("z_m", "r_s3_deg", "s3_limit")] == [r[k] for k in ("z_m", "r_s3_deg", "s3_limit")], (c, r)
m = json.load(open(sys.argv[3]))["margins"]
assert m == {"clearance_m": 0.005, "joint_margin_deg": 2, "singularity_margin": 0, "pose_margin_deg": 0.5,
             "pose_margin_m": 0.05}, m
row = next(csv.DictReader(open(sys.argv[4])))
y = json.load(open(sys.argv[5]))["cylinders"]["largest_volume"]
assert abs(float(row["cylinder_radius_deg"]) - y["radius_deg"]) < 1e-5, (row, y)
assert abs(float(row["cylinder_z_min_m"]) - y["z_min_m"]) < 1e-9, (row, y)
assert abs(float(row["cylinder_z_max_m"]) - y["z_max_m"]) < 1e-9, (row, y)
PY

report margins
