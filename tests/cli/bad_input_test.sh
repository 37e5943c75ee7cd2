#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Every input path of swz against bad input (issue 7): each case must exit 2 with exactly one line on
# standard error ("swz: error: ..."), write nothing (the working folder is unchanged, nothing on standard
# output), and finish within 60 s. The cases and what each gets are the table in docs/bad_input.md, which
# this script generates, so that the document cannot go stale:
#   bad_input_test.sh PATH/TO/swz               run the cases and compare with docs/bad_input.md
#   bad_input_test.sh PATH/TO/swz --write FILE  run the cases and write the document to FILE
# Run from the repository root.
set -u
swz="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
mode="${2:-}"
repo="$(pwd)"
source "$(dirname "$0")/test_lib.sh"
work="$tmp/work"
mkdir -p "$work/robots" "$work/in"
cp robots/3rrs_iztech.urdf robots/3rrs_iztech.srdf "$work/robots/"
cd "$work" || exit 1
urdf=robots/3rrs_iztech.urdf
# A good run for swz path and --resume cases (made before the snapshot, so it is part of the folder).
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.1 --angle-step 1 --out in/run > /dev/null 2>&1 || fail "setup run"
# ... and that run's summary beside a table that is not its own (its last row dropped by hand).
mkdir in/run_mixed && cp in/run/summary.json in/run_mixed/ && head -n -1 in/run/slices.csv > in/run_mixed/slices.csv
# Another robot for that run: the same one, edited (a comment), its SRDF beside it.
{ cat "$urdf"; echo "<!-- edited -->"; } > in/other_robot.urdf && cp robots/3rrs_iztech.srdf in/other_robot.srdf

# --- bad files ---------------------------------------------------------------------------------------
python3 - "$urdf" "$repo" <<'PY'
import re, sys
u = open(sys.argv[1]).read()
s = open(sys.argv[1].replace(".urdf", ".srdf")).read()
def w(name, text): open("in/" + name, "w").write(text)
def rep(text, old, new):  # the first `old` replaced; a shipped file that no longer has it stops the test
    assert old in text, "bad_input_test: the shipped robot no longer contains " + old
    return text.replace(old, new, 1)
w("empty.urdf", "")
w("not_xml.urdf", "hello, robot\n")
w("binary.urdf", "\x00\x01\xff\xfe<robot" * 10)
w("truncated.urdf", u[:4000])
w("not_robot.urdf", "<?xml version=\"1.0\"?>\n<foo/>\n")
w("one_link.urdf", "<robot name=\"r\"><link name=\"base_link\"/></robot>\n")
w("no_leg3_passive.urdf", re.sub(r'  <joint name="leg3_passive_joint".*?</joint>\n', "", u, flags=re.S))
w("zero_axis.urdf", u.replace('<axis xyz="0 -1 0"/>', '<axis xyz="0 0 0"/>', 1))
w("nan_origin.urdf", rep(u, '<origin xyz="0.55 0 0" rpy="0 -0.5884345237559726 0"/>',
                         '<origin xyz="nan 0 0" rpy="0 -0.5884345237559726 0"/>'))
w("limits_swapped.urdf", rep(u, 'lower="-1.2865662245537044" upper="1.3314276534377898"',
                             'lower="1.3314276534377898" upper="-1.2865662245537044"'))
w("unequal_legs.urdf", rep(u, '<origin xyz="0.7 0 0" rpy="0 -1.8324109305406746 0"/>',
                           '<origin xyz="0.8 0 0" rpy="0 -1.8324109305406746 0"/>'))
w("huge_sockets.urdf", rep(rep(rep(u, '<origin xyz="0.55 0 0" rpy="0 -0.8500491275017508 0"/>',
                                     '<origin xyz="0.55 0 20" rpy="0 -0.8500491275017508 0"/>'),
                                 '<origin xyz="-0.275 0.476313972081441 0" rpy="0 -0.8500491275017508 2.0943951023931953"/>',
                                 '<origin xyz="-0.275 0.476313972081441 20" rpy="0 -0.8500491275017508 2.0943951023931953"/>'),
                             '<origin xyz="-0.275 -0.476313972081441 0" rpy="0 -0.8500491275017508 4.1887902047863905"/>',
                             '<origin xyz="-0.275 -0.476313972081441 20" rpy="0 -0.8500491275017508 4.1887902047863905"/>'))
w("missing_mesh.urdf", u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                                 '<geometry><mesh filename="no_such_mesh.stl"/></geometry>\n    </collision>', 1))
w("zero_box.urdf", u.replace('<box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                             '<box size="0 0.08 0.08"/></geometry>\n    </collision>', 1))
w("malformed.srdf", s[:300])
w("without_srdf.urdf", u)  # a URDF copied without its SRDF
w("unknown_link.srdf", s.replace('link2="leg1_active_link"', 'link2="no_such_link"', 1))
w("tilt_nan.srdf", s.replace('value="0.6981317007977318"', 'value="nan"', 1))
w("tilt_big.srdf", s.replace('value="0.6981317007977318"', 'value="4"', 1))
w("tilt_not_ball.srdf", s.replace('joint_name="platform_socket1_joint"', 'joint_name="leg1_active_joint"', 1))
w("poses_empty.csv", "")
w("poses_header.csv", "a,b,z\n0,0,0.7\n1,1,0.8\n")
w("poses_two_values.csv", "alpha_deg,beta_deg,z_m\n0,0,0.7\n1,1\n")
w("poses_nan.csv", "alpha_deg,beta_deg,z_m\n0,0,0.7\nnan,1,0.8\n")
w("poses_inf.csv", "alpha_deg,beta_deg,z_m\n0,0,0.7\n1,1,inf\n")
w("poses_unit.csv", "alpha_deg,beta_deg,z_m\n0,0,0.7\n1furlong,1,0.8\n")
w("poses_one.csv", "alpha_deg,beta_deg,z_m\n0,0,0.7\n")
import os
def table(name, text):
    os.makedirs("in/" + name, exist_ok=True)
    open("in/" + name + "/slices.csv", "w").write(text)
table("results_empty", "")
table("results_no_radius", "z_m,r_s1_deg\n0.6,10\n0.7,12\n")
table("results_text", "z_m,r_s3_deg\n0.6,10\n0.7,wide\n")
table("results_nan", "z_m,r_s3_deg\n0.6,10\n0.7,nan\n")
table("results_decreasing", "z_m,r_s3_deg\n0.7,10\n0.6,12\n")
table("results_negative", "z_m,r_s3_deg\n0.6,10\n0.7,-1\n")
table("results_short_row", "z_m,centre_reachable,r_s3_deg\n0.6,1,10\n0.7,1\n")
os.makedirs("in/empty_dir", exist_ok=True)
# Input limits (src/io/input_limits.h): nesting that would make a recursive parser overflow its stack,
# too many elements, too many bytes.
def nested(open_tag, close_tag, n): return open_tag * n + close_tag * n
w("deep.urdf", '<robot name="r">' + nested("<a>", "</a>", 50000) + "</robot>\n")
w("deep65.urdf", u.replace("</link>", nested("<extra>", "</extra>", 63) + "</link>", 1))
w("wide.urdf", '<robot name="r">' + "<a/>" * 1000000 + "</robot>\n")
w("big.urdf", u.replace("</robot>", "<!--" + "x" * (33 << 20) + "--></robot>"))
w("deep.srdf", '<robot name="r">' + nested("<a>", "</a>", 50000) + "</robot>\n")
w("deep.dae", '<?xml version="1.0"?><COLLADA>' + nested("<node>", "</node>", 50000) + "</COLLADA>\n")
w("deep_mesh.urdf", u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                              '<geometry><mesh filename="deep.dae"/></geometry>\n    </collision>', 1))
w("deep_spec.json", '{"robot": "../robots/3rrs_iztech.urdf", "samples": 2, "parameters": '
                    + nested("[", "]", 100000) + "}\n")
w("overflow_spec.json", '{"robot": "../robots/3rrs_iztech.urdf", "samples": 1e400}\n')
# A mesh that assimp 5.2 does not survive (a fuzz finding): an accessor past its array, checked before
# assimp. (The PLY that makes assimp free() what it did not allocate is not a row here: what follows
# depends on the allocator, glibc aborts the reader's child, AddressSanitizer's may not notice;
# MeshFiles.UnreadableFilesNameThePath takes it in every build.)
tetra = ('<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">'
         '<library_geometries><geometry id="g"><mesh><source id="p">'
         '<float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array><technique_common>'
         '<accessor source="#pa" count="4" stride="6"><param name="X" type="float"/><param name="Y" type="float"/>'
         '<param name="Z" type="float"/></accessor></technique_common></source>'
         '<vertices id="v"><input semantic="POSITION" source="#p"/></vertices><triangles count="4">'
         '<input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles></mesh></geometry>'
         '</library_geometries><library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/>'
         '</node></visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>\n')
w("accessor.dae", tetra)
for name in ("accessor.dae",):
    w(name.split(".")[0] + "_mesh.urdf",
      u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                '<geometry><mesh filename="%s"/></geometry>\n    </collision>' % name, 1))
# A binary STL whose header and size say 3 million triangles (sparse: no disk used), as a collision mesh.
with open("in/huge.stl", "wb") as f:
    import struct
    f.write(bytes(80) + struct.pack("<I", 3000000))
    f.truncate(84 + 50 * 3000000)
w("huge_mesh.urdf", u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                              '<geometry><mesh filename="huge.stl"/></geometry>\n    </collision>', 1))
os.makedirs("in/deep_summary", exist_ok=True)
open("in/deep_summary/summary.json", "w").write('{"complete": false, "resume": ' + nested("[", "]", 100000) + "}\n")
PY
# Issue 37, loader: malformed elements urdfdom dropped or ignored (a smaller robot, a larger zone, exit 0
# before), text the XML parsers cannot read, meshes that are not files.
python3 - "$urdf" <<'PY' || fail "issue 37 loader cases: set-up"
import os, sys
u = open(sys.argv[1]).read()
s = open(sys.argv[1].replace(".urdf", ".srdf")).read()
def w(name, text, mode="w"): open("in/" + name, mode).write(text)
def rep(text, old, new):
    assert old in text, "bad_input_test: the shipped robot no longer contains " + old
    return text.replace(old, new, 1)
box = '<box size="0.16 0.15 0.16"/></geometry>\n    </collision>'
w("box_nan.urdf", rep(u, box, box.replace("0.15", "nan")))
w("box_two.urdf", rep(u, box, box.replace("0.16 0.15 0.16", "0.16 0.15")))
w("box_comma.urdf", rep(u, box, box.replace("0.15", "0,15")))
w("geometry_unknown.urdf", rep(u, box, '<cone radius="1"/></geometry>\n    </collision>'))
w("mesh_no_file.urdf", rep(u, box, '<mesh/></geometry>\n    </collision>'))
w("misspelt_collision.urdf", rep(rep(u, '<collision name="leg1_plate">', '<colision name="leg1_plate">'),
                                 '</collision>\n    <visual name="leg1_pedestal">',
                                 '</colision>\n    <visual name="leg1_pedestal">'))
w("misspelt_origin.urdf", rep(u, '<origin xyz="0.55 0 0" rpy="0 -0.5884345237559726 0"/>',
                              '<origin xzy="0.55 0 0" rpy="0 -0.5884345237559726 0"/>'))
w("two_geometries.urdf", rep(u, box, box.replace("</geometry>", "</geometry><geometry><box size=\"1 1 1\"/></geometry>")))
w("not_well_formed.urdf", rep(u, box, box.replace("</collision>", "</colision>")))
w("tilt_misspelt.srdf", rep(s, 'property_name="ball_max_tilt"', 'property_name="ball_max_tlit"'))
w("utf16.urdf", u.encode("utf-16"), "wb")
w("doctype_subset.urdf", rep(u, "<robot", '<!DOCTYPE robot [<!ENTITY m "0.55">]>\n<robot'))
w("nul.urdf", rep(u, 'name="base_link"', 'name="base\0link"'))
many = " ".join('x%d="1"' % k for k in range(80000))
w("attributes.urdf", rep(u, '<link name="base_link"', '<link ' + many + ' name="base_link"'))
w("attributes.srdf", rep(s, "<disable_collisions ", "<disable_collisions " + many + " "))
for name, target in (("mesh_dir.urdf", "mesh_folder"), ("mesh_dev.urdf", "/dev/zero"),
                     ("mesh_fifo.urdf", "mesh.fifo"), ("mesh_loop.urdf", "loop.stl")):
    w(name, rep(u, box, '<mesh filename="%s"/></geometry>\n    </collision>' % target))
os.makedirs("in/mesh_folder", exist_ok=True)
os.mkfifo("in/mesh.fifo")
os.symlink("loop.stl", "in/loop.stl")
w("nul_spec.json", '{"robot": "../robots/3rrs\\u0000iztech.urdf", "parameters": {"a_m": {"value": 0.5}}, "resolution": {"z_step_m": 0.02, "angle_step_deg": 1.0}}\n')
w("escape.urdf", rep(u, '<robot name="3rrs_iztech"', '<robot name="3rrs_\x1b[31mred"'))
w("escape.srdf", rep(s, 'link2="leg1_active_link"', 'link2="no_such_link"'))
PY
# Issue 37, writers: a link with a scene's name to the URDF, a folder with a scene's name, a sweep's
# folder (its journal is enough to tell), a good sweep spec.
ln -s ../robots/3rrs_iztech.urdf in/urdf_link.stl
mkdir -p in/folder.glb in/sweep_dir
echo '{}' > in/sweep_dir/journal.jsonl
cat > in/good_spec.json << EOF_SPEC
{"robot": "$work/robots/3rrs_iztech.urdf", "samples": 2, "seed": 1, "parameters": {"a_m": {"range": [0.5, 0.6]}},
 "resolution": {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 2}}
EOF_SPEC
# Issue 33: a spec whose blocks of slices are negative.
sed 's/"angle_step_deg": 2}/"angle_step_deg": 2, "block_heave_m": -0.01}/' in/good_spec.json > in/block_spec.json
# Issue 37, limits: robots over the shape and pair limits, an OBJ of tiny faces, names that are not UTF-8,
# sweep specs with too many threads or too fine a step.
python3 - "$urdf" <<'PY'
import sys
u = open(sys.argv[1]).read()
def w(name, text): open("in/" + name, "wb").write(text if isinstance(text, bytes) else text.encode())
def rep(text, old, new):
    assert old in text, "bad_input_test: the shipped robot no longer contains " + old
    return text.replace(old, new, 1)
def boxes(n): return '<collision><geometry><box size="0.001 0.001 0.001"/></geometry></collision>' * n
w("many_boxes.urdf", rep(rep(u, '<link name="leg1_active_link">', '<link name="leg1_active_link">' + boxes(10000)),
                         '<link name="leg2_active_link">', '<link name="leg2_active_link">' + boxes(10000)))
w("many_pairs.urdf", rep(rep(u, '<link name="base_link">', '<link name="base_link">' + boxes(500)),
                         '<link name="platform_link">', '<link name="platform_link">' + boxes(400)))
w("tiny_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * 2100000)
w("tiny_faces_mesh.urdf", u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                                    '<geometry><mesh filename="tiny_faces.obj"/></geometry>\n    </collision>', 1))
w("latin1_name.urdf", rep(u, '<robot name="', '<robot name="caf\xe9_').encode("latin-1"))
w("overlong_link.urdf", u.replace("platform_socket3", "platform_socket\xc0\xaf").encode("latin-1"))  # "/" overlong
w("latin1_mesh.urdf", u.replace('<geometry><box size="0.82 0.08 0.08"/></geometry>\n    </collision>',
                                '<geometry><mesh filename="m\xe9sh.stl"/></geometry>\n    </collision>', 1).encode("latin-1"))
spec = '{"robot": "../robots/3rrs_iztech.urdf", "parameters": {"a_m": {"range": [0.5, 0.6], "count": 2}}, '
w("small_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}}\n')
w("fine_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 1e-6}}\n')
w("mm_spec.json", spec + '"resolution": {"z_min_m": 300, "z_max_m": 1200, "z_step_m": 0.1, "angle_step_deg": 2}}\n')
# swz optimize's specs (issue 33): a good one, then one key broken each.
import json
good = {"robot": "../robots/3rrs_iztech.urdf", "parameters": {"a_m": {"range": [0.5, 0.6]}, "l_m": {"value": 0.7}},
        "resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2},
        "algorithm": "cmaes", "population": 8, "generations": 2, "seed": 1,
        "objectives": [{"name": "cylinder_volume", "goal": "maximize"}]}
def opt(name, **change):
    s = json.loads(json.dumps(good))
    for k, v in change.items():
        if v is None:
            del s[k]
        else:
            s[k] = v
    w(name, json.dumps(s) + "\n")
opt("opt_good.json")
opt("opt_unknown_objective.json", objectives=[{"name": "beauty", "goal": "maximize"}])
opt("opt_reversed_bounds.json", parameters={"a_m": {"range": [0.6, 0.5]}})
opt("opt_zero_budget.json", generations=0)
opt("opt_zero_evaluations.json", generations=None, evaluations=0)
opt("opt_no_budget.json", generations=None)
opt("opt_bad_algorithm.json", algorithm="simplex")
opt("opt_two_objectives_cmaes.json", objectives=[{"name": "cylinder_volume", "goal": "maximize"},
                                                 {"name": "link_length", "goal": "minimize"}])
opt("opt_one_objective_nsga2.json", algorithm="nsga2")
opt("opt_bad_goal.json", objectives=[{"name": "cylinder_volume", "goal": "up"}])
opt("opt_nsga2_population.json", algorithm="nsga2", population=10, objectives=[
    {"name": "cylinder_volume", "goal": "maximize"}, {"name": "link_length", "goal": "minimize"}])
opt("opt_height_without_height.json", constraints={"min_radius_at_height_deg": 5})
opt("opt_unknown_constraint.json", constraints={"max_cost": 5})
opt("opt_nothing_varied.json", parameters={"a_m": {"value": 0.5}})
opt("opt_samples.json", samples=10)
w("srdf_and_none_spec.json", spec.replace('"parameters"', '"srdf": "../robots/3rrs_iztech.srdf", "no_srdf": true, "parameters"', 1)
  + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}}\n')
w("clearance_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}, "margins": {"clearance": "-5mm"}}\n')
w("joint_margin_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}, "margins": {"joint_margin": 2}}\n')
w("pose_margin_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}, "margins": {"pose_margin": "0.5deg"}}\n')
w("margin_key_spec.json", spec + '"resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}, "margins": {"clearence": "5mm"}}\n')
PY
# An interrupted run whose state file has a line nested 100,000 deep before its last line.
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.01 --angle-step 1 --stop-after-slices 1 --out in/deep_state > /dev/null 2>&1
python3 -c "
import sys; p = 'in/deep_state/slices.partial.jsonl'; lines = open(p).read()
open(p, 'w').write('[' * 100000 + ']' * 100000 + '\n' + lines)"
mkdir -p in/not_a_file.urdf

# --- the cases -----------------------------------------------------------------------------------------
snapshot() { find . -printf '%p %s %T@\n' | sort; }
before=$(snapshot)
rows=""
count=0
# bad INPUT CASE ARGS...: one case; checks it and appends a row to the table.
bad() {
  local input="$1" what="$2"
  shift 2
  count=$((count + 1))
  timeout 60 "$swz" "$@" > "$tmp/out" 2> "$tmp/err"
  local code=$?
  local lines message
  lines=$(wc -l < "$tmp/err")
  # As the document shows it: the scratch folder's absolute path as ".", an estimate's duration as T, and
  # when its timing stopped early (long_run_guard.h) how long it took as T and the slices it finished as S.
  message=$(head -c 400 "$tmp/err" | tr -d '\n' | sed -E -e "s|$work|.|g" \
    -e 's/estimated (over )?[0-9.]+ (s|min|h) /estimated \1T /' \
    -e 's/timing stopped after [0-9.]+ (s|min|h), [0-9]+ of/timing stopped after T, S of/')
  [ "$code" -eq 2 ] && pass || fail "$input / $what: exit code $code, expected 2 ($message)"
  [ "$lines" -eq 1 ] && grep -q '^swz: error: ' "$tmp/err" && pass \
    || fail "$input / $what: $lines lines on stderr, expected one 'swz: error:' line"
  [ ! -s "$tmp/out" ] && pass || fail "$input / $what: wrote to standard output"
  local now
  now=$(snapshot)
  if [ "$now" = "$before" ]; then pass; else fail "$input / $what: the folder changed"; before="$now"; fi
  local command="swz $*"
  rows+="| $input | $what | \`${command//|/\\|}\` | $code | \`${message//|/\\|}\` |"$'\n'
}

bad URDF "missing file" run in/nowhere.urdf
bad URDF "a folder, not a file" run in/not_a_file.urdf
bad URDF "empty file" run in/empty.urdf
bad URDF "not XML" run in/not_xml.urdf
bad URDF "binary bytes" run in/binary.urdf
bad URDF "truncated XML" run in/truncated.urdf
bad URDF "root element is not robot" run in/not_robot.urdf
bad URDF "one link, not a 3-RRS" run in/one_link.urdf
bad URDF "a leg's passive joint missing" run in/no_leg3_passive.urdf
bad URDF "zero joint axis" run in/zero_axis.urdf
bad URDF "NaN in a joint origin" run in/nan_origin.urdf
bad URDF "joint limits lower > upper" run in/limits_swapped.urdf
bad URDF "one leg longer than the others" run in/unequal_legs.urdf
bad URDF "zero-size collision box" run in/zero_box.urdf
bad URDF "sockets 20 m above the platform: (a + b + heights) / (l + r) = 14.3, above 10" run in/huge_sockets.urdf
bad URDF "nested 50,000 deep (crashed TinyXML)" run in/deep.urdf
bad URDF "an element nested 65 deep in a link" run in/deep65.urdf
bad URDF "a million and one elements" run in/wide.urdf
bad URDF "33 MiB" run in/big.urdf
bad "URDF (mesh)" "collision mesh file missing" run in/missing_mesh.urdf
bad "URDF (mesh)" "COLLADA mesh nested 50,000 deep" run in/deep_mesh.urdf
bad "URDF (mesh)" "COLLADA accessor reading past its array (crashed assimp)" run in/accessor_mesh.urdf
bad "URDF (mesh)" "a mesh of 3 million triangles without --yes" run in/huge_mesh.urdf
bad "URDF (mesh)" "the same mesh for swz pose without --yes" pose in/huge_mesh.urdf --z 0.9
bad "URDF (swz pose)" "missing file" pose in/nowhere.urdf --z 0.9
bad SRDF "--srdf file missing" run --srdf in/nowhere.srdf
bad SRDF "a URDF copied without its SRDF (no --no-srdf)" run in/without_srdf.urdf
bad SRDF "the same for swz pose" pose in/without_srdf.urdf --z 0.9
bad SRDF "the same for swz boundary" boundary in/without_srdf.urdf
bad SRDF "--srdf and --no-srdf together" run --srdf robots/3rrs_iztech.srdf --no-srdf
bad SRDF "malformed XML" run --srdf in/malformed.srdf
bad SRDF "nested 50,000 deep" run --srdf in/deep.srdf
bad SRDF "disable_collisions names an unknown link" run --srdf in/unknown_link.srdf
bad SRDF "ball_max_tilt not a number" run --srdf in/tilt_nan.srdf
bad SRDF "ball_max_tilt above pi" run --srdf in/tilt_big.srdf
bad SRDF "ball_max_tilt on a joint that is not a ball end" run --srdf in/tilt_not_ball.srdf
bad "run options" "--z-step 0" run --z-step 0
bad "run options" "--z-step negative" run --z-step -1mm
bad "run options" "--z-step so fine that there are over 10^7 slices" run --z-step 1e-9
bad "run options" "--z-min above --z-max" run --z-min 1 --z-max 0.5
bad "run options" "--z-min NaN" run --z-min nan
bad "run options" "--z-max infinite" run --z-max inf
bad "run options" "--z-max 1e400 (overflows)" run --z-max 1e400
bad "run options" "--z-min/--z-max in millimetres (beyond l + r)" run --z-min 300 --z-max 1200
bad "run options" "--z-min below -(l + r)" run --z-min -2 --z-max 0.5
bad "run options" "--angle-step 0" run --angle-step 0
bad "run options" "--angle-step above 10 deg" run --angle-step 20deg
bad "run options" "unknown unit" run --angle-step 1furlong
bad "run options" "length unit for an angle" run --angle-step 1mm
bad "run options" "no number" run --z-min deep
bad "run options" "--max-radius 0" run --max-radius 0
bad "run options" "--max-radius above 180 deg" run --max-radius 200deg
bad "run options" "--branch unknown" run --branch sideways
bad "run options" "--branch with two legs" run --branch out,in
bad "run options" "--threads negative" run --threads -1
bad "run options" "--threads not a number" run --threads many
bad "run options" "--collision unknown" run --collision magic
bad "run options" "--method unknown" run --method dfs
bad "run options" "--cylinder-height negative" run --cylinder-height -1
bad "run options" "--cylinder-radius 0" run --cylinder-radius 0
bad "run options" "--no-cylinders with --cylinder-height" run --no-cylinders --cylinder-height 0.3
bad "run options" "--out empty" run --out ""
bad "run options" "unknown option" run --frobnicate
bad "run options" "no subcommand" --z-step 1
bad "run options" "estimated above the limit without --yes" run --max-estimate 1e-9 --threads 2
bad "pose options" "--alpha NaN" pose --alpha nan --z 0.9
bad "pose options" "--z 1e400" pose --z 1e400
bad "pose options" "--branch unknown" pose --z 0.9 --branch sideways
bad "pose options" "--scene with an unknown format" pose --z 0.9 --scene in/pose.xyz
bad "pose options" "--results a folder without a run" pose --z 0.9 --results in/nowhere
bad "pose options" "--results a folder mixing two runs" pose --z 0.9 --results in/run_mixed
bad "pose options" "--results a run of the other branch" pose --z 0.9 --branch in --results in/run
bad "collision-list options" "--samples negative" collision-list --samples -5
bad "collision-list options" "--samples above 10^6" collision-list --samples 2000000
bad "collision-list options" "--branch unknown" collision-list --samples 10 --branch sideways
bad "collision-list options" "--max-tilt not an angle" collision-list --samples 10 --max-tilt wide
bad "compare options" "--samples 0" compare --samples 0
bad "compare options" "--max-tilt negative" compare --samples 10 --max-tilt -5
bad "compare options" "--max-tilt unknown unit" compare --samples 10 --max-tilt 5furlong
bad "path options" "--from with two values" path --from 0,0 --to 1,1,0.9 --results in/run
bad "path options" "--from without --to" path --from 0,0,0.9 --results in/run
bad "path options" "--poses and --from together" path --poses in/poses_one.csv --from 0,0,0.9 --to 1,1,0.9 --results in/run
bad "path options" "--angle-step 0" path --from 0,0,0.7 --to 1,1,0.8 --angle-step 0 --results in/run
bad "plan options" "--from without --to" plan --from 0,0,0.8
bad "plan options" "--to outside the zone (S2's sign changes there)" plan --from 0,0,0.8 --to 25,0,0.7
bad "plan options" "a --via beyond a joint limit" plan --from 0,0,0.8 --via 6.4,11.1,0.45 --to 0,0,0.9
bad "plan options" "--time-budget 0" plan --from 0,0,0.8 --to 5,0,0.8 --time-budget 0
bad "plan options" "--max-acceleration 0" plan --from 0,0,0.8 --to 5,0,0.8 --max-acceleration 0
bad "plan options" "--csv is a folder" plan --from 0,0,0.8 --to 5,0,0.8 --csv in
bad "pose CSV (--poses)" "missing file" path --poses in/nowhere.csv --results in/run
bad "pose CSV (--poses)" "empty file" path --poses in/poses_empty.csv --results in/run
bad "pose CSV (--poses)" "wrong header" path --poses in/poses_header.csv --results in/run
bad "pose CSV (--poses)" "a row with two values" path --poses in/poses_two_values.csv --results in/run
bad "pose CSV (--poses)" "NaN" path --poses in/poses_nan.csv --results in/run
bad "pose CSV (--poses)" "infinite z" path --poses in/poses_inf.csv --results in/run
bad "pose CSV (--poses)" "unknown unit" path --poses in/poses_unit.csv --results in/run
bad "pose CSV (--poses)" "a single pose" path --poses in/poses_one.csv --results in/run
bad "results folder (swz path)" "missing folder" path --from 0,0,0.7 --to 1,1,0.8 --results in/nowhere
bad "results folder (swz path)" "folder without slices.csv" path --from 0,0,0.7 --to 1,1,0.8 --results in/empty_dir
bad "results folder (swz path)" "empty slices.csv" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_empty
bad "results folder (swz path)" "no r_s3_deg / r_s2_deg column" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_no_radius
bad "results folder (swz path)" "a radius that is text" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_text
bad "results folder (swz path)" "a NaN radius" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_nan
bad "results folder (swz path)" "a negative radius" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_negative
bad "results folder (swz path)" "z_m decreasing" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_decreasing
bad "results folder (swz path)" "a row with too few columns" path --from 0,0,0.7 --to 1,1,0.8 --results in/results_short_row
bad "results folder (swz path)" "slices.csv not the summary's table" path --from 0,0,0.7 --to 1,1,0.8 --results in/run_mixed
bad "results folder (swz path)" "a run of another branch" path --branch in --from 0,0,0.7 --to 1,1,0.8 --results in/run
bad "results folder (swz path)" "a run of another robot" path in/other_robot.urdf --from 0,0,0.7 --to 1,1,0.8 --results in/run
bad "resume folder (run --resume)" "folder without a run" run --resume in/empty_dir
bad "resume folder (run --resume)" "missing folder" run --resume in/nowhere
bad "resume folder (run --resume)" "a complete run" run --resume in/run
bad "resume folder (run --resume)" "summary.json nested 100,000 deep" run --resume in/deep_summary
bad "resume folder (run --resume)" "a state line nested 100,000 deep" run --resume in/deep_state
bad "sweep spec" "nested 100,000 deep" sweep in/deep_spec.json --out in/sweep_out
bad "sweep spec" "a number that overflows a double (fuzz finding)" sweep in/overflow_spec.json --out in/sweep_out

# issue 37, loader
bad "URDF (collision)" "box size nan (urdfdom dropped the link's 15 shapes)" run in/box_nan.urdf
bad "URDF (collision)" "box size with two values" run in/box_two.urdf
bad "URDF (collision)" "box size with a decimal comma" run in/box_comma.urdf
bad "URDF (collision)" "unknown geometry" run in/geometry_unknown.urdf
bad "URDF (collision)" "mesh without filename" run in/mesh_no_file.urdf
bad "URDF (collision)" "a misspelt <colision> (ignored by urdfdom)" run in/misspelt_collision.urdf
bad "URDF (collision)" "a misspelt origin attribute (ignored by urdfdom)" run in/misspelt_origin.urdf
bad "URDF (collision)" "two <geometry> (urdfdom kept the first)" run in/two_geometries.urdf
bad "URDF (collision)" "an end tag that closes another element" run in/not_well_formed.urdf
bad "URDF (mesh)" "mesh is a folder" run in/mesh_dir.urdf
bad "URDF (mesh)" "mesh is a device" run in/mesh_dev.urdf
bad "URDF (mesh)" "mesh is a FIFO" run in/mesh_fifo.urdf
bad "URDF (mesh)" "mesh is a symlink loop" run in/mesh_loop.urdf
bad URDF "UTF-16 text" run in/utf16.urdf
bad URDF "DOCTYPE with an internal subset" run in/doctype_subset.urdf
bad URDF "a NUL byte in a name" run in/nul.urdf
bad URDF "80,000 attributes on one element (80 s to parse)" run in/attributes.urdf
bad URDF "ANSI escapes in the robot name, shown escaped" run in/escape.urdf
bad SRDF "a misspelt ball_max_tilt (the cone dropped)" run --srdf in/tilt_misspelt.srdf
bad SRDF "80,000 attributes on one element" run --srdf in/attributes.srdf
bad "compare options" "--max-tilt -1e-320 (a subnormal: negative, not 'not finite')" compare --samples 10 --max-tilt -1e-320
bad "sweep spec" "a NUL in the robot path, kept in the message" sweep in/nul_spec.json --out in/sweep_out
bad "design options" "--l 1e-9 (a URDF that run refuses)" design --l 1e-9 --out in/design.urdf
# issue 37, writers
bad "output target" "--csv is the URDF" run --csv robots/3rrs_iztech.urdf
bad "output target" "--csv is the SRDF" run --csv robots/3rrs_iztech.srdf
bad "output target" "--csv is a folder" run --csv in/empty_dir
bad "output target" "--csv is the run's own summary.json" run --out in/run --csv in/run/summary.json
bad "output target" "--csv is the run's own state file" run --out in/deep_state --csv in/deep_state/slices.partial.jsonl
bad "output target" "--out is a file" run --out robots/3rrs_iztech.urdf
bad "output target" "compare --csv is the SRDF" compare --samples 5 --csv robots/3rrs_iztech.srdf
bad "output target" "pack --json is the URDF" pack --json robots/3rrs_iztech.urdf
bad "output target" "pose --scene is a link to the URDF" pose --z 0.9 --scene in/urdf_link.stl
bad "output target" "pose --scene is a folder" pose --z 0.9 --scene in/folder.glb
bad "output target" "design --out is the base URDF" design --a 0.5 --out robots/3rrs_iztech.urdf
bad "output target" "design --out whose SRDF is the base SRDF" design --a 0.5 --out robots/3rrs_iztech.xml
bad "output target" "a run into a sweep's folder" run --out in/sweep_dir
bad "output target" "a sweep into a run's folder" sweep in/good_spec.json --out in/run
# issue 37, limits
bad "run options" "--threads above 256" run --threads 50000
bad "run options" "--tolerance below 1e-9 rad" run --tolerance 1e-10deg
bad "run options" "--angle-step below 0.001 deg" run --angle-step 1e-6deg
bad "boundary options" "--threads above 256" boundary --threads 300
bad "boundary options" "--z-max beyond l + r" boundary --z-max 1500mm
bad "boundary options" "--tolerance below 1e-9 rad" boundary --tolerance 1e-9deg
bad "boundary options" "--angle-step below 0.001 deg" boundary --angle-step 1e-6deg
bad "boundary options" "estimated above the limit without --yes" boundary --max-estimate 1e-9 --threads 2
bad "boundary options" "--out holds a run of another branch" boundary --branch in --out in/run
bad "path options" "--angle-step below 0.001 deg" path --from 0,0,0.7 --to 10,5,0.9 --angle-step 1e-6deg --results in/run
bad "path options" "a dense check of over 10^7 poses" path --from 0,0,0.7 --to 10,5,0.9 --z-step 1e-9 --results in/run
bad "sweep spec" "--threads above 256" sweep in/small_spec.json --threads 50000 --out in/sweep_out
bad "sweep spec" "angle_step_deg below 0.001 deg" sweep in/fine_spec.json --out in/sweep_out
bad "sweep spec" "heaves in millimetres (beyond every design's reach)" sweep in/mm_spec.json --out in/sweep_out
bad "sweep spec" "srdf and no_srdf together" sweep in/srdf_and_none_spec.json --out in/sweep_out
bad "sweep spec" "margins.clearance negative" sweep in/clearance_spec.json --out in/sweep_out
bad "sweep spec" "margins.joint_margin a number, not text with its unit" sweep in/joint_margin_spec.json --out in/sweep_out
bad "sweep spec" "margins.pose_margin without its length" sweep in/pose_margin_spec.json --out in/sweep_out
bad "sweep spec" "margins with an unknown key" sweep in/margin_key_spec.json --out in/sweep_out
# issue 33, the design studies' blocks of slices
bad "run options" "--block-heave negative" run --block-heave -1mm
bad "run options" "--block-heave above 1 m" run --block-heave 2m
bad "sweep spec" "resolution.block_heave_m negative" sweep in/block_spec.json --out in/sweep_out
# issue 33, swz optimize's spec
bad "optimize spec" "an unknown objective" optimize in/opt_unknown_objective.json --out in/opt_out
bad "optimize spec" "bounds reversed" optimize in/opt_reversed_bounds.json --out in/opt_out
bad "optimize spec" "zero generations" optimize in/opt_zero_budget.json --out in/opt_out
bad "optimize spec" "zero evaluations" optimize in/opt_zero_evaluations.json --out in/opt_out
bad "optimize spec" "no budget" optimize in/opt_no_budget.json --out in/opt_out
bad "optimize spec" "an unknown algorithm" optimize in/opt_bad_algorithm.json --out in/opt_out
bad "optimize spec" "two objectives for a single-objective algorithm" optimize in/opt_two_objectives_cmaes.json --out in/opt_out
bad "optimize spec" "one objective for a multi-objective algorithm" optimize in/opt_one_objective_nsga2.json --out in/opt_out
bad "optimize spec" "a goal neither maximize nor minimize" optimize in/opt_bad_goal.json --out in/opt_out
bad "optimize spec" "an NSGA-II population not a multiple of 4" optimize in/opt_nsga2_population.json --out in/opt_out
bad "optimize spec" "a radius-at-height constraint without cylinder_height_m" optimize in/opt_height_without_height.json --out in/opt_out
bad "optimize spec" "an unknown constraint" optimize in/opt_unknown_constraint.json --out in/opt_out
bad "optimize spec" "no parameter with a range" optimize in/opt_nothing_varied.json --out in/opt_out
bad "optimize spec" "samples (a sweep's key)" optimize in/opt_samples.json --out in/opt_out
bad "optimize options" "--max-evaluations negative" optimize in/opt_good.json --max-evaluations -1 --out in/opt_out
bad "optimize options" "--resume with --fresh" optimize in/opt_good.json --resume --fresh --out in/opt_out
bad "optimize options" "--threads negative" optimize in/opt_good.json --threads -2 --out in/opt_out
# issue 32, the engineering margins
bad "margin options" "--clearance negative" run --clearance -1mm
bad "margin options" "--clearance NaN" run --clearance nan
bad "margin options" "--clearance above 1 m" run --clearance 2m
bad "margin options" "--clearance not a length" pose --z 0.9 --clearance wide
bad "margin options" "--joint-margin above 90 deg" run --joint-margin 100deg
bad "margin options" "--joint-margin no joint can hold" run --joint-margin 80deg
bad "margin options" "--joint-margin no joint can hold (swz pose)" pose --z 0.9 --joint-margin 80deg
bad "margin options" "--joint-margin infinite" boundary --joint-margin inf
bad "margin options" "--joint-margin with --ignore-joint-limits" run --joint-margin 2deg --ignore-joint-limits
bad "margin options" "--clearance with --skip-s3" run --clearance 5mm --skip-s3
bad "margin options" "--pose-margin without its length" run --pose-margin 0.5deg
bad "margin options" "--pose-margin negative angle" pose --z 0.9 --pose-margin -1deg,2mm
bad "margin options" "--pose-margin length above 0.1 m" path --from 0,0,0.9 --to 1,0,0.9 --pose-margin 1deg,2
bad "margin options" "--pose-margin NaN angle" boundary --pose-margin nan,2mm
bad "margin options" "swz margins: a range of two parts" margins --clearance 0:20mm
bad "margin options" "swz margins: TO below FROM" margins --joint-margin 5deg:0deg:3
bad "margin options" "swz margins: COUNT 0" margins --pose-margin-angle 0:2deg:0
bad "margin options" "swz margins: a negative FROM" margins --clearance -1mm:2mm:3
bad "margin options" "swz margins: a joint margin no joint can hold" margins --joint-margin 0:80deg:3
bad "margin options" "swz margins: a pose margin above 10 deg" margins --pose-margin-angle 0:20deg:3
bad "margin options" "--clearance negative (swz path)" path --from 0,0,0.7 --to 1,1,0.8 --clearance -5mm --results in/run
bad "margin options" "--joint-margin with --resume (the run's margins are its own)" run --resume in/run --joint-margin 2deg
bad "margin options" "--singularity-margin negative" run --singularity-margin -0.1
bad "margin options" "--singularity-margin NaN" run --singularity-margin nan
bad "margin options" "--singularity-margin 1 (at least 1)" run --singularity-margin 1
bad "margin options" "--singularity-margin with a unit suffix" pose --z 0.9 --singularity-margin 5deg
bad "margin options" "--singularity-margin not a number (swz boundary)" boundary --singularity-margin high
bad "margin options" "--singularity-margin above 1 (swz path)" path --from 0,0,0.7 --to 1,1,0.8 --singularity-margin 1.5 --results in/run
bad "margin options" "--singularity-margin with --resume" run --resume in/run --singularity-margin 0.05
bad URDF "20,000 collision boxes on two links" collision-list in/many_boxes.urdf
bad URDF "200,000 pairs of collision shapes (no SRDF, on purpose)" collision-list in/many_pairs.urdf --no-srdf
bad URDF "the same pairs for swz run" run in/many_pairs.urdf --no-srdf
bad "URDF (mesh)" "an OBJ of 2.1 million 8-byte faces without --yes" run in/tiny_faces_mesh.urdf
bad URDF "robot name not UTF-8" run in/latin1_name.urdf
bad URDF "link name not UTF-8 (an overlong form)" run in/overlong_link.urdf
bad URDF "mesh file name not UTF-8" run in/latin1_mesh.urdf

# --- the document --------------------------------------------------------------------------------------
doc="$tmp/bad_input.md"
{
  echo "# Bad input: every case tried, and what it gets"
  echo
  echo "Generated by \`tests/cli/bad_input_test.sh build/src/swz --write docs/bad_input.md\` (run from the repository"
  echo "root); the \`bad_input\` test reruns every case and fails when this table is out of date. Each case"
  echo "gets exit code 2, exactly one line on standard error, nothing on standard output, no file written or"
  echo "changed, and ends within 60 s. The commands run in a scratch folder holding \`robots/\` (the shipped"
  echo "robot, the default) and \`in/\` (the bad files, and \`in/run\`, a good small run). Interrupted runs"
  echo "and \`--resume\` refusals of changed robots and state files: \`tests/resume_test.sh\`; the readers"
  echo "under fuzzing: docs/reliability.md."
  echo
  echo "Input limits (src/io/input_limits.h), checked before any parser reads a file, because urdfdom's XML"
  echo "parser and assimp's COLLADA reader recurse once per nesting level (a URDF nested 50,000 deep used to"
  echo "end in SIGSEGV):"
  echo
  echo "| file | largest | deepest nesting | most elements |"
  echo "| --- | ---: | ---: | ---: |"
  echo "| URDF, SRDF | 32 MiB | 64 elements (the shipped URDF needs 5) | 1,000,000 |"
  echo "| COLLADA mesh (.dae) | 2 GiB | 256 elements | 50,000,000 |"
  echo "| JSON: sweep spec, summary.json, each state or journal line | 256 MiB | 64 arrays/objects | - |"
  echo
  echo "$count cases."
  echo
  echo "| input | case | command | exit | standard error |"
  echo "| --- | --- | --- | ---: | --- |"
  printf '%s' "$rows"
} > "$doc"
cd "$repo" || exit 1
if [ "$mode" = "--write" ]; then
  cp "$doc" "$3"
  echo "wrote $3 ($count cases)"
else
  diff -u docs/bad_input.md "$doc" > "$tmp/doc.diff" && pass \
    || { fail "docs/bad_input.md is out of date; regenerate it with: tests/cli/bad_input_test.sh build/src/swz --write docs/bad_input.md"; head -40 "$tmp/doc.diff"; }
fi
echo "bad_input: $count cases; $passes passed, $failures failed"
[ "$failures" -eq 0 ]
