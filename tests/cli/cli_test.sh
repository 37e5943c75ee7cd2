#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the swz command line: outputs, units, exit codes, nothing half-written on bad input.
# Usage: cli_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"

# --- help ---------------------------------------------------------------------------------------------
"$swz" --help > "$tmp/help.txt" 2>&1 && grep -q "run" "$tmp/help.txt" && grep -q "pose" "$tmp/help.txt" \
  && pass || fail "swz --help"
"$swz" run --help > "$tmp/run_help.txt" 2>&1 || fail "swz run --help exit code"
for opt in --z-min --z-max --z-step --angle-step --branch --out --csv --threads --max-radius --collision --srdf --skip-s3; do
  grep -q -- "$opt" "$tmp/run_help.txt" && pass || fail "run --help lacks $opt"
done
grep -q "0.5mm" "$tmp/run_help.txt" && grep -q "0.125deg" "$tmp/run_help.txt" && pass || fail "run --help defaults"

# --- the version, with the sources' git revision ("unknown" outside a checkout) ----------------------
"$swz" --version | grep -Eq '^swz [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{12}(-dirty)?|unknown)\)$' && pass \
  || fail "--version: $("$swz" --version)"

# --- a small run --------------------------------------------------------------------------------------
small=(--z-min 0.3 --z-max 1.2 --z-step 0.3 --angle-step 0.5)
"$swz" run "${small[@]}" --out "$tmp/out" > "$tmp/stdout.txt" 2> "$tmp/stderr.txt" || fail "small run exit code"
[ -f "$tmp/out/slices.csv" ] && [ -f "$tmp/out/summary.json" ] && pass || fail "small run outputs"
[ "$(wc -l < "$tmp/out/slices.csv")" -eq 5 ] && pass || fail "0.3..1.2 by 0.3 must give 4 slices"
head -1 "$tmp/out/slices.csv" | grep -q "^z_m,centre_reachable,r_s1_deg,.*,r_s2_deg,.*,r_s3_deg,.*s3_element" \
  && pass || fail "CSV header"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert abs(d['robot']['dimensions_m']['l']-0.7)<1e-12; \
assert d['slices']==4; assert d['branch']=='out'; assert d['swz_version'].startswith('swz '); \
assert ' run ' in d['command_line'] and len(d['robot']['urdf_fnv1a64'])==16; \
c=d['collision']; assert c['ball_cones']==3 and c['disabled_link_pairs']>0, c" "$tmp/out/summary.json" \
  && pass || fail "summary.json content"
# Four slices are all the long-run guard's sample: their time and threads still count.
python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['timings']; \
assert t['wall_s'] > 1e-3 and t['threads'] >= 1 and t['pose_evaluations'] > 1000, t" "$tmp/out/summary.json" \
  && pass || fail "summary.json timings of a run that is all sample: $(grep -A4 timings "$tmp/out/summary.json")"
grep -q "0\.00 s on" "$tmp/stdout.txt" && fail "terminal summary says 0.00 s: $(grep ' s on ' "$tmp/stdout.txt")" || pass
ls -A "$tmp/out" | grep -q '\.tmp' && fail "temporary files left in the output folder" || pass
[ ! -s "$tmp/stderr.txt" ] && pass || fail "quiet on stderr when not a terminal: $(cat "$tmp/stderr.txt")"
# Which SRDF was used, said on the terminal and in the summary (issue 36).
grep -q "^  SRDF: robots/3rrs_iztech.srdf (12 link pairs disabled, 3 ball cones)$" "$tmp/stdout.txt" \
  && python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['robot']['srdf_file'] == 'robots/3rrs_iztech.srdf'" \
       "$tmp/out/summary.json" && pass || fail "the SRDF used, on the terminal and in summary.json"

# --- a URDF without its SRDF (issue 36): refused, unless --no-srdf says so (then said loudly); an SRDF
# of another robot's name warns.
mkdir -p "$tmp/lonely"
cp robots/3rrs_iztech.urdf "$tmp/lonely/"
"$swz" run "$tmp/lonely/3rrs_iztech.urdf" --z-min 0.9 --z-max 0.9 --angle-step 1 --out "$tmp/lonely/run" \
  > /dev/null 2> "$tmp/lonely_err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "no SRDF beside it" "$tmp/lonely_err.txt" && [ ! -e "$tmp/lonely/run" ] \
  && pass || fail "a URDF without its SRDF: exit $code, $(cat "$tmp/lonely_err.txt")"
"$swz" run "$tmp/lonely/3rrs_iztech.urdf" --no-srdf --z-min 0.9 --z-max 0.9 --angle-step 1 --out "$tmp/lonely/run" \
  > "$tmp/lonely_out.txt" 2> "$tmp/lonely_err.txt"
code=$?
[ "$code" -eq 0 ] && grep -q "^  SRDF: none (--no-srdf)" "$tmp/lonely_out.txt" \
  && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['robot']['srdf_file'] == '' \
and d['collision']['ball_cones'] == 0 and d['collision']['disabled_link_pairs'] == 0, d" "$tmp/lonely/run/summary.json" \
  && pass || fail "--no-srdf: exit $code, $(cat "$tmp/lonely_err.txt")"
sed 's/<robot name="3rrs_iztech"/<robot name="another_robot"/' robots/3rrs_iztech.srdf > "$tmp/lonely/3rrs_iztech.srdf"
"$swz" pose "$tmp/lonely/3rrs_iztech.urdf" --z 0.9 > /dev/null 2> "$tmp/lonely_err.txt"
code=$?
[ "$code" -eq 0 ] && grep -q "^swz: warning: the SRDF .*3rrs_iztech.srdf is for robot 'another_robot', the URDF .* is robot '3rrs_iztech'" \
  "$tmp/lonely_err.txt" && pass || fail "an SRDF of another robot's name: exit $code, $(cat "$tmp/lonely_err.txt")"

# Units: 300mm is 0.3 m, 30cm is 0.3 m, 0.5deg is 0.5.
"$swz" run --z-min 300mm --z-max 1.2m --z-step 30cm --angle-step 0.5deg --csv - --out "$tmp/out2" \
  > "$tmp/units.csv" 2> /dev/null || fail "run with unit suffixes"
cmp -s "$tmp/units.csv" "$tmp/out/slices.csv" && pass || fail "unit suffixes change the table"

# Threads do not change the table.
"$swz" run "${small[@]}" --threads 1 --csv - --out "$tmp/out4" 2>/dev/null | cmp -s - "$tmp/out/slices.csv" \
  && pass || fail "--threads 1 changes the table"

# Per-leg branches.
"$swz" run --z-min 0.9 --z-max 0.9 --angle-step 1 --branch out,in,out --csv - --out "$tmp/out5" > "$tmp/mixed.csv" \
  2>/dev/null && [ "$(wc -l < "$tmp/mixed.csv")" -eq 2 ] && pass || fail "--branch out,in,out"

# Cylinders under r_s3: the largest volume always, the two asked-for ones on request.
"$swz" run --z-min 0.3 --z-max 1.2 --z-step 0.1 --angle-step 0.5 --cylinder-height 0.3 --cylinder-radius 10deg --out "$tmp/cyl" > "$tmp/cyl.txt" \
  2>/dev/null || fail "cylinder run exit code"
grep -q "largest volume: radius" "$tmp/cyl.txt" && pass || fail "cylinder line on the terminal"
python3 - "$tmp/cyl/summary.json" "$tmp/cyl/slices.csv" <<'PY' && pass || fail "cylinders in summary.json"
import csv, json, sys
c = json.load(open(sys.argv[1]))["cylinders"]
rows = list(csv.DictReader(open(sys.argv[2])))
assert c["computed"] is True, c
for key in ("largest_volume", "for_height", "for_radius"):
    cyl = c[key]
    assert cyl is not None, key
    inside = [float(r["r_s3_deg"]) for r in rows if cyl["z_min_m"] - 1e-9 <= float(r["z_m"]) <= cyl["z_max_m"] + 1e-9]
    assert inside and min(inside) >= cyl["radius_deg"] - 1e-6, (key, cyl)  # the table has 6 decimals
    # Proven between the slices too: the radius at most the one chosen on the slices.
    assert cyl["proven_for_every_z"] is True and cyl["heave_intervals_proven"] >= 1, (key, cyl)
    assert cyl["radius_deg"] <= cyl["slice_radius_deg"] + 1e-12, (key, cyl)
assert c["for_height"]["height_m"] >= 0.3 - 1e-9 and abs(c["for_radius"]["radius_deg"] - 10) < 1e-9
PY

# swz path against the cylinder run's table.
"$swz" path --results "$tmp/cyl" --from 0,0,0.7 --to 5deg,-3,0.9m > "$tmp/path.json" || fail "path exit code"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['inside_swz_table'] and d['verified_safe'], d
assert d['proven_safe'] and d['segments'][0]['proof'] == 'proven_safe', d" \
  "$tmp/path.json" && pass || fail "path inside the SWZ"
printf 'alpha_deg,beta_deg,z_m\n0,0,0.7\n5,0,0.8\n60,0,0.8\n' > "$tmp/poses.csv"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert list(d)[0] == 'verdict' and d['verdict'] == 'proven_safe', d" \
  "$tmp/path.json" && pass || fail "path: the verdict first"
# An unsafe verdict has an exit code of its own (4), documented; errors keep 2 (issue 36).
"$swz" path --results "$tmp/cyl" --poses "$tmp/poses.csv" > "$tmp/path2.json"
code=$?
[ "$code" -eq 4 ] && pass || fail "path --poses through an unsafe pose: exit code $code, expected 4"
python3 -c "
import json,sys; d=json.load(open(sys.argv[1])); s=d['segments']
assert d['verdict'] == 'unsafe' and list(d)[0] == 'verdict', d
assert len(s)==2 and s[0]['verified_safe'] and s[0]['inside_swz_table'] and not s[1]['verified_safe'] and not s[1]['inside_swz_table']
assert 'first_failure' in s[1], d
assert s[0]['proof'] == 'proven_safe' and s[1]['proof'] == 'unsafe' and 'proof_failure' in s[1] and not d['proven_safe'], d" \
  "$tmp/path2.json" && pass || fail "path --poses verdicts"
grep -q "Exit code 0 when every segment is proven safe, 4 when" <("$swz" path --help) && pass \
  || fail "path --help: the exit codes"

# S3 and the cross-check.
"$swz" run "${small[@]}" --skip-s3 --csv - --out "$tmp/out6" > "$tmp/skip_s3.csv" 2> /dev/null \
  && [ "$(wc -l < "$tmp/skip_s3.csv")" -eq 5 ] && head -1 "$tmp/skip_s3.csv" | grep -q "r_s2_deg" \
  && ! head -1 "$tmp/skip_s3.csv" | grep -q "r_s3" && pass || fail "--skip-s3: exit code, 4 rows, no r_s3 column"
"$swz" run "${small[@]}" --collision both --out "$tmp/both" > /dev/null 2>&1 || fail "--collision both exit code"
python3 - "$tmp/both/summary.json" "$tmp/out/slices.csv" "$tmp/both/slices.csv" <<'PY' && pass || fail "--collision both summary"
import json, sys
d = json.load(open(sys.argv[1]))
c = d["collision"]["cross_check"]
assert c["pair_checks"] > 0 and c["disagreements"] == 0 and c["agreements"] == c["pair_checks"], c
assert d["collision"]["srdf"].endswith("3rrs_iztech.srdf")
col = open(sys.argv[2]).readline().strip().split(",").index("r_s3_deg")
fcl = [l.split(",")[col] for l in open(sys.argv[2])][1:]
both = [l.split(",")[col] for l in open(sys.argv[3])][1:]
assert fcl == both, (fcl, both)
PY
[ -f "$tmp/both/cross_check_disagreements.csv" ] && pass || fail "disagreements table missing"
# The cross-check changes no result: at the default 0.5 mm step (blocks of 16 slices searched together)
# the table is the default's, byte for byte, and every pair verdict it re-checked agrees.
block=(--z-min 0.9 --z-max 0.915 --angle-step 0.5 --no-cylinders --threads 2)
"$swz" run "${block[@]}" --out "$tmp/block_fcl" > /dev/null 2>&1 || fail "block run exit code"
"$swz" run "${block[@]}" --collision both --out "$tmp/block_both" > /dev/null 2>&1 \
  || fail "block run --collision both exit code"
cmp -s "$tmp/block_fcl/slices.csv" "$tmp/block_both/slices.csv" && pass \
  || fail "--collision both changed the table: $(diff "$tmp/block_fcl/slices.csv" "$tmp/block_both/slices.csv" | head -4)"
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['collision']['cross_check']; \
assert c['pair_checks'] > 0 and c['agreements'] == c['pair_checks'] and c['disagreements'] == 0, c" \
  "$tmp/block_both/summary.json" && pass || fail "--collision both on blocks: cross-check counts"
"$swz" compare --samples 300 > "$tmp/compare.json" || fail "compare exit code"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['poses']==300 and d['pair_checks']>0 and d['disagreements']==0, d" \
  "$tmp/compare.json" && pass || fail "compare report"
"$swz" collision-list > "$tmp/list.txt" || fail "collision-list exit code"
grep -q "^base_link leg1_passive_link" "$tmp/list.txt" && ! grep -q "^base_link leg1_active_link" "$tmp/list.txt" \
  && pass || fail "collision-list content"
"$swz" collision-list --samples 50 > "$tmp/list2.txt" && grep -q "always" "$tmp/list2.txt" && pass \
  || fail "collision-list --samples"

# --- bad input: exit 2, one line on stderr, nothing written --------------------------------------------
printf '<robot name="x"><link name="a"/>' > "$tmp/malformed.urdf"
bad() {
  local what="$1"; shift
  local dir="$tmp/bad_$passes$failures"
  "$swz" "$@" --out "$dir" > "$tmp/bad_out.txt" 2> "$tmp/bad_err.txt"
  local code=$?
  [ "$code" -eq 2 ] || { fail "$what: exit code $code, expected 2"; return; }
  [ "$(wc -l < "$tmp/bad_err.txt")" -eq 1 ] || { fail "$what: expected one line, got: $(cat "$tmp/bad_err.txt")"; return; }
  [ ! -e "$dir" ] || { fail "$what: output folder was created"; return; }
  pass
}
bad "missing URDF" run "$tmp/nope.urdf" "${small[@]}"
bad "malformed URDF" run "$tmp/malformed.urdf" "${small[@]}"
bad "unknown branch" run "${small[@]}" --branch up
bad "two branches" run "${small[@]}" --branch out,in
bad "zero z-step" run --z-step 0
bad "negative z-step" run --z-step -1mm
bad "z-min above z-max" run --z-min 1 --z-max 0.5
bad "angle as length" run --z-step 1deg
bad "length as angle" run --angle-step 1m
bad "unknown unit" run --z-step 1parsec
bad "NaN" run --z-max nan
bad "zero angle step" run --angle-step 0
bad "negative threads" run "${small[@]}" --threads -1
bad "unknown option" run --frobnicate 3
grep -q "frobnicate" "$tmp/bad_err.txt" && pass || fail "unknown option not named"
bad "unknown collision method" run "${small[@]}" --collision gjk
bad "negative cylinder height" run "${small[@]}" --cylinder-height -1
bad "cylinder radius as a length" run "${small[@]}" --cylinder-radius 3mm
bad "unknown search method" run "${small[@]}" --method grid
bad "path without --to" path --from 0,0,0.9 --results "$tmp/cyl"
bad "path pose with two values" path --from 0,0 --to 1,1,0.9 --results "$tmp/cyl"
bad "path without results" path --from 0,0,0.9 --to 1,1,0.9 --results "$tmp/nowhere"
printf 'a,b\n1,2\n' > "$tmp/badposes.csv"
bad "path bad poses CSV" path --poses "$tmp/badposes.csv" --results "$tmp/cyl"
bad "missing SRDF" run "${small[@]}" --srdf "$tmp/nope.srdf"
grep -q "nope.srdf" "$tmp/bad_err.txt" && pass || fail "missing SRDF not named"
"$swz" run "$tmp/nope.urdf" > /dev/null 2> "$tmp/err.txt"
grep -q "nope.urdf" "$tmp/err.txt" && pass || fail "missing file not named"
"$swz" run --z-step 1parsec > /dev/null 2> "$tmp/err.txt"
grep -q -- "--z-step" "$tmp/err.txt" && pass || fail "bad option not named"

# --- pose ---------------------------------------------------------------------------------------------
"$swz" pose --alpha 5 --beta -3deg --z 0.9 > "$tmp/pose.json" || fail "pose exit code"
python3 - "$tmp/pose.json" <<'PY' && pass || fail "pose JSON content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["reachable"] is True
assert abs(d["pose"]["alpha_deg"] - 5) < 1e-12 and abs(d["pose"]["beta_deg"] + 3) < 1e-12
assert len(d["legs"]) == 3 and all("theta_deg" in l and "phi_deg" in l for l in d["legs"])
assert "s1_det_m6" in d and "s2_det_m6" in d and "gamma_deg" in d["parasitic"]
# The verdict first; no key whose 0 means safe beside S1 = 0 / S2 = 0 meaning singular (issue 36).
assert list(d)[0] == "verdict", list(d)
v = d["verdict"]
assert v["safe"] and v["s1_safe"] and v["s2_safe"] and v["s3_safe"] and v["limit"] is None, v
assert v["interference_free"] and v["joints_within_limits"], v
assert not {"S1_m6", "S2_m6", "S3", "interference_free", "joints_within_limits"} & set(d), list(d)
assert len(d["joint_limits"]) == 9 and all(j["within_limits"] for j in d["joint_limits"])
assert "collision_pairs" not in d, "the per-pair detail is behind --pairs"
boxes = [s for s in d["collision_shapes"] if s["type"] == "box"]
assert len(boxes) >= 8
for b in boxes:
    assert len(b["centre_m"]) == 3 and len(b["rotation"]) == 3 and len(b["half_extents_m"]) == 3
PY
"$swz" pose --alpha 5 --beta -3deg --z 0.9 --pairs > "$tmp/pose_pairs.json" || fail "pose --pairs exit code"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); p=d['collision_pairs']
assert len(p) > 10 and all(x['collide'] is False for x in p), p" "$tmp/pose_pairs.json" \
  && pass || fail "pose --pairs: every pair listed, none colliding"
# An unsafe pose exits 4 (its report written all the same), as an unsafe path does.
"$swz" pose --alpha 40 --z 0.9 > "$tmp/pose_unsafe.json"
code=$?
python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['verdict']
assert not v['safe'] and v['s1_safe'] and v['limit'], v" "$tmp/pose_unsafe.json" && [ "$code" -eq 4 ] \
  && pass || fail "pose beyond the SWZ: exit code $code, expected 4; $(head -c 300 "$tmp/pose_unsafe.json")"
# The level platform at z = 0.10 m: each socket housing lies face to face on two base plates. Under the
# contact policy every such pair interferes by both methods, alike on the three legs; FCL's values are
# under FCL's name, the proven bound beside them, a box pair's penetration depth from its 15 axes.
"$swz" pose --z 0.10 --pairs > "$tmp/level.json"
[ $? -eq 4 ] && pass || fail "pose at the level platform (interfering): exit code 4"
python3 - "$tmp/level.json" <<'PY' && pass || fail "pose JSON: contact policy and field names"
import json, sys
d = json.load(open(sys.argv[1]))
per_socket = {}
for p in d["collision_pairs"]:
    assert "signed_distance_m" not in p, p
    for key in ("clearance_lower_bound_m", "fcl_distance_m", "fcl_contact_depth_m", "penetration_depth_m"):
        assert key in p, (key, p)
    assert p["fcl_distance_m"] >= 0 and p["fcl_contact_depth_m"] >= 0 and p["penetration_depth_m"] >= 0
    assert p["collide"] == p["triangle_test_collide"] == (p["clearance_lower_bound_m"] <= 0), p
    a, b = p["pair"].split("/")
    if a.startswith("base_link#") and b.startswith("platform_socket") and p["collide"]:
        per_socket[b] = per_socket.get(b, 0) + 1
assert per_socket == {"platform_socket1": 2, "platform_socket2": 2, "platform_socket3": 2}, per_socket
PY
# swz design: the base robot with a new platform radius, as a robot of its own that swz runs.
"$swz" design --a 0.5 --l 750mm --out "$tmp/design/d.urdf" > "$tmp/design_out.txt"
check "swz design writes a URDF and SRDF" '[ $? -eq 0 ] && [ -s "$tmp/design/d.urdf" ] && [ -s "$tmp/design/d.srdf" ]'
# It says what it wrote, and only that: the box robot has no mesh (issue 36).
check "swz design names the files it wrote, no meshes for the box robot" \
  '[ "$(cat "$tmp/design_out.txt")" = "swz design: wrote $tmp/design/d.urdf and $tmp/design/d.srdf" ] && [ ! -e "$tmp/design/meshes" ]'
python3 - "$tmp/design/d.urdf" <<'PY' && pass || fail "swz design: the written robot has a = 0.5 m"
import math, sys, xml.etree.ElementTree as ET
for j in ET.parse(sys.argv[1]).getroot().iter("joint"):
    if j.find("child").get("link").startswith("platform_socket"):
        x = [float(v) for v in j.find("origin").get("xyz").split()]
        assert abs(math.hypot(x[0], x[1]) - 0.5) < 1e-12, x
PY
"$swz" run "$tmp/design/d.urdf" --z-min 0.9 --z-max 0.9 --angle-step 1 --out "$tmp/design/run" > /dev/null
check "swz run on the written design" '[ $? -eq 0 ] && [ -s "$tmp/design/run/slices.csv" ]'
"$swz" design --a -1 --out "$tmp/design/bad.urdf" 2> "$tmp/design_err.txt" > /dev/null
check "swz design refuses an impossible design in one line, writing nothing" \
  '[ $? -eq 2 ] && [ "$(wc -l < "$tmp/design_err.txt")" -eq 1 ] && grep -q "a_m = -1" "$tmp/design_err.txt" && [ ! -e "$tmp/design/bad.urdf" ]'
# The default robot from any folder (found in the source tree or PREFIX/share/swz, not only ./robots).
mkdir -p "$tmp/elsewhere"
(cd "$tmp/elsewhere" && "$swz" pose --z 0.9 > pose.json)
check "swz pose with the default robot from another folder" '[ $? -eq 0 ] && grep -q "\"reachable\": true" "$tmp/elsewhere/pose.json"'
"$swz" pose --alpha 5 --z 0.9 --scene "$tmp/pose.glb" > /dev/null && [ -s "$tmp/pose.glb" ] && pass || fail "pose --scene"
"$swz" pose --z 0.9 --scene "$tmp/pose.xyz" > /dev/null 2>&1; [ $? -eq 2 ] && [ ! -e "$tmp/pose.xyz" ] && pass \
  || fail "pose --scene with an unknown format"
"$swz" pose --z 2 > "$tmp/far.json"
[ $? -eq 4 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['reachable'] is False
assert not d['verdict']['s1_safe'] and d['verdict']['limit'] in ('leg_stretched', 'centre_unreachable'), d" \
  "$tmp/far.json" && pass || fail "unreachable pose: exit code 4, S1 fails"
"$swz" pose --z 0.9 --branch sideways > /dev/null 2>&1; [ $? -eq 2 ] && pass || fail "pose bad branch exit code"

# --- issue 37: memory and bytes ------------------------------------------------------------------------
# compare --samples 10^7 (the documented maximum) streams its poses: under 1 GB of address space it is
# still computing after 5 s (it used to keep every pose: 7 GB, std::bad_alloc within a second). Not
# under AddressSanitizer, whose shadow memory needs more address space than that.
if nm "$swz" 2> /dev/null | grep -q __asan_init; then
  pass
else
  (ulimit -v 1000000; timeout 5 "$swz" compare --samples 10000000 > /dev/null 2> "$tmp/compare_big.err")
  code=$?
  check "compare --samples 10^7 in 1 GB: still running after 5 s (exit $code: $(head -c 200 "$tmp/compare_big.err"))" \
    '[ "$code" -eq 124 ]'
fi
# A path that is not UTF-8 (it would end in JSON) is refused before anything is written, naming the option.
bad_dir="$tmp/res"$'\xff'
"$swz" run "${small[@]}" --out "$bad_dir" > /dev/null 2> "$tmp/utf8.err"
code=$?
check "--out not UTF-8: exit 2, one line naming --out and the byte, nothing written ($code: $(cat "$tmp/utf8.err"))" \
  '[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/utf8.err")" -eq 1 ] && grep -q -- "--out .*not valid UTF-8 at byte" "$tmp/utf8.err" && [ ! -e "$bad_dir" ]'
# And so is a working directory that is not (summary.json records it, to resume from anywhere).
mkdir -p "$bad_dir"
(cd "$bad_dir" && "$swz" run "${small[@]}" --out out > /dev/null 2> "$tmp/utf8_cwd.err")
code=$?
check "working directory not UTF-8: exit 2, one line, nothing written ($code: $(cat "$tmp/utf8_cwd.err"))" \
  '[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/utf8_cwd.err")" -eq 1 ] && grep -q "working directory" "$tmp/utf8_cwd.err" && [ ! -e "$bad_dir/out" ]'
# Under a process limit, a thread that cannot start is one line and exit 2 (it was std::terminate, exit
# 134). RLIMIT_NPROC does not bind root, so the commands run as nobody (setpriv), where that works.
np=$(mktemp -d)
chmod 755 "$np" && mkdir -m 777 "$np/w" && cp robots/3rrs_iztech.urdf robots/3rrs_iztech.srdf "$np/w/" && chmod 644 "$np/w/"*
printf '%s' '{"robot": "3rrs_iztech.urdf", "parameters": {"a_m": {"range": [0.5, 0.6], "count": 8}},
 "resolution": {"z_min_m": 0.6, "z_max_m": 0.9, "z_step_m": 0.1, "angle_step_deg": 2}}' > "$np/w/spec.json"
chmod 644 "$np/w/spec.json"
if [ "$(id -u)" -eq 0 ] && setpriv --reuid=65534 --regid=65534 --clear-groups true 2> /dev/null; then
  for command in "run --z-min 0.6 --z-max 1.2 --z-step 0.01 --angle-step 1" "boundary --z-min 0.6 --z-max 1.2 --z-step 0.05" \
                 "sweep spec.json"; do
    setpriv --reuid=65534 --regid=65534 --clear-groups bash -c \
      "ulimit -u 10; cd '$np/w' && '$swz' $command --threads 16 --out out_${command%% *} > /dev/null 2> err_${command%% *}"
    code=$?
    err="$np/w/err_${command%% *}"
    check "swz ${command%% *} under ulimit -u 10: exit 2, one line 'cannot start thread' ($code: $(cat "$err"))" \
      '[ "$code" -eq 2 ] && [ "$(wc -l < "$err")" -eq 1 ] && grep -q "^swz: error: cannot start thread [0-9]* of [0-9]*: " "$err"'
  done
else
  pass
fi
rm -rf "$np"

# --- the engineering margins (issue 32): run, boundary, pose, path, resume ---------------------------------
mg="$tmp/margins"
margins=(--clearance 5mm --joint-margin 2deg)
"$swz" run --z-min 0.8 --z-max 0.9 --z-step 0.1 --angle-step 0.5 "${margins[@]}" --out "$mg" > /dev/null \
  && python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['margins']; \
assert m == {'clearance_m': 0.005, 'joint_margin_deg': 2.0, 'singularity_margin': 0, 'pose_margin_deg': 0.0, 'pose_margin_m': 0.0}, m" "$mg/summary.json" && pass \
  || fail "summary.json margins"
grep -q ",joint_margin,leg1,platform_socket1," "$mg/slices.csv" && pass || fail "the joint margin limits r_s3: $(cat "$mg/slices.csv")"
"$swz" boundary --z-min 0.8 --z-max 0.9 --z-step 0.1 --directions 16 --angle-step 0.5 "${margins[@]}" \
  --out "$mg" > /dev/null \
  && python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['margins']; \
assert m == {'clearance_m': 0.005, 'joint_margin_deg': 2.0, 'singularity_margin': 0, 'pose_margin_deg': 0.0, 'pose_margin_m': 0.0}, m" "$mg/boundary_summary.json" && pass \
  || fail "boundary_summary.json margins"
# The margin's witness at z 0.9 is at 23.79 deg along alpha, the bare limit at 24.87 deg: 23.9 deg is safe
# without margins and not with them (exit 4, the joint margin named, its value against its threshold).
"$swz" pose --alpha 23.9 --z 0.9 > /dev/null && pass || fail "pose at 23.9 deg without margins: exit $?"
rc=0
"$swz" pose --alpha 23.9 --z 0.9 "${margins[@]}" > "$tmp/pose_margins.json" || rc=$?
[ "$rc" -eq 4 ] && python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['verdict']; m=v['margins']; \
assert v['limit'] == 'joint_margin' and not m['joint_margins_held'] and m['clearance_margins_held'], v; \
assert m['joint_threshold_deg'] == 2.0 and 0 < m['smallest_joint_margin_deg'] < 2.0, m" "$tmp/pose_margins.json" \
  && pass || fail "pose with margins: exit $rc, $(head -c 600 "$tmp/pose_margins.json")"
rc=0
"$swz" path --from 0,0,0.9 --to 23.9,0,0.9 --results "$mg" "${margins[@]}" > "$tmp/path_margins.json" || rc=$?
[ "$rc" -eq 4 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); s=d['segments'][0]; \
assert d['margins'] == {'clearance_m': 0.005, 'joint_margin_deg': 2.0, 'singularity_margin': 0, 'pose_margin_deg': 0.0, 'pose_margin_m': 0.0} == d['table_margins'], d; \
assert s['proof_limit'] == 'joint_margin' and s['failure'] == 'joint_margin', s" "$tmp/path_margins.json" \
  && pass || fail "path with margins to 23.9 deg: exit $rc, $(head -c 600 "$tmp/path_margins.json")"
"$swz" path --from 0,0,0.85 --to 15,0,0.88 --results "$mg" "${margins[@]}" > "$tmp/path_margins.json" \
  && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['admitted_by_a_solid'], d" \
       "$tmp/path_margins.json" && pass || fail "path inside the margins' solids"
# Solids proven with 5 mm do not admit a path asked with 10 mm.
rc=0
"$swz" path --from 0,0,0.85 --to 15,0,0.88 --results "$mg" --clearance 10mm > /dev/null 2> "$tmp/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "smaller than those asked" "$tmp/err.txt" && pass \
  || fail "path with a larger margin than the solids': exit $rc, $(cat "$tmp/err.txt")"
# An interrupted run with margins resumes with its own margins: the uninterrupted run's table.
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.01 --angle-step 1 "${margins[@]}" --out "$mg/whole" > /dev/null
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.01 --angle-step 1 "${margins[@]}" --out "$mg/resumed" \
  --stop-after-slices 1 > /dev/null 2>&1
"$swz" run --resume "$mg/resumed" > /dev/null && cmp -s "$mg/whole/slices.csv" "$mg/resumed/slices.csv" \
  && python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['margins']['clearance_m'] == 0.005" \
       "$mg/resumed/summary.json" && pass || fail "a resumed run with margins"

# --- swz pose --results: the pose against a run's proven zone (swz::SafeZone, issue 34) ----------------
zone=tests/data/safe_zone
"$swz" pose --alpha 10 --z 0.8 --results "$zone" > "$tmp/pose_zone.json" \
  && python3 -c "import json,sys; z=json.load(open(sys.argv[1]))['safe_zone']; \
assert z['inside_proven_zone'] and z['distance_rad'] == 0 and z['nearest'] == {'alpha_deg': 10.0, 'beta_deg': 0.0, 'z_m': 0.8}, z; \
assert 'summary.json: cylinders.largest_volume' in z['proven_by'] and 'slices.csv: slice 4 (z 0.800000 m)' in z['proven_by'], z" \
       "$tmp/pose_zone.json" && pass || fail "pose --results inside the zone: $(head -c 600 "$tmp/pose_zone.json")"
# Safe, but beyond what the run proved (21 deg at 0.825 m, between the slices): outside, clamped to a solid.
"$swz" pose --alpha 21 --z 0.825 --results "$zone" > "$tmp/pose_zone.json" \
  && python3 -c "import json,sys; j=json.load(open(sys.argv[1])); z=j['safe_zone']; \
assert j['verdict']['safe'] and not z['inside_proven_zone'] and z['proven_by'] == [] and z['distance_rad'] > 0, z; \
assert z['nearest']['alpha_deg'] < 21 and abs(z['heave_scale_m'] - 0.55) < 1e-12, z" "$tmp/pose_zone.json" \
  && pass || fail "pose --results outside the zone: $(head -c 600 "$tmp/pose_zone.json")"
rc=0
"$swz" pose --alpha 10 --z 0.8 --results "$zone" --clearance 5mm > /dev/null 2> "$tmp/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "summary.json: the run was proven with margins" "$tmp/err.txt" && pass \
  || fail "pose --results with a margin the run was not proven with: exit $rc, $(cat "$tmp/err.txt")"
# --- the pose-error margin (issue 32): run, pose, path, boundary, resume --------------------------------------
pm="$tmp/pose_margin"
"$swz" run --z-min 0.8 --z-max 0.9 --z-step 0.01 --angle-step 0.5 --pose-margin 0.5deg,10mm --out "$pm" \
  > /dev/null \
  && python3 -c "import csv,json,sys; d=json.load(open(sys.argv[1])); m=d['margins']; \
assert m == {'clearance_m': 0, 'joint_margin_deg': 0, 'singularity_margin': 0, 'pose_margin_deg': 0.5, 'pose_margin_m': 0.01}, m; \
rows=list(csv.DictReader(open(sys.argv[2]))); \
assert all(float(r['r_s3_pose_margin_deg']) <= float(r['r_s3_deg']) - 0.5 + 1e-6 for r in rows), rows; \
assert float(rows[0]['r_s3_pose_margin_deg']) == 0 == float(rows[-1]['r_s3_pose_margin_deg']), rows; \
assert float(rows[5]['r_s3_pose_margin_deg']) > 20, rows; \
c=d['cylinders']; assert c['under'] == 'r_s3_pose_margin_deg', c; \
y=c['largest_volume']; assert 0.8 < y['z_min_m'] and y['z_max_m'] < 0.9 and y['radius_deg'] > 20, y" \
       "$pm/summary.json" "$pm/slices.csv" && pass || fail "run with --pose-margin: $(head -c 600 "$pm/summary.json")"
# Safe with its box proven (exit 0), and safe but the box not proven near the edge (exit 5).
"$swz" pose --alpha 10 --z 0.9 --pose-margin 0.5deg,2mm > "$tmp/pose_pm.json" \
  && python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['pose_margin']; \
assert m['box_proven_safe'] and m['proven_angle_deg'] == 0.5, m" "$tmp/pose_pm.json" && pass \
  || fail "pose with its margin box proven"
rc=0
"$swz" pose --alpha 24.5 --z 0.9 --pose-margin 0.5deg,2mm > "$tmp/pose_pm.json" || rc=$?
[ "$rc" -eq 5 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); m=d['pose_margin']; \
assert d['verdict']['safe'] and not m['box_proven_safe'] and m['proven_angle_deg'] < 0.5, d" \
  "$tmp/pose_pm.json" && pass || fail "pose whose margin box reaches the edge: exit $rc"
"$swz" path --from 0,0,0.85 --to 15,0,0.86 --results "$pm" --pose-margin 0.5deg,10mm > "$tmp/path_pm.json" \
  && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); \
assert d['proven_safe'] and d['inside_swz_table'] and d['margins']['pose_margin_deg'] == 0.5, d" \
       "$tmp/path_pm.json" && pass || fail "path with --pose-margin"
# The same path to within 0.3 deg of the bare edge (24.87 deg at z 0.9): safe, its margin not.
rc=0
"$swz" path --from 0,0,0.9 --to 24.5,0,0.9 --results "$pm" --pose-margin 0.5deg,2mm > "$tmp/path_pm.json" || rc=$?
[ "$rc" -eq 5 ] && pass || fail "path whose margin reaches the edge: exit $rc, $(head -c 400 "$tmp/path_pm.json")"
"$swz" boundary --z-min 0.8 --z-max 0.9 --z-step 0.05 --directions 16 --angle-step 0.5 --pose-margin 0.5deg,10mm \
  --out "$pm" > /dev/null \
  && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['margins']['pose_margin_m'] == 0.01, d; \
assert d['margins']['pose_margin_applies_to'] == ['solids'], d; \
c=[s for s in d['solids'] if s['kind'] == 'centred_cylinder'][0]; \
assert abs(c['z_min_m'] - 0.81) < 1e-12 and abs(c['z_max_m'] - 0.89) < 1e-12, c; \
assert c['radius_deg'] <= c['fitted']['radius_deg'] - 0.5, c" "$pm/boundary_summary.json" && pass \
  || fail "boundary with --pose-margin: its solids eroded"
rc=0
"$swz" path --from 0,0,0.85 --to 15,0,0.86 --results "$pm" --pose-margin 1deg,10mm > /dev/null 2> "$tmp/err.txt" \
  || rc=$?
[ "$rc" -eq 2 ] && grep -q "smaller than the one asked (--pose-margin)" "$tmp/err.txt" && pass \
  || fail "path with a larger pose margin than the solids': exit $rc, $(cat "$tmp/err.txt")"
"$swz" run --z-min 0.8 --z-max 0.9 --z-step 0.01 --angle-step 0.5 --pose-margin 0.5deg,10mm --out "$pm/resumed" \
  --stop-after-slices 1 > /dev/null 2>&1
"$swz" run --resume "$pm/resumed" > /dev/null && cmp -s "$pm/slices.csv" "$pm/resumed/slices.csv" && pass \
  || fail "a resumed run with --pose-margin"
# --- the singularity margin (issue 32): run, pose, path, boundary ----------------------------------------
sg="$tmp/singularity"
"$swz" run --z-min 0.7 --z-max 0.8 --z-step 0.1 --angle-step 0.5 --singularity-margin 0.2 --out "$sg" > /dev/null \
  && python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['margins']; r=m['singularity_reference']; \
assert m['singularity_margin'] == 0.2 and r['sigma_min_m2'] > 0 and 0 < r['home_z_m'] < 1.475, m" "$sg/summary.json" \
  && grep -q ",singularity_margin,leg1,,.*,singularity_margin,,," "$sg/slices.csv" && pass \
  || fail "run with a singularity margin: $(cat "$sg/slices.csv" "$sg/summary.json" 2>&1 | head -c 900)"
# alpha 18 deg at z 0.7 m is safe without the margin (r_s3 20.65 deg along alpha) and not with X = 0.2:
# sigma_min / sigma_ref is 0.145 there (exit 4, S1 safe, S2 not, each measure against the threshold).
"$swz" pose --alpha 18 --z 0.7 > /dev/null && pass || fail "pose at 18 deg without the margin: exit $?"
rc=0
"$swz" pose --alpha 18 --z 0.7 --singularity-margin 0.2 > "$tmp/pose_singular.json" || rc=$?
[ "$rc" -eq 4 ] && python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['verdict']; m=v['margins']; \
assert v['limit'] == 'singularity_margin' and v['s1_safe'] and not v['s2_safe'], v; \
assert m['singularity_threshold'] == 0.2 and m['s1_singularity_margin_held'] and m['s1_knee_sine'] > 0.2, m; \
assert not m['s2_singularity_margin_held'] and m['s2_sigma_ratio_lower_bound'] <= m['s2_sigma_ratio'] < 0.2, m" \
  "$tmp/pose_singular.json" && pass || fail "pose with a singularity margin: exit $rc, $(head -c 900 "$tmp/pose_singular.json")"
rc=0
"$swz" path --from 0,0,0.7 --to 18,0,0.7 --results "$sg" --singularity-margin 0.2 > "$tmp/path_singular.json" || rc=$?
[ "$rc" -eq 4 ] && python3 -c "import json,sys; d=json.load(open(sys.argv[1])); s=d['segments'][0]; \
assert d['margins']['singularity_margin'] == 0.2 == d['table_margins']['singularity_margin'], d; \
assert s['proof_limit'] == 'singularity_margin' and s['failure'] == 'singularity_margin', s" "$tmp/path_singular.json" \
  && pass || fail "path with a singularity margin: exit $rc, $(head -c 900 "$tmp/path_singular.json")"
"$swz" boundary --z-min 0.7 --z-max 0.8 --z-step 0.1 --directions 16 --angle-step 0.5 --singularity-margin 0.2 \
  --out "$sg" > /dev/null \
  && python3 -c "import json,sys; m=json.load(open(sys.argv[1]))['margins']; \
assert m['singularity_margin'] == 0.2 and 'singularity_reference' in m, m" "$sg/boundary_summary.json" && pass \
  || fail "boundary_summary.json with a singularity margin"
# Solids proven with X = 0.2 do not admit a path asked with X = 0.3.
rc=0
"$swz" path --from 0,0,0.72 --to 5,0,0.75 --results "$sg" --singularity-margin 0.3 > /dev/null 2> "$tmp/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "smaller than those asked" "$tmp/err.txt" && pass \
  || fail "path with a larger singularity margin than the solids': exit $rc, $(cat "$tmp/err.txt")"
# An interrupted run with a singularity margin resumes with it: the uninterrupted run's table.
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.01 --angle-step 1 --singularity-margin 0.1 --out "$sg/whole" > /dev/null
"$swz" run --z-min 0.6 --z-max 0.9 --z-step 0.01 --angle-step 1 --singularity-margin 0.1 --out "$sg/resumed" \
  --stop-after-slices 1 > /dev/null 2>&1
"$swz" run --resume "$sg/resumed" > /dev/null && cmp -s "$sg/whole/slices.csv" "$sg/resumed/slices.csv" \
  && grep -q singularity_margin "$sg/resumed/slices.csv" && pass || fail "a resumed run with a singularity margin"

report cli
