#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of meshes on the command line: the mesh robot runs with every collision method and
# they agree, swz pack gives the paper's packing efficiencies, and bad meshes are refused in one line.
# Usage: mesh_cli_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
py=/usr/bin/python3
robot=robots/3rrs_iztech_mesh.urdf

# --- swz pack --------------------------------------------------------------------------------------------
"$swz" pack "$robot" --json "$tmp/pack.json" > "$tmp/pack.txt" 2> "$tmp/pack_err.txt" || fail "pack exit code"
grep -q "^leg1_passive_link .*passive_link_i_section.stl .* 0\.541 .* 0\.311  knee to ball$" "$tmp/pack.txt" \
  && pass || fail "pack table: passive link 0.541 / 0.311: $(grep passive "$tmp/pack.txt" | head -1)"
$py -c "
import json, sys
d = json.load(open(sys.argv[1]))
rows = [m for m in d['meshes'] if m['link'].endswith('_passive_link')]
assert len(rows) == 3, rows
for m in rows:
    assert round(m['cuboid_efficiency'], 3) == 0.541 and round(m['cylinder_efficiency'], 3) == 0.311, m
    assert abs(m['volume_m3'] / m['cuboid_volume_m3'] - m['cuboid_efficiency']) < 1e-12
" "$tmp/pack.json" && pass || fail "pack JSON"
"$swz" pack robots/3rrs_iztech.urdf > /dev/null 2> "$tmp/err.txt"; code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && grep -q "no <collision> element is a mesh" "$tmp/err.txt" \
  && pass || fail "pack of the box robot: exit $code, $(cat "$tmp/err.txt")"

# --- runs with each collision method agree -------------------------------------------------------------
# The tables alone (--no-cylinders): the cylinders' proof with the triangle test would take most of the time.
slices=(--z-min 0.1 --z-max 0.3 --z-step 100mm --angle-step 1 --ignore-joint-limits --threads 2 --no-cylinders)
for method in fcl triangle both; do
  "$swz" run "$robot" "${slices[@]}" --collision "$method" --out "$tmp/run_$method" > /dev/null 2>&1 \
    || fail "mesh run --collision $method"
done
for method in triangle both; do
  cmp -s "$tmp/run_fcl/slices.csv" "$tmp/run_$method/slices.csv" && pass || fail "fcl and $method tables differ"
done
$py -c "
import json, sys
d = json.load(open(sys.argv[1]))
c = d['collision']['cross_check']
assert c['pair_checks'] > 1000 and c['disagreements'] == 0, c
assert d['s3_constraints'] == 'interference'
y = d['cylinders']
assert y['computed'] is False and all(y[k] is None for k in ('largest_volume', 'for_height', 'for_radius')), y
" "$tmp/run_both/summary.json" && pass || fail "cross-check on the mesh robot: $(grep -A5 cross_check "$tmp/run_both/summary.json")"
# Interference bounds r_s3 here, and the meshes give at least the boxes' r_s3 (within one angular step).
"$swz" run robots/3rrs_iztech.urdf "${slices[@]}" --out "$tmp/run_box" > /dev/null 2>&1 || fail "box run"
$py -c "
import csv, sys
box = list(csv.DictReader(open(sys.argv[1]))); mesh = list(csv.DictReader(open(sys.argv[2])))
assert len(box) == len(mesh) == 3
assert any(b['s3_limit'] == 'interference' for b in box)
for b, m in zip(box, mesh):
    assert float(m['r_s3_deg']) >= float(b['r_s3_deg']) - 1.0, (b['z_m'], b['r_s3_deg'], m['r_s3_deg'])
assert any(float(m['r_s3_deg']) > float(b['r_s3_deg']) + 1.0 for b, m in zip(box, mesh))
" "$tmp/run_box/slices.csv" "$tmp/run_fcl/slices.csv" && pass || fail "mesh r_s3 >= box r_s3"

# --- the scene at a pose, with meshes ----------------------------------------------------------------------
"$swz" pose "$robot" --z 0.9 --alpha 10 --scene "$tmp/pose.glb" > /dev/null 2>&1 && [ -s "$tmp/pose.glb" ] \
  && pass || fail "pose --scene with meshes"

# --- package:// as ROS resolves it (issue 36): a ROS layout pkg/urdf + pkg/meshes + pkg/package.xml, the
# URDF named from above its folder and from inside it; a package elsewhere through ROS_PACKAGE_PATH.
mkdir -p "$tmp/ros/pkg/urdf" "$tmp/ros/pkg/meshes" "$tmp/ros/other/urdf"
cp meshes/*.stl "$tmp/ros/pkg/meshes/"
cp "$robot" robots/3rrs_iztech_mesh.srdf "$tmp/ros/pkg/urdf/"
printf '<?xml version="1.0"?>\n<package format="3">\n  <name>swz</name>\n</package>\n' > "$tmp/ros/pkg/package.xml"
(cd "$tmp/ros/pkg" && "$swz" pose urdf/3rrs_iztech_mesh.urdf --z 0.9 > "$tmp/ros_above.json") \
  && (cd "$tmp/ros/pkg/urdf" && "$swz" pose 3rrs_iztech_mesh.urdf --z 0.9 > "$tmp/ros_inside.json") \
  && grep -q '"reachable": true' "$tmp/ros_above.json" && grep -q '"reachable": true' "$tmp/ros_inside.json" \
  && pass || fail "package:// from urdf/x.urdf and from inside urdf/"
cp "$robot" robots/3rrs_iztech_mesh.srdf "$tmp/ros/other/urdf/"
(cd "$tmp/ros/other/urdf" && "$swz" pose 3rrs_iztech_mesh.urdf --z 0.9 > /dev/null 2> "$tmp/ros_err.txt")
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/ros_err.txt")" -eq 1 ] \
  && grep -q "mesh 'package://swz/meshes/base_plate.stl': package 'swz' not found" "$tmp/ros_err.txt" \
  && pass || fail "package:// not found: exit $code, $(cat "$tmp/ros_err.txt")"
(cd "$tmp/ros/other/urdf" && ROS_PACKAGE_PATH="$tmp/ros" "$swz" pose 3rrs_iztech_mesh.urdf --z 0.9 > "$tmp/ros_path.json") \
  && grep -q '"reachable": true' "$tmp/ros_path.json" && pass || fail "package:// through ROS_PACKAGE_PATH"

# --- bad meshes: exit 2, one line naming the file, nothing written ------------------------------------------
mkdir -p "$tmp/robot/robots" "$tmp/robot/meshes"
cp meshes/*.stl "$tmp/robot/meshes/"
printf '<package format="3"><name>swz</name></package>\n' > "$tmp/robot/package.xml"
cp robots/3rrs_iztech_mesh.srdf "$tmp/robot/robots/r.srdf"  # the mesh robot's: r.urdf is it, a mesh changed
bad_mesh() {
  local what="$1" pattern="$2"
  local dir="$tmp/bad_$passes$failures"
  "$swz" run "$tmp/robot/robots/r.urdf" --z-min 0.5 --z-max 0.5 --out "$dir" > /dev/null 2> "$tmp/err.txt"
  local code=$?
  [ "$code" -eq 2 ] || { fail "$what: exit code $code, expected 2 ($(cat "$tmp/err.txt"))"; return; }
  [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] || { fail "$what: expected one line, got: $(cat "$tmp/err.txt")"; return; }
  grep -q -- "$pattern" "$tmp/err.txt" || { fail "$what: message lacks '$pattern': $(cat "$tmp/err.txt")"; return; }
  [ ! -e "$dir" ] || { fail "$what: output folder was created"; return; }
  pass
}
sed 's|passive_link_i_section.stl|nope.stl|' "$robot" > "$tmp/robot/robots/r.urdf"
bad_mesh "missing mesh" "mesh file '.*/meshes/nope.stl' (from 'package://swz/meshes/nope.stl') does not exist"
sed 's|passive_link_i_section.stl|empty.stl|' "$robot" > "$tmp/robot/robots/r.urdf"
printf 'solid e\nendsolid e\n' > "$tmp/robot/meshes/empty.stl"
bad_mesh "empty mesh" "meshes/empty.stl: "
sed 's|passive_link_i_section.stl|junk.stl|' "$robot" > "$tmp/robot/robots/r.urdf"
head -c 300 /dev/urandom > "$tmp/robot/meshes/junk.stl"
bad_mesh "unreadable mesh" "meshes/junk.stl: "
# An open mesh: the I-section without its last facet.
$py - "$tmp/robot/meshes/passive_link_i_section.stl" "$tmp/robot/meshes/open.stl" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
end = max(i for i, l in enumerate(lines) if l.strip() == "endfacet")
start = max(i for i in range(end) if lines[i].strip().startswith("facet"))
open(sys.argv[2], "w").write("\n".join(lines[:start] + lines[end + 1:]) + "\n")
PY
sed 's|passive_link_i_section.stl|open.stl|' "$robot" > "$tmp/robot/robots/r.urdf"
bad_mesh "open mesh" "meshes/open.stl: mesh is not closed (edge"
sed 's|passive_link_i_section.stl|open.stl|' "$robot" > "$tmp/robot/robots/r.urdf"
"$swz" pack "$tmp/robot/robots/r.urdf" > /dev/null 2> "$tmp/err.txt"; code=$?
[ "$code" -eq 2 ] && grep -q "open.stl: mesh is not closed" "$tmp/err.txt" && pass || fail "pack of an open mesh: $code"

# --- the mesh reader in a child process (what the CLI asks for; the library's default reads in-process) --
# Only the child's path has a deadline, so these two show that every command below forks the reader:
# SWZ_MESH_READ_TIMEOUT_S is read (and a bad value refused), and a deadline too short for any read
# kills the child, which is one error line (a hang of assimp ends the same way).
for command in "pose $robot --z 0.9" "pack $robot"; do
  read -r -a words <<< "$command"
  SWZ_MESH_READ_TIMEOUT_S=soon "$swz" "${words[@]}" > /dev/null 2> "$tmp/err.txt"; code=$?
  [ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] \
    && grep -q 'SWZ_MESH_READ_TIMEOUT_S="soon" is not a positive number of seconds' "$tmp/err.txt" \
    && pass || fail "swz ${words[0]} with SWZ_MESH_READ_TIMEOUT_S=soon: exit $code, $(cat "$tmp/err.txt")"
  SWZ_MESH_READ_TIMEOUT_S=1e-9 "$swz" "${words[@]}" > /dev/null 2> "$tmp/err.txt"; code=$?
  [ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] \
    && grep -q 'cannot read mesh (the mesh reader did not finish in 1e-09 s' "$tmp/err.txt" \
    && pass || fail "swz ${words[0]} with a 1 ns mesh deadline: exit $code, $(cat "$tmp/err.txt")"
done

report mesh_cli
