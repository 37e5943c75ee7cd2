#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Interrupt and resume of `swz run` (issue 7), end to end: a run stopped by SIGINT, SIGTERM or the
# deterministic --stop-after-slices hook keeps its finished slices in a table marked partial (never a
# slices.csv), exits 130 / 143, and `swz run --resume DIR` then produces a slices.csv byte-identical to an
# uninterrupted run's. Resume refuses (exit 2, one line) a folder without a resumable run, a changed robot,
# changed options, a corrupt state file. The long-run guard refuses a run estimated above the limit.
# Usage: resume_test.sh PATH/TO/swz   (run from the repository root)
set -u
swz="$1"
source "$(dirname "$0")/test_lib.sh"

# A copy of the robot, so that the test can edit it.
cp robots/3rrs_iztech.urdf robots/3rrs_iztech.srdf "$tmp/"
robot="$tmp/3rrs_iztech.urdf"
grid=(--z-min 0.3 --z-max 1.2 --z-step 3mm --angle-step 0.5)   # 301 slices, about a second on one thread

"$swz" run "$robot" "${grid[@]}" --out "$tmp/reference" > /dev/null 2>&1 || fail "reference run"
slices=$(($(wc -l < "$tmp/reference/slices.csv") - 1))
check "reference has 301 slices" '[ "$slices" -eq 301 ]'

# The partial marking of folder $1 after a stop: no slices.csv, a partial table whose rows are rows of the
# reference table, summary.partial.json with complete false and as many slices done as the table has rows.
check_partial() {
  local dir="$1" what="$2"
  check "$what: no slices.csv" '[ ! -e "$dir/slices.csv" ]'
  check "$what: partial table and state" '[ -s "$dir/slices.partial.csv" ] && [ -s "$dir/slices.partial.jsonl" ]'
  python3 - "$dir" "$tmp/reference/slices.csv" <<'PY' && pass || fail "$what: partial table / summary.partial.json"
import json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.partial.json"))
rows = open(d + "/slices.partial.csv").read().splitlines()
ref = open(sys.argv[2]).read().splitlines()
assert s["complete"] is False and s["slices_total"] == 301, s
assert s["slices_done"] == len(rows) - 1 and 0 < s["slices_done"] < 301, (s["slices_done"], len(rows))
assert rows[0] == ref[0] and set(rows[1:]) <= set(ref[1:]), "partial rows differ from the reference"
assert s["resume"]["arguments"]["z_step"] == "3mm" and s["resume"]["urdf_fnv1a64"]
PY
}
# Resume folder $1 to completion and compare with the reference.
check_resumed() {
  local dir="$1" what="$2"
  "$swz" run --resume "$dir" > /dev/null 2> "$tmp/resume.err"
  local rc=$?  # before the message's $(cat ...), which would reset $?
  check "$what: resume exit code 0, got $rc ($(cat "$tmp/resume.err"))" '[ "$rc" -eq 0 ]'
  check "$what: resumed table identical to the uninterrupted one" 'cmp -s "$dir/slices.csv" "$tmp/reference/slices.csv"'
  check "$what: partial files removed" \
    '[ ! -e "$dir/slices.partial.csv" ] && [ ! -e "$dir/slices.partial.jsonl" ] && [ ! -e "$dir/summary.partial.json" ]'
  python3 - "$dir/summary.json" "$tmp/reference/summary.json" <<'PY' && pass || fail "$what: summary.json differs beyond timings"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert a["complete"] is True
assert " run " in a["command_line"] and "--resume" not in a["command_line"], a["command_line"]  # the first
for key in ("timings", "table", "command_line"):
    a.pop(key); b.pop(key)
assert a == b, [k for k in a if a[k] != b.get(k)]
PY
}

# --- deterministic stop (--stop-after-slices), on one thread -------------------------------------------
"$swz" run "$robot" "${grid[@]}" --threads 1 --stop-after-slices 7 --out "$tmp/hook" > /dev/null 2> "$tmp/hook.err"
check "stop hook exit code 130" '[ $? -eq 130 ]'
check "stop hook: one line on stderr naming --resume" '[ "$(wc -l < "$tmp/hook.err")" -eq 1 ] && grep -q -- "--resume $tmp/hook" "$tmp/hook.err"'
check_partial "$tmp/hook" "stop hook"
# Slices are computed in blocks of 3 here (8 mm of heave: swz_run.h), always whole: the estimate's 6
# timed slices bring their blocks (16 slices: the last block has one), then the stop after 7 more
# finishes the third block: exactly 16 + 9 = 25 on one thread.
check "stop hook: 25 slices kept" '[ "$(wc -l < "$tmp/hook/slices.partial.jsonl")" -eq 25 ]'
# Resume, interrupted again, then to the end: a resumed run can itself be resumed.
"$swz" run --resume "$tmp/hook" --threads 1 --stop-after-slices 50 > /dev/null 2>&1
check "second stop exit code 130" '[ $? -eq 130 ]'
# 25, then 6 more timed slices with their blocks (18), then 50 rounded up to whole blocks (51).
check "second stop: 25 + 18 + 51 slices kept" '[ "$(wc -l < "$tmp/hook/slices.partial.jsonl")" -eq 94 ]'
check_partial "$tmp/hook" "second stop"
# A last state line cut short (a kill while it was written) is dropped, not an error.
head -c -40 "$tmp/hook/slices.partial.jsonl" > "$tmp/cut" && cat "$tmp/cut" > "$tmp/hook/slices.partial.jsonl"
check_resumed "$tmp/hook" "stop hook"

# --- a stop during the cylinders' proof (issue 37): every slice kept as a partial run, exit 130 ---------
# The estimate keeps 16 slices; the stop comes with the last of the other 285, so the run itself is done.
"$swz" run "$robot" "${grid[@]}" --threads 1 --stop-after-slices 285 --out "$tmp/cyl" > /dev/null 2> "$tmp/cyl.err"
check "stop in the cylinder proof: exit code 130" '[ $? -eq 130 ]'
check "stop in the cylinder proof: no slices.csv, 301 slices kept" \
  '[ ! -e "$tmp/cyl/slices.csv" ] && [ "$(wc -l < "$tmp/cyl/slices.partial.jsonl")" -eq 301 ]'
check_resumed "$tmp/cyl" "stop in the cylinder proof"

# --- real signals, sent while the run is in progress ----------------------------------------------------
for sig in INT TERM; do
  dir="$tmp/sig$sig"
  "$swz" run "$robot" "${grid[@]}" --threads 1 --out "$dir" > /dev/null 2> "$tmp/sig.err" &
  pid=$!
  for _ in $(seq 1 3000); do   # until 20 slices are kept (6 of them from the estimate), at most 300 s
    [ -f "$dir/slices.partial.jsonl" ] && [ "$(wc -l < "$dir/slices.partial.jsonl")" -ge 20 ] && break
    sleep 0.1
  done
  kill -"$sig" "$pid"
  wait "$pid"
  code=$?
  expected=$([ "$sig" = INT ] && echo 130 || echo 143)
  check "SIG$sig: exit code $expected (got $code)" '[ "$code" -eq "$expected" ]'
  check "SIG$sig: one line on stderr" '[ "$(wc -l < "$tmp/sig.err")" -eq 1 ] && grep -q "interrupted by SIG$sig" "$tmp/sig.err"'
  check_partial "$dir" "SIG$sig"
  check_resumed "$dir" "SIG$sig"
done

# --- refusals: exit 2, one line, nothing changed -----------------------------------------------------------
refuse() {  # refuse WHAT PATTERN ARGS...: exit code 2 and one line on stderr matching PATTERN
  local what="$1" pattern="$2"
  shift 2
  "$swz" "$@" > /dev/null 2> "$tmp/refuse.err"
  local code=$?
  check "$what: exit code 2 (got $code)" '[ "$code" -eq 2 ]'
  check "$what: one line matching '$pattern' ($(head -c 300 "$tmp/refuse.err"))" \
    '[ "$(wc -l < "$tmp/refuse.err")" -eq 1 ] && grep -q -- "$pattern" "$tmp/refuse.err"'
}
mkdir -p "$tmp/empty"
refuse "resume an empty folder" "no resumable run" run --resume "$tmp/empty"
refuse "resume a missing folder" "no resumable run" run --resume "$tmp/nowhere"
refuse "resume a complete run" "no resumable run" run --resume "$tmp/reference"
"$swz" run "$robot" "${grid[@]}" --threads 1 --stop-after-slices 3 --out "$tmp/p" > /dev/null 2>&1
cp -r "$tmp/p" "$tmp/p_saved"
refuse "resume with a table option" "--z-step cannot be given" run --resume "$tmp/p" --z-step 1mm
refuse "resume with another robot" "robot cannot be given" run "$robot" --resume "$tmp/p"
echo "<!-- edited -->" >> "$tmp/3rrs_iztech.srdf"
refuse "resume after the SRDF changed" "SRDF .* changed" run --resume "$tmp/p"
cp robots/3rrs_iztech.srdf "$tmp/"
echo "<!-- edited -->" >> "$robot"
refuse "resume after the URDF changed" "3rrs_iztech.urdf changed" run --resume "$tmp/p"
cp robots/3rrs_iztech.urdf "$tmp/"
check "refusals leave the folder as it was" 'diff -r "$tmp/p" "$tmp/p_saved" > /dev/null'
# Every state line carries a checksum of its content and of the run (run_state.h): an edit that still
# parses (r_s3 set to 1 rad, the issue's case), a line of another run, a line without its checksum are
# refused in one line naming the file and line, and nothing is written.
python3 - "$tmp/p/slices.partial.jsonl" << 'EOF_PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
record = json.loads(lines[1])
record["s3"]["radius_rad"] = 1.0
lines[1] = json.dumps(record, separators=(",", ":"), sort_keys=True)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
EOF_PY
cp -r "$tmp/p" "$tmp/p_edited"
refuse "resume an edited state line" "slices.partial.jsonl:2: checksum mismatch" run --resume "$tmp/p"
check "the refused resume writes nothing" 'diff -r "$tmp/p" "$tmp/p_edited" > /dev/null'
rm -r "$tmp/p" && cp -r "$tmp/p_saved" "$tmp/p"
# The same edit with its checksum recomputed (as run_state.h defines it): the invariants refuse it.
python3 - "$tmp/p" << 'EOF_PY'
import json, sys
def compact(j): return json.dumps(j, separators=(",", ":"), sort_keys=True, ensure_ascii=False)
def fnv1a64(text):
    h = 14695981039346656037
    for byte in text.encode():
        h = ((h ^ byte) * 1099511628211) % 2**64
    return "%016x" % h
run_id = fnv1a64(compact(json.load(open(sys.argv[1] + "/summary.partial.json"))["resume"]))
path = sys.argv[1] + "/slices.partial.jsonl"
lines = open(path).read().splitlines()
record = json.loads(lines[1])
del record["check"]
assert fnv1a64(run_id + "\n" + compact(record)) == json.loads(lines[1])["check"], "checksum rule"
record["s3"]["radius_rad"] = record["s3"]["upper_rad"] = 1.0
record["check"] = fnv1a64(run_id + "\n" + compact(record))
lines[1] = compact(record)
open(path, "w").write("\n".join(lines) + "\n")
EOF_PY
check "the test recomputes the writer's checksum" '[ $? -eq 0 ]'
refuse "resume a re-signed r_s3 above r_s2" "slices.partial.jsonl:2: bad slice record (radii not nested" run --resume "$tmp/p"
"$swz" run "$robot" --z-min 0.3 --z-max 1.2 --z-step 3mm --angle-step 1deg --threads 1 --stop-after-slices 3 \
  --out "$tmp/other" > /dev/null 2>&1
check "another run stopped (exit 130)" '[ $? -eq 130 ] && [ -s "$tmp/other/slices.partial.jsonl" ]'
{ sed -n 1p "$tmp/other/slices.partial.jsonl" && sed 1d "$tmp/p/slices.partial.jsonl"; } > "$tmp/mixed"
cp "$tmp/mixed" "$tmp/p/slices.partial.jsonl"
refuse "resume a line of another run" "slices.partial.jsonl:1: checksum mismatch" run --resume "$tmp/p"
rm -r "$tmp/p" && cp -r "$tmp/p_saved" "$tmp/p"
sed -i '2s/.*/{"index": 1, "z_m": "x"}/' "$tmp/p/slices.partial.jsonl"
refuse "resume a line without checksum" "slices.partial.jsonl:2: no checksum" run --resume "$tmp/p"
check "refused resumes leave the folder's table unwritten" '[ ! -e "$tmp/p/slices.csv" ]'

# --- a collision mesh edited between stop and resume (issue 37) ------------------------------------------
# The mesh robot's meshes resolve as package://swz/meshes/...: a copy in a folder named swz, so that the
# test may edit one.
mkdir -p "$tmp/swz/robots"
cp robots/3rrs_iztech_mesh.urdf robots/3rrs_iztech_mesh.srdf "$tmp/swz/robots/"
cp -r meshes "$tmp/swz/"
"$swz" run "$tmp/swz/robots/3rrs_iztech_mesh.urdf" --z-min 0.1 --z-max 0.4 --z-step 1mm --no-cylinders \
  --threads 1 --stop-after-slices 3 --out "$tmp/mesh_run" > /dev/null 2>&1
check "mesh robot stop exit code 130" '[ $? -eq 130 ]'
python3 - "$tmp/swz/meshes/gearbox.stl" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
scaled = re.sub(r"vertex\s+(\S+)\s+(\S+)\s+(\S+)",
                lambda m: "vertex %.9g %.9g %.9g" % tuple(1.6 * float(v) for v in m.groups()), text)
assert scaled != text, "gearbox.stl is no ASCII STL any more"
open(sys.argv[1], "w").write(scaled)
PY
refuse "resume after a collision mesh changed" "a collision mesh of .* changed since the run" run --resume "$tmp/mesh_run"
check "the refused mesh resume writes no table" '[ ! -e "$tmp/mesh_run/slices.csv" ]'

# --- long-run guard ------------------------------------------------------------------------------------
refuse "estimate above the limit" "give --yes to run it anyway" run "$robot" "${grid[@]}" --max-estimate 1e-9 --out "$tmp/guard"
check "estimate refusal writes nothing" '[ ! -e "$tmp/guard" ]'
"$swz" run "$robot" --z-min 0.3 --z-max 1.2 --z-step 0.1 --angle-step 0.5 --max-estimate 1e-9 --yes --out "$tmp/guard" > /dev/null 2>&1
check "--yes runs it" '[ $? -eq 0 ] && [ -s "$tmp/guard/slices.csv" ]'

# --- another design (issue 38): rows at the parametrisation boundary, once refused by their own resume -
"$swz" design --a 0.25 --out "$tmp/design/d.urdf" > /dev/null 2>&1 || fail "swz design --a 0.25"
dgrid=(--z-min 0 --z-max 0.3 --z-step 3mm --no-cylinders --threads 1)   # 101 slices, blocks of 3
"$swz" run "$tmp/design/d.urdf" "${dgrid[@]}" --out "$tmp/design_ref" > /dev/null 2>&1 || fail "design reference run"
"$swz" run "$tmp/design/d.urdf" "${dgrid[@]}" --stop-after-slices 7 --out "$tmp/design_stop" > /dev/null 2>&1
check "design: stopped with exit 130" '[ $? -eq 130 ]'
"$swz" run --resume "$tmp/design_stop" > "$tmp/design_resume.out" 2>&1
rc=$?
check "design: resume finishes ($(tail -c 300 "$tmp/design_resume.out"))" '[ $rc -eq 0 ]'
check "design: resumed table identical to the uninterrupted one" \
  'cmp -s "$tmp/design_stop/slices.csv" "$tmp/design_ref/slices.csv"'

echo "resume_test: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
