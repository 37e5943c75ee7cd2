#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One run per results folder (issue 36, docs/summary_json.md "One run per folder"): a new swz run removes
# the earlier run's files (its table after --csv -, the tools' pictures, a boundary of another branch)
# and keeps files no summary lists; swz boundary refuses a folder of another branch; swz path and the
# plotting tools refuse a table, boundary or robot that is not the summary's, naming the mismatch.
# Usage: tests/cli/run_folder_test.sh PATH/TO/swz   (from the repository root)
source "$(dirname "$0")/cli_common.sh"
py=/usr/bin/python3
grid=(--z-min 0.6 --z-max 1.1 --z-step 0.1 --angle-step 1)
r="$tmp/r"
"$swz" run "${grid[@]}" --out "$r" > /dev/null && "$swz" boundary "${grid[@]}" --directions 24 --out "$r" > /dev/null \
  && $py tools/plot_swz.py "$r" > /dev/null && $py tools/plot_limiting_poses.py "$r" --swz "$swz" > /dev/null \
  || { fail "run, boundary and plots of the out branch"; report run_folder; exit 1; }
echo "mine" > "$r/notes.txt"
cp "$r/slices.csv" "$tmp/out_slices.csv"
$py - "$r/summary.json" "$r/boundary_summary.json" <<'PY' && pass || fail "the summaries list the run's files"
import json, sys
files = json.load(open(sys.argv[1]))["files"]
assert set(files) == {"summary.json", "slices.csv", "swz_fig5.png", "swz_fig5.svg", "limiting_s1.png",
                      "limiting_s1.json", "limiting_s2.png", "limiting_s2.json", "limiting_s3.png",
                      "limiting_s3.json"}, files
b = json.load(open(sys.argv[2]))
assert set(b["files"]) == {"boundary.csv", "boundary_slices.csv", "boundary_summary.json", "swz_volume.glb",
                           "swz_volume.ply"}, b["files"]
assert set(b["tables_fnv1a64"]) == {"boundary.csv", "boundary_slices.csv", "swz_volume.ply"}, b
PY

# A boundary of another branch would mix with the run: refused before it computes, nothing changed.
cp "$r/boundary_summary.json" "$tmp/boundary_before.json"
"$swz" boundary "${grid[@]}" --directions 24 --branch in --out "$r" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] \
  && grep -q "^swz: error: --out: $r/summary.json is a run this boundary would mix with (its branch is 'out', not 'in'); choose another folder$" "$tmp/err.txt" \
  && cmp -s "$r/boundary_summary.json" "$tmp/boundary_before.json" \
  && pass || fail "boundary --branch in into an out run: exit $code: $(cat "$tmp/err.txt")"

# The issue's case: run --branch in --csv - into the out run's folder. The out run's table, pictures and
# boundary go; notes.txt stays; the terminal names what went.
"$swz" run "${grid[@]}" --branch in --csv - --out "$r" > /dev/null 2> "$tmp/err.txt" \
  && pass || fail "run --branch in --csv -: $(cat "$tmp/err.txt")"
left=$(cd "$r" && ls | tr '\n' ' ')
[ "$left" = "notes.txt summary.json " ] && pass || fail "the folder after run --csv - holds: $left"
grep -q "^swz: removed the earlier run's files from $r: .*slices.csv.*limiting_s1.png.*boundary.csv" "$tmp/err.txt" \
  && pass || fail "the removed files are not named: $(cat "$tmp/err.txt")"
"$swz" path --branch in --results "$r" --from 0,0,0.7 --to 1,1,0.8 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $r/slices.csv: missing: the run of $r/summary.json wrote its table to '-'$" "$tmp/err.txt" \
  && pass || fail "path on a run whose table went to standard output: exit $code: $(cat "$tmp/err.txt")"
# Put the out run's table back by hand: every reader refuses the mix.
cp "$tmp/out_slices.csv" "$r/slices.csv"
"$swz" path --branch in --results "$r" --from 0,0,0.7 --to 1,1,0.8 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^swz: error: $r/slices.csv: not the table of $r/summary.json (its content differs from the run's -): the folder mixes two runs" "$tmp/err.txt" \
  && pass || fail "path on a mixed folder: exit $code: $(cat "$tmp/err.txt")"
$py tools/plot_swz.py "$r" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && grep -q "^plot_swz.py: $r/slices.csv: not the table of $r/summary.json" "$tmp/err.txt" \
  && [ ! -e "$r/swz_fig5.png" ] && pass || fail "plot_swz.py on a mixed folder: exit $code: $(cat "$tmp/err.txt")"

# swz path checks robot, SRDF and branch against its own arguments.
o="$tmp/o"
"$swz" run "${grid[@]}" --out "$o" > /dev/null || fail "run into $o"
path_refused() {  # what, expected message (regex after "swz: error: "), path arguments...
  local what="$1" expected="$2"
  shift 2
  "$swz" path "$@" --results "$o" --from 0,0,0.7 --to 1,1,0.8 > /dev/null 2> "$tmp/err.txt"
  local code=$?
  [ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && grep -q "^swz: error: $expected" "$tmp/err.txt" \
    && pass || fail "path, $what: exit $code: $(cat "$tmp/err.txt")"
}
path_refused "another branch" "$o/summary.json: the run is not of robots/3rrs_iztech.urdf in branch in: its branch is 'out', not 'in'$" --branch in
path_refused "another robot" "$o/summary.json: the run is not of robots/3rrs_iztech_mesh.urdf in branch out: its robot's URDF differs" robots/3rrs_iztech_mesh.urdf
cp robots/3rrs_iztech.srdf "$tmp/edited.srdf"
echo "<!-- edited -->" >> "$tmp/edited.srdf"
path_refused "another SRDF" "$o/summary.json: the run is not of robots/3rrs_iztech.urdf in branch out: its SRDF differs" --srdf "$tmp/edited.srdf"
"$swz" path --results "$o" --from 0,0,0.7 --to 1,1,0.8 > /dev/null && pass || fail "path on its own run"
# A tool does not list its files while a swz command holds the folder (flock on it, as output_lock.h).
flock "$o" $py tools/plot_swz.py "$o" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^plot_swz.py: $o: a swz command is writing into it (see its .swz.lock): try again when it ends$" "$tmp/err.txt" \
  && ! grep -q swz_fig5 "$o/summary.json" && [ ! -e "$o/swz_fig5.png" ] && pass || fail "plot_swz.py into a locked folder: exit $code: $(cat "$tmp/err.txt")"

# The plotting tools: a boundary of another branch copied in, a boundary table of another boundary, a
# robot edited since the run.
"$swz" boundary "${grid[@]}" --directions 24 --branch in --out "$tmp/b_in" > /dev/null || fail "boundary --branch in"
"$swz" boundary "${grid[@]}" --directions 24 --out "$o" > /dev/null || fail "boundary into $o"
mkdir "$tmp/mixed" && cp "$o/slices.csv" "$o/summary.json" "$tmp/mixed/" \
  && cp "$tmp/b_in/boundary.csv" "$tmp/b_in/boundary_slices.csv" "$tmp/b_in/boundary_summary.json" "$tmp/mixed/"
$py tools/plot_swz.py "$tmp/mixed" --polar 0.8 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^plot_swz.py: $tmp/mixed/boundary_summary.json: its branch is 'in', the run's (summary.json) 'out': another run's boundary$" "$tmp/err.txt" \
  && pass || fail "plot_swz.py --polar with another run's boundary: exit $code: $(cat "$tmp/err.txt")"
cp "$tmp/b_in/boundary.csv" "$o/boundary.csv"
$py tools/plot_boundary.py "$o" --z 0.8 > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^plot_boundary.py: $o/boundary.csv: not the table of $o/boundary_summary.json" "$tmp/err.txt" \
  && pass || fail "plot_boundary.py with another boundary's table: exit $code: $(cat "$tmp/err.txt")"
cp robots/3rrs_iztech.urdf robots/3rrs_iztech.srdf "$tmp/"
"$swz" run "$tmp/3rrs_iztech.urdf" "${grid[@]}" --out "$tmp/e" > /dev/null || fail "run of a copied robot"
echo "<!-- edited -->" >> "$tmp/3rrs_iztech.urdf"
$py tools/plot_limiting_poses.py "$tmp/e" --swz "$swz" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && grep -q "^plot_limiting_poses.py: $tmp/3rrs_iztech.urdf: changed since the run in $tmp/e" "$tmp/err.txt" \
  && [ ! -e "$tmp/e/limiting_s1.png" ] && pass || fail "plot_limiting_poses.py, robot edited: exit $code: $(cat "$tmp/err.txt")"

# Never a file outside the folder, nor one no summary lists; an older summary (no "files") counts as
# listing its table.
echo "keep" > "$tmp/outside.txt"
$py - "$o/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["files"] += ["../outside.txt", "/etc/hostname", ".."]
open(sys.argv[1], "w").write(json.dumps(s, indent=2) + "\n")
PY
"$swz" run "${grid[@]}" --out "$o" > /dev/null 2>&1 && [ -f "$tmp/outside.txt" ] && pass \
  || fail "a listed path outside the folder was removed"
$py - "$o/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); del s["files"]
open(sys.argv[1], "w").write(json.dumps(s, indent=2) + "\n")
PY
"$swz" run "${grid[@]}" --csv "$tmp/elsewhere.csv" --out "$o" > /dev/null 2>&1 && [ ! -e "$o/slices.csv" ] \
  && [ -f "$o/boundary.csv" ] && pass || fail "an older summary's slices.csv stayed (or the same-branch boundary went)"

# summary.json: the new fields, and numbers without float noise (12 significant digits at most).
$py - "$r/summary.json" <<'PY' && pass || fail "summary.json fields and numbers"
import json, sys
text = open(sys.argv[1]).read()
s = json.loads(text)
assert s["swz_version"].startswith("swz ") and "(git " in s["swz_version"], s["swz_version"]
assert " run --z-min 0.6 " in s["command_line"] and "--branch in --csv - --out" in s["command_line"], s["command_line"]
robot = s["robot"]
assert len(robot["urdf_fnv1a64"]) == 16 and len(robot["srdf_fnv1a64"]) == 16, robot
assert robot["srdf_file"] == "robots/3rrs_iztech.srdf" and robot["meshes_fnv1a64"] == "", robot
assert '"a": 0.55,' in text and '"azimuth_deg": 120.0,' in text, "float noise in the dimensions or azimuths"
def numbers(j):
    if isinstance(j, dict):
        for v in j.values(): yield from numbers(v)
    elif isinstance(j, list):
        for v in j: yield from numbers(v)
    elif isinstance(j, float):
        yield j
for x in numbers(s):
    digits = repr(x).lower().split("e")[0].replace("-", "").replace(".", "").strip("0")
    assert len(digits) <= 12, (x, "more than 12 significant digits")
    assert x == 0 or abs(x) >= 1e-12, (x, "noise below 1e-12")
assert "volume_rad2_m" not in text and "per_slice_ms" not in text and "per_slice_s" in text
PY
report run_folder
