#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# tools/plot_swz.py turns a run's table into a PNG and an SVG, and refuses a folder without a table.
# Usage: plot_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
"$swz" run --z-min 0.3 --z-max 1.2 --z-step 0.05 --angle-step 1 --cylinder-height 0.2 --out "$tmp/r" > /dev/null \
  || { fail "run exit code"; report plot; exit 1; }
tools/plot_swz.py "$tmp/r" > /dev/null && pass || fail "plot exit code"
head -c 8 "$tmp/r/swz_fig5.png" | od -An -c | grep -q "P   N   G" && pass || fail "swz_fig5.png is not a PNG"
grep -q "<svg" "$tmp/r/swz_fig5.svg" && pass || fail "swz_fig5.svg is not an SVG"
tools/plot_swz.py "$tmp/r" --limiting-poses --swz "$swz" > "$tmp/limits.txt" && pass || fail "limiting poses exit code"
for level in s1 s2 s3; do
  head -c 8 "$tmp/r/limiting_$level.png" | od -An -c | grep -q "P   N   G" && pass || fail "no limiting_$level.png"
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['reachable'], d" \
    "$tmp/r/limiting_$level.json" && pass || fail "limiting_$level pose not reachable"
done
# swz boundary: the region per direction, and its polar plots beside Fig. 5. The per-slice S3 disk (the
# polygon's inradius) is the run's r_s3 within the tolerance plus the polygon's 5 deg sectors' sag.
"$swz" boundary --z-min 0.6 --z-max 1.2 --z-step 0.3 --directions 72 --angle-step 1 --out "$tmp/r" > "$tmp/boundary.txt" \
  && pass || fail "boundary exit code: $(cat "$tmp/boundary.txt")"
/usr/bin/python3 - "$tmp/r" <<'PY' && pass || fail "boundary.csv / boundary_slices.csv content"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/boundary.csv")))
assert len(rows) == 3 * 72, len(rows)
assert set(rows[0]) >= {"z_m", "direction_deg", "r_s1_deg", "r_s2_deg", "r_s3_deg", "r_s3_upper_deg", "s3_limit", "s3_element"}
for r in rows:
    assert float(r["r_s3_deg"]) <= float(r["r_s2_deg"]) <= float(r["r_s1_deg"]), r
    assert float(r["r_s3_deg"]) <= float(r["r_s3_upper_deg"]), r
    assert 0 < float(r["r_s3_convex_deg"]) <= float(r["r_s3_deg"]) + 1e-6, r  # the convex polygon lies inside
per = {round(float(r["z_m"]), 6): r for r in csv.DictReader(open(sys.argv[1] + "/boundary_slices.csv"))}
table = {round(float(r["z_m"]), 6): r for r in csv.DictReader(open(sys.argv[1] + "/slices.csv"))}
for z in (0.6, 0.9, 1.2):
    disk, r3 = float(per[z]["s3_disk_deg"]), float(table[z]["r_s3_deg"])
    assert r3 * math.cos(math.pi / 72) - 0.02 <= disk <= float(table[z]["r_s3_upper_deg"]), (z, disk, r3)
    assert float(per[z]["s3_area_over_disk"]) > 1.1, per[z]
    assert 1.1 < float(per[z]["s3_hull_area_over_disk"]) <= float(per[z]["s3_area_over_disk"]) + 1e-4, per[z]
    assert float(per[z]["s3_ellipse_a_deg"]) >= float(per[z]["s3_ellipse_b_deg"]) >= disk - 1e-4, per[z]
    assert float(per[z]["s3_offcentre_radius_deg"]) >= disk - 1e-4, per[z]
PY
tools/plot_swz.py "$tmp/r" --polar 0.6,0.9,1.2 > "$tmp/polar.txt" && pass || fail "plot --polar exit code"
head -c 8 "$tmp/r/swz_boundary.png" | od -An -c | grep -q "P   N   G" && pass || fail "swz_boundary.png is not a PNG"
tools/plot_boundary.py "$tmp/r" --z 0.9 --out "$tmp/one.png" > /dev/null && [ -s "$tmp/one.svg" ] && pass \
  || fail "plot_boundary.py --z 0.9"
"$swz" boundary --directions 2 --out "$tmp/b2" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: --directions: must be in 3..8192, got 2$" "$tmp/err.txt" && [ ! -e "$tmp/b2" ] \
  && pass || fail "boundary --directions 2: exit $code: $(cat "$tmp/err.txt")"
mkdir "$tmp/empty"
tools/plot_swz.py "$tmp/empty" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && pass \
  || fail "missing table: exit $code, expected 2 and one line: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/empty/swz_fig5.png" ] && pass || fail "wrote a plot without a table"
report plot
