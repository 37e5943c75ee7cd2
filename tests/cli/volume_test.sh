#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The SWZ in 3-D (issue 18): swz boundary's convex solids, proven between the slices, in
# boundary_summary.json; its closed volume mesh (swz_volume.ply / .glb: closed, outward, enclosing the
# slices' integral); swz path naming the solids that admit a segment; tools/plot_volume.py's picture.
# Usage: tests/cli/volume_test.sh PATH/TO/swz   (from the repository root)
source "$(dirname "$0")/cli_common.sh"
out="$tmp/r"
"$swz" run --z-min 0.6 --z-max 1.1 --z-step 10mm --angle-step 1 --out "$out" > /dev/null \
  || { fail "run exit code"; report volume; exit 1; }
"$swz" boundary --z-min 0.6 --z-max 1.1 --z-step 0.1 --directions 120 --out "$out" > "$tmp/boundary.txt" \
  && pass || fail "boundary exit code: $(cat "$tmp/boundary.txt")"
grep -q "convex solids inside the SWZ, proven for every z of their range" "$tmp/boundary.txt" \
  && grep -q "^    convex_prism " "$tmp/boundary.txt" && grep -q "closed mesh: $out/swz_volume.glb" "$tmp/boundary.txt" \
  && pass || fail "terminal: no solids or mesh lines: $(cat "$tmp/boundary.txt")"
/usr/bin/python3 - "$out" <<'PY' && pass || fail "boundary_summary.json / swz_volume.ply content"
import collections, csv, json, math, sys
folder = sys.argv[1]
s = json.load(open(folder + "/boundary_summary.json"))
kinds = [x["kind"] for x in s["solids"]]
assert kinds == ["centred_cylinder", "tilted_cylinder", "elliptic_cylinder", "convex_prism"], kinds
solid = {x["kind"]: x for x in s["solids"]}
centred = solid["centred_cylinder"]
for x in s["solids"]:
    assert 0.9 < x["proven_scale"] <= 1, x["proven_scale"]
    assert x["volume_deg2_m"] <= x["fitted"]["volume_deg2_m"] * (1 + 1e-12), x["kind"]
    assert abs(x["volume_deg2_m"] - x["area_deg2"] * x["height_m"]) < 1e-9 * x["volume_deg2_m"], x["kind"]
    assert abs(x["volume_over_centred_cylinder"] - x["volume_deg2_m"] / centred["volume_deg2_m"]) < 1e-12
    assert x["pose_evaluations"] > 0
assert solid["convex_prism"]["volume_over_centred_cylinder"] > 1.1, solid["convex_prism"]
assert s["best_solid"] == "convex_prism", s["best_solid"]
# The centred cylinder is the run's largest-volume cylinder on these slices: its radius is the smallest
# slice disk of its range (the boundary's disk is the table's r_s3, within the 120-gon's sag).
table = {round(float(r["z_m"]), 6): float(r["r_s3_deg"]) for r in csv.DictReader(open(folder + "/slices.csv"))}
smallest = min(table[round(z, 6)] for z in (0.6, 0.7, 0.8, 0.9, 1.0, 1.1)
               if centred["z_min_m"] - 1e-9 <= z <= centred["z_max_m"] + 1e-9)
assert smallest * math.cos(math.pi / 120) - 0.02 <= centred["radius_deg"] <= smallest + 0.01, (centred, smallest)
# The PLY: closed (every edge used once each way), outward, and its volume that of the summary, which is
# the slices' integral with radii linear in z.
lines = open(folder + "/swz_volume.ply").read().split("\n")
nv = int([l for l in lines if l.startswith("element vertex")][0].split()[2])
nf = int([l for l in lines if l.startswith("element face")][0].split()[2])
body = lines.index("end_header") + 1
v = [tuple(map(float, l.split()[:3])) for l in lines[body:body + nv]]
f = [tuple(map(int, l.split()[1:4])) for l in lines[body + nv:body + nv + nf]]
edges = collections.Counter((t[i], t[(i + 1) % 3]) for t in f for i in range(3))
assert all(c == 1 and edges[(b, a)] == 1 for (a, b), c in edges.items()), "not closed"
def det(a, b, c):
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])
volume = sum(det(v[a], v[b], v[c]) for a, b, c in f) / 6 * (180 / math.pi) ** 2
region = s["region"]
assert volume > 0
assert abs(volume - region["mesh_volume_deg2_m"]) < 1e-5 * volume, (volume, region)  # float vertices
assert abs(region["mesh_volume_deg2_m"] - region["slices_integral_deg2_m"]) < 1e-4 * volume, region
# Y-up: the second coordinate is the heave.
assert abs(min(p[1] for p in v) - 0.6) < 1e-6 and abs(max(p[1] for p in v) - 1.1) < 1e-6
PY
head -c 4 "$out/swz_volume.glb" | grep -q "glTF" && pass || fail "swz_volume.glb is not a binary glTF"
# swz path: a segment inside the prism but outside the table's disks is admitted by the prism only; one
# near the axis by every solid; one outside the SWZ by none.
read -r far_alpha far_beta < <(/usr/bin/python3 -c "
import json, math
p = [x for x in json.load(open('$out/boundary_summary.json'))['solids'] if x['kind'] == 'convex_prism'][0]
r = p['vertex_radius_deg']; k = max(range(len(r)), key=lambda i: r[i]); w = 2 * math.pi * k / len(r)
print(f'{0.97 * r[k] * math.cos(w):.4f} {0.97 * r[k] * math.sin(w):.4f}')")
"$swz" path --results "$out" --from 0,0,0.62 --to="$far_alpha,$far_beta,0.62" > "$tmp/far.json" \
  && pass || fail "path exit code: $(cat "$tmp/far.json")"
/usr/bin/python3 - "$tmp/far.json" <<'PY' && pass || fail "path: the far segment's verdicts"
import json, sys
j = json.load(open(sys.argv[1]))
seg = j["segments"][0]
assert seg["admitted_by"] == ["convex_prism"], seg["admitted_by"]
assert not seg["inside_swz_table"] and seg["verified_safe"] and seg["proof"] == "proven_safe", seg
assert j["admitted_by_a_solid"] and j["solids"].endswith("boundary_summary.json"), j
PY
"$swz" path --results "$out" --from 1,1,0.7 --to=-2,3,1.0 > "$tmp/near.json" && /usr/bin/python3 -c "
import json, sys
seg = json.load(open(sys.argv[1]))['segments'][0]
assert seg['admitted_by'] == ['centred_cylinder', 'tilted_cylinder', 'elliptic_cylinder', 'convex_prism'], seg
" "$tmp/near.json" && pass || fail "path: a segment near the axis is admitted by every solid"
"$swz" path --results "$out" --from 0,0,0.7 --to 40,0,0.7 > "$tmp/out.json"; [ $? -eq 4 ] && /usr/bin/python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert j['segments'][0]['admitted_by'] == [] and not j['admitted_by_a_solid'], j
" "$tmp/out.json" && pass || fail "path: a segment leaving the SWZ is admitted by none"
# Solids of another robot or a broken file: a one-line error naming the file.
sed 's/"robot": "3rrs_iztech"/"robot": "other"/' "$out/boundary_summary.json" > "$tmp/other.json"
"$swz" path --results "$out" --solids "$tmp/other.json" --from 0,0,0.7 --to 1,0,0.7 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $tmp/other.json: its solids are of robot 'other', not '3rrs_iztech'$" "$tmp/err.txt" \
  && pass || fail "path --solids of another robot: exit $code: $(cat "$tmp/err.txt")"
# Solids proven without joint limits do not prove S3.
sed 's/"joint_limits": true/"joint_limits": false/' "$out/boundary_summary.json" > "$tmp/nolimits.json"
"$swz" path --results "$out" --solids "$tmp/nolimits.json" --from 0,0,0.7 --to 1,0,0.7 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $tmp/nolimits.json: its solids were proven without joint limits" "$tmp/err.txt" \
  && pass || fail "path --solids without joint limits: exit $code: $(cat "$tmp/err.txt")"
# The same robot, edited (a comment added): the run's table no longer applies (docs/summary_json.md), nor
# do its solids (against a run of the edited robot).
cp robots/3rrs_iztech.urdf robots/3rrs_iztech.srdf "$tmp/"
echo "<!-- edited -->" >> "$tmp/3rrs_iztech.urdf"
"$swz" path "$tmp/3rrs_iztech.urdf" --results "$out" --from 0,0,0.7 --to 1,0,0.7 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $out/summary.json: the run is not of $tmp/3rrs_iztech.urdf in branch out: its robot's URDF differs (another robot, or an edited one)$" "$tmp/err.txt" \
  && pass || fail "path with an edited robot, the run's table: exit $code: $(cat "$tmp/err.txt")"
"$swz" run "$tmp/3rrs_iztech.urdf" --z-min 0.6 --z-max 1.1 --z-step 10mm --angle-step 1 --out "$tmp/edited" > /dev/null \
  && "$swz" path "$tmp/3rrs_iztech.urdf" --results "$tmp/edited" --solids "$out/boundary_summary.json" \
       --from 0,0,0.7 --to 1,0,0.7 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $out/boundary_summary.json: its solids are of another version of $tmp/3rrs_iztech.urdf, its SRDF or its collision meshes (their contents differ): run swz boundary again$" "$tmp/err.txt" \
  && pass || fail "path with an edited robot, the solids: exit $code: $(cat "$tmp/err.txt")"
/usr/bin/python3 -c "
import json, sys
j = json.load(open(sys.argv[1])); j['solids'][3]['vertex_radius_deg'][5] = 'x'; json.dump(j, open(sys.argv[2], 'w'))
" "$out/boundary_summary.json" "$tmp/bad.json"
"$swz" path --results "$out" --solids "$tmp/bad.json" --from 0,0,0.7 --to 1,0,0.7 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $tmp/bad.json: solids\[3\]: 'vertex_radius_deg' must hold finite radii >= 0$" "$tmp/err.txt" \
  && pass || fail "path --solids with a bad radius: exit $code: $(cat "$tmp/err.txt")"
# The picture.
tools/plot_volume.py "$out" > /dev/null && head -c 8 "$out/swz_volume.png" | od -An -c | grep -q "P   N   G" \
  && grep -q "<svg" "$out/swz_volume.svg" && pass || fail "plot_volume.py"
tools/plot_volume.py "$tmp/nothing" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && pass || fail "plot_volume.py on no folder: exit $code"
report volume
