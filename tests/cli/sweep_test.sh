#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# swz sweep end to end: identical tables on threads, mpirun -n 1 and -n 3; resume after a stop, a kill
# and a truncated journal line without recomputing finished designs; invalid-design rows; bad specs.
# Usage: sweep_test.sh PATH/TO/swz WITH_MPI(0|1)   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
with_mpi="${2:-0}"
root=$(pwd)
same_tables() { cmp -s "$1/designs.csv" "$2/designs.csv" && cmp -s "$1/curves.csv" "$2/curves.csv"; }
records() { tail -n +2 "$1/journal.jsonl" | grep -c '"design_id"'; }
unique_ids() { python3 -c "
import json,sys; ids=[json.loads(l)['design_id'] for l in open(sys.argv[1]).read().splitlines()[1:]]
assert len(ids)==len(set(ids))==int(sys.argv[2]), ids" "$1/journal.jsonl" "$2"; }

# OpenMPI as root (CI) and in containers: allowed, shared memory without CMA, no network probing.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
# OpenMPI's own allocations are not freed at exit; LeakSanitizer (SWZ_SANITIZE builds) would report them.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"

# The spec, beside the test's folder; the robot path is relative to the spec file.
robot_rel=$(python3 -c "import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))" "$root/robots/3rrs_iztech.urdf" "$tmp")
spec="$tmp/spec.json"
cat > "$spec" <<EOF
{"robot": "$robot_rel", "samples": 8, "seed": 7,
 "parameters": {"a_m": {"range": [0.45, 0.65]}, "b_m": {"range": [0.45, 0.65]},
                "l_m": {"range": [0.6, 0.8]}, "r_m": {"range": [0.65, 0.85]}},
 "resolution": {"z_min_m": 0.2, "z_step_m": 0.05, "angle_step_deg": 2, "block_heave_m": 0.1}, "cylinder_height_m": 0.2}
EOF

# --- threads -----------------------------------------------------------------------------------------
"$swz" sweep "$spec" --out "$tmp/ref" > "$tmp/ref.txt" 2>&1 || fail "sweep exit code: $(cat "$tmp/ref.txt")"
[ -f "$tmp/ref/designs.csv" ] && [ -f "$tmp/ref/curves.csv" ] && [ -f "$tmp/ref/summary.json" ] && pass \
  || fail "sweep outputs"
ls -A "$tmp/ref" | grep -q '\.tmp' && fail "temporary files left" || pass
# The design studies' defaults (tolerance, search cap; the blocks asked: 2 slices), stated in summary.json
# with the swz run flags that reproduce a row.
python3 - "$tmp/ref/summary.json" "$tmp/ref.txt" <<'PY' && pass || fail "summary.json's resolution: $(grep -A12 '"resolution"' "$tmp/ref/summary.json")"
import json, sys
r = json.load(open(sys.argv[1]))["resolution"]
assert abs(r["tolerance_deg"] - 0.1) < 1e-12 and abs(r["max_radius_deg"] - 60) < 1e-12 and r["block_heave_m"] == 0.1, r
assert r["swz_run_flags"] == "--z-min 0.2m --z-step 0.05m --angle-step 2deg --tolerance 0.1deg --max-radius 60deg --block-heave 0.1m --s1-s2-to-s3 --cover-sectors 8", r
assert r["s1_s2_to_s3"] is True and r["cover_sectors"] == 8, r
assert "bracket (tolerance) 0.1 deg, search cap 60 deg, blocks of 0.1 m" in open(sys.argv[2]).read()
assert "r_s1 and r_s2 searched as far as r_s3 needs" in open(sys.argv[2]).read()
PY
# The best design as URDF + SRDF: swz run on it with the summary's flags gives that design's curves.
best=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['best_design']['design_id'])" "$tmp/ref/summary.json")
zmax=$(python3 -c "
import csv, sys; print(max(float(r['z_m']) for r in csv.DictReader(open(sys.argv[1])) if r['design_id'] == sys.argv[2]))" \
  "$tmp/ref/curves.csv" "$best")
read -r -a run_flags < <(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['resolution']['swz_run_flags'])" "$tmp/ref/summary.json")
"$swz" run "$tmp/ref/best_design/design_$best.urdf" "${run_flags[@]}" --z-max "$zmax" --threads 2 \
  --out "$tmp/best_run" > /dev/null 2>&1
check "the best design's URDF runs" '[ $? -eq 0 ] && [ -s "$tmp/ref/best_design/design_$best.srdf" ]'
python3 - "$tmp/ref/curves.csv" "$best" "$tmp/best_run/slices.csv" <<'PY' && pass || fail "best design's URDF: swz run's table differs from the sweep's curves"
import csv, sys
curves = [r for r in csv.DictReader(open(sys.argv[1])) if r["design_id"] == sys.argv[2]]
run = list(csv.DictReader(open(sys.argv[3])))
assert len(curves) == len(run) > 10, (len(curves), len(run))
for c, r in zip(curves, run):
    assert [c[k] for k in ("z_m", "r_s1_deg", "r_s2_deg", "r_s3_deg", "s3_limit")] == \
           [r[k] for k in ("z_m", "r_s1_deg", "r_s2_deg", "r_s3_deg", "s3_limit")], (c, r)
PY
# swz design --sweep DIR --id N writes the same robot (all but the comment naming the base's path).
"$swz" design --sweep "$tmp/ref" --id "$best" --out "$tmp/design_cmd/d.urdf" > /dev/null 2>&1
check "swz design --sweep --id writes the sweep's best design" \
  '[ $? -eq 0 ] && cmp -s <(tail -n +3 "$tmp/design_cmd/d.urdf") <(tail -n +3 "$tmp/ref/best_design/design_$best.urdf") && cmp -s "$tmp/design_cmd/d.srdf" "$tmp/ref/best_design/design_$best.srdf"'
# The summary prints the swz design command of the best design, then of every Pareto design; each runs.
python3 - "$tmp/ref.txt" "$tmp/ref/summary.json" <<'PY' && pass || fail "the printed swz design commands: $(grep -A12 'to write a design' "$tmp/ref.txt")"
import json, re, sys
ids = [int(m) for m in re.findall(r"^    swz design --sweep \S+ --id (\d+) --out design_\1\.urdf$", open(sys.argv[1]).read(), re.M)]
s = json.load(open(sys.argv[2]))
best, front = s["best_design"]["design_id"], s["pareto_design_ids"]
assert ids[0] == best and sorted(set(ids)) == sorted(set([best] + front)) and len(ids) == len(set(ids)), (ids, best, front)
PY
mkdir -p "$tmp/printed"
grep '^    swz design --sweep' "$tmp/ref.txt" | while read -r _ rest; do
  (cd "$tmp/printed" && eval "\"$swz\" $rest" > /dev/null 2>&1) || echo "failed: swz $rest"
done > "$tmp/printed.txt"
check "every printed swz design command writes its URDF + SRDF" \
  '[ ! -s "$tmp/printed.txt" ] && [ "$(ls "$tmp/printed"/design_*.urdf | wc -l)" -eq "$(grep -c "^    swz design --sweep" "$tmp/ref.txt")" ] && [ "$(ls "$tmp/printed"/design_*.srdf | wc -l)" -ge 1 ]'
python3 - "$tmp/ref" <<'PY' && pass || fail "designs.csv / curves.csv content"
import csv, sys
d = list(csv.DictReader(open(sys.argv[1] + "/designs.csv")))
c = list(csv.DictReader(open(sys.argv[1] + "/curves.csv")))
assert [int(r["design_id"]) for r in d] == list(range(8))
for key in ("a_m", "b_m", "l_m", "r_m", "swz_volume_deg2_m", "cylinder_radius_deg", "cylinder_height_m",
            "radius_at_height_deg", "pareto", "status", "reason"):
    assert key in d[0], key
# Latin hypercube: one design per eighth of each range.
for key, lo, hi in (("a_m", 0.45, 0.65), ("b_m", 0.45, 0.65), ("l_m", 0.6, 0.8), ("r_m", 0.65, 0.85)):
    assert sorted(int((float(r[key]) - lo) / (hi - lo) * 8) for r in d) == list(range(8)), key
assert all(r["status"] == "ok" for r in d)
front = [r for r in d if r["pareto"] == "1"]
assert front
for r in d:  # no design on the front is dominated; every other one is dominated by one on it
    rad, h = float(r["cylinder_radius_deg"]), float(r["cylinder_height_m"])
    dom = [f for f in d if float(f["cylinder_radius_deg"]) >= rad and float(f["cylinder_height_m"]) >= h
           and (float(f["cylinder_radius_deg"]) > rad or float(f["cylinder_height_m"]) > h)]
    assert (r["pareto"] == "1") == (not dom), r["design_id"]
for r in d:  # the summary figures come from the design's own curve
    rows = [x for x in c if x["design_id"] == r["design_id"]]
    assert len(rows) == int(r["slices"])
    zmin, zmax, rad = float(r["cylinder_z_min_m"]), float(r["cylinder_z_max_m"]), float(r["cylinder_radius_deg"])
    inside = [float(x["r_s3_deg"]) for x in rows if zmin - 1e-9 <= float(x["z_m"]) <= zmax + 1e-9]
    assert min(inside) >= rad - 1e-6
    assert abs(max(float(x["r_s3_deg"]) for x in rows) - float(r["max_r_s3_deg"])) < 1e-6
    assert float(r["radius_at_height_height_m"]) >= 0.2 - 1e-9
    zs = [float(x["z_m"]) for x in rows]
    assert abs(zs[0] - 0.2) < 1e-9 and zs[-1] <= float(r["l_m"]) + float(r["r_m"]) + 1e-9
PY

"$swz" sweep "$spec" --threads 1 --out "$tmp/t1" > /dev/null 2>&1 || fail "--threads 1 exit code"
same_tables "$tmp/ref" "$tmp/t1" && pass || fail "--threads 1 changes the tables"

# --- MPI ---------------------------------------------------------------------------------------------
if [ "$with_mpi" = 1 ]; then
  mpirun -n 1 "$swz" sweep "$spec" --out "$tmp/n1" > "$tmp/n1.txt" 2>&1 || fail "mpirun -n 1: $(cat "$tmp/n1.txt")"
  same_tables "$tmp/ref" "$tmp/n1" && pass || fail "mpirun -n 1 changes the tables"
  mpirun -n 3 --oversubscribe "$swz" sweep "$spec" --out "$tmp/n3" > "$tmp/n3.txt" 2>&1 \
    || fail "mpirun -n 3: $(cat "$tmp/n3.txt")"
  same_tables "$tmp/ref" "$tmp/n3" && pass || fail "mpirun -n 3 changes the tables"
  grep -q "3 ranks" "$tmp/n3.txt" && pass || fail "mpirun -n 3 did not run on 3 ranks: $(cat "$tmp/n3.txt")"
  ranks=$(grep -o '"rank":[0-9]*' "$tmp/n3/journal.jsonl" | sort -u | wc -l)
  [ "$ranks" -ge 2 ] && pass || fail "designs were not shared out over the ranks ($ranks rank(s) in the journal)"
  # Stopped under MPI, finished on threads.
  mpirun -n 3 --oversubscribe "$swz" sweep "$spec" --out "$tmp/mix" --max-designs 3 > /dev/null 2>&1
  [ $? -eq 3 ] && [ "$(records "$tmp/mix")" -eq 3 ] && pass || fail "mpirun --max-designs 3"
  "$swz" sweep "$spec" --out "$tmp/mix" > /dev/null 2>&1 && same_tables "$tmp/ref" "$tmp/mix" && unique_ids "$tmp/mix" 8 \
    && pass || fail "an MPI sweep resumed on threads"
fi

# --- resume ------------------------------------------------------------------------------------------
"$swz" sweep "$spec" --out "$tmp/res" --max-designs 3 > "$tmp/res1.txt" 2>&1
[ $? -eq 3 ] && pass || fail "--max-designs: exit 3 expected"
[ "$(records "$tmp/res")" -eq 3 ] && [ ! -e "$tmp/res/designs.csv" ] && pass || fail "a stopped sweep: 3 records, no tables"
head -4 "$tmp/res/journal.jsonl" > "$tmp/res_before.txt"
"$swz" sweep "$spec" --out "$tmp/res" > "$tmp/res2.txt" 2>&1 || fail "resume exit code"
grep -q "3 already in" "$tmp/res2.txt" && pass || fail "resume did not find the 3 designs: $(cat "$tmp/res2.txt")"
same_tables "$tmp/ref" "$tmp/res" && pass || fail "resumed tables differ"
unique_ids "$tmp/res" 8 && pass || fail "resume recomputed finished designs"
head -4 "$tmp/res/journal.jsonl" | cmp -s - "$tmp/res_before.txt" && pass || fail "resume rewrote journal lines"
python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['timings']['this_run_designs']==5" \
  "$tmp/res/summary.json" && pass || fail "resume computed other than the 5 missing designs"
# Nothing left to do: the tables are rewritten from the journal alone.
"$swz" sweep "$spec" --out "$tmp/res" --resume > /dev/null 2>&1 && same_tables "$tmp/ref" "$tmp/res" && pass \
  || fail "--resume of a finished sweep"

# A kill mid-write leaves a truncated last line: dropped on resume.
"$swz" sweep "$spec" --out "$tmp/cut" --max-designs 2 > /dev/null 2>&1
printf '{"design_id": 5, "curve": [[0.2' >> "$tmp/cut/journal.jsonl"
"$swz" sweep "$spec" --out "$tmp/cut" > "$tmp/cut.txt" 2>&1 && same_tables "$tmp/ref" "$tmp/cut" && unique_ids "$tmp/cut" 8 \
  && pass || fail "resume after a truncated journal line: $(cat "$tmp/cut.txt")"
# Durable journal: each design's line is on disk (fdatasync) before the next is recorded (where strace
# can trace: the header and each of 2 designs, at least 3 calls).
if strace -f -qq -e trace=fdatasync true > /dev/null 2>&1; then
  strace -f -qq -e trace=fdatasync -o "$tmp/strace.txt" "$swz" sweep "$spec" --threads 1 --max-designs 2 \
    --out "$tmp/sync" > /dev/null 2>&1
  [ "$(grep -c "fdatasync(" "$tmp/strace.txt")" -ge 3 ] && pass || fail "the journal's lines are not fdatasync'd: $(cat "$tmp/strace.txt")"
else
  echo "sweep: strace cannot trace here: the fdatasync check is skipped"
fi
# An edited record (a value that still parses) is refused on resume: one line naming the file and line,
# exit 2, the journal left as it was and no tables written.
"$swz" sweep "$spec" --out "$tmp/edit" --max-designs 2 > /dev/null 2>&1
python3 - "$tmp/edit/journal.jsonl" << 'EOF_PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
record = json.loads(lines[2])
record["design_id"] = 7
lines[2] = json.dumps(record, separators=(",", ":"), sort_keys=True)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
EOF_PY
cp "$tmp/edit/journal.jsonl" "$tmp/edit_journal"
"$swz" sweep "$spec" --out "$tmp/edit" > /dev/null 2> "$tmp/edit.err"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/edit.err")" -eq 1 ] && grep -q "edit/journal.jsonl:3: checksum mismatch" "$tmp/edit.err" \
  && cmp -s "$tmp/edit/journal.jsonl" "$tmp/edit_journal" && [ ! -e "$tmp/edit/designs.csv" ] && pass \
  || fail "an edited journal record (exit $code): $(cat "$tmp/edit.err")"
# Waits until sweep $1 (pid) has journaled 2 designs into folder $2, then pauses it (SIGSTOP); true when
# it is paused midway (fewer than all 8 journaled), so that the signal that follows tests something.
pause_midway() {
  for _ in $(seq 1 1500); do
    [ -f "$2/journal.jsonl" ] && [ "$(wc -l < "$2/journal.jsonl")" -ge 2 ] && break
    sleep 0.02
  done
  kill -STOP "$1" 2> /dev/null
  [ -f "$2/journal.jsonl" ] && [ "$(records "$2")" -lt 8 ]
}
# A kill -9 midway.
"$swz" sweep "$spec" --out "$tmp/kill" --threads 1 > /dev/null 2>&1 &
pid=$!
pause_midway "$pid" "$tmp/kill" && pass || fail "kill -9: the sweep was not caught midway ($(records "$tmp/kill") of 8)"
exec 3>&2 2> /dev/null  # no "Killed" notice from the shell
kill -9 "$pid"
wait "$pid"
code=$?
exec 2>&3 3>&-
echo "sweep_test: killed with $(records "$tmp/kill") of 8 designs journaled"
[ "$code" -eq 137 ] && pass || fail "kill -9: exit $code, expected 137"
"$swz" sweep "$spec" --out "$tmp/kill" > /dev/null 2>&1 && same_tables "$tmp/ref" "$tmp/kill" && unique_ids "$tmp/kill" 8 \
  && pass || fail "resume after kill -9"
# SIGINT, and SIGTERM (issue 37: it used to kill the sweep at once), midway: the designs in flight stop
# unjournaled, exit 130 / 143, then resume. (A background job of a script starts with SIGINT ignored, which
# swz keeps; env gives it the default disposition, as in a terminal.)
for sig in INT TERM; do
  dir="$tmp/sig$sig"
  expected=$([ "$sig" = INT ] && echo 130 || echo 143)
  env --default-signal=INT "$swz" sweep "$spec" --out "$dir" --threads 1 > "$dir.txt" 2>&1 &
  pid=$!
  pause_midway "$pid" "$dir" && pass || fail "SIG$sig: the sweep was not caught midway ($(records "$dir") of 8)"
  kill -"$sig" "$pid" 2> /dev/null
  kill -CONT "$pid" 2> /dev/null
  wait "$pid"
  code=$?
  echo "sweep_test: SIG$sig gave exit $code with $(records "$dir") of 8 designs journaled"
  [ $code -eq "$expected" ] && grep -q "run the same command again" "$dir.txt" && [ "$(records "$dir")" -lt 8 ] \
    && pass || fail "SIG$sig: exit $code, expected $expected: $(cat "$dir.txt")"
  "$swz" sweep "$spec" --out "$dir" > /dev/null 2>&1 && same_tables "$tmp/ref" "$dir" && unique_ids "$dir" 8 \
    && pass || fail "resume after SIG$sig"
done

# --- invalid designs are rows ------------------------------------------------------------------------
cat > "$tmp/invalid.json" <<EOF
{"robot": "$robot_rel", "parameters": {"a_m": {"range": [0.55, 3.0], "count": 2}, "l_m": {"range": [-0.1, 0.7], "count": 2}},
 "resolution": {"z_min_m": 0.3, "z_max_m": 1.2, "z_step_m": 0.3, "angle_step_deg": 2}}
EOF
"$swz" sweep "$tmp/invalid.json" --out "$tmp/inv" > "$tmp/inv.txt" 2>&1 || fail "invalid designs: exit code $(cat "$tmp/inv.txt")"
python3 - "$tmp/inv/designs.csv" <<'PY' && pass || fail "invalid-design rows"
import csv, sys
d = list(csv.DictReader(open(sys.argv[1])))
assert [r["status"] for r in d] == ["invalid", "ok", "invalid", "invalid"], [r["status"] for r in d]
assert "l_m" in d[0]["reason"] and "must be finite and above 1e-06 m" in d[0]["reason"], d[0]["reason"]
assert "cannot be assembled" in d[3]["reason"], d[3]["reason"]
assert d[1]["reason"] == "" and float(d[1]["max_r_s3_deg"]) > 0 and d[0]["pareto"] == "0"
PY

# --- bad input: exit 2, one line naming the file and the key, nothing written -------------------------
bad() {  # bad NAME JSON EXPECTED-TEXT
  printf '%s' "$2" > "$tmp/$1.json"
  "$swz" sweep "$tmp/$1.json" --out "$tmp/bad_$1" > "$tmp/$1.out" 2> "$tmp/$1.err"
  local code=$?
  [ $code -eq 2 ] && [ "$(wc -l < "$tmp/$1.err")" -eq 1 ] && grep -q "$1.json" "$tmp/$1.err" && grep -qF "$3" "$tmp/$1.err" \
    && [ ! -e "$tmp/bad_$1" ] && pass || fail "bad spec $1: exit $code, stderr: $(cat "$tmp/$1.err")"
}
ok_res='"resolution": {"z_step_m": 0.1, "angle_step_deg": 2}'
bad range "{\"robot\": \"$robot_rel\", \"parameters\": {\"a_m\": {\"range\": [0.7, 0.5], \"count\": 2}}, $ok_res}" "key 'parameters.a_m.range'"
bad count "{\"robot\": \"$robot_rel\", \"parameters\": {\"a_m\": {\"range\": [0.5, 0.7]}}, $ok_res}" "key 'parameters.a_m.count'"
bad unknown "{\"robot\": \"$robot_rel\", \"parameters\": {\"a_m\": {\"value\": 0.5}}, \"resolution\": {\"z_stepp_m\": 0.1}}" "key 'resolution.z_stepp_m'"
bad param "{\"robot\": \"$robot_rel\", \"parameters\": {\"x_m\": {\"value\": 0.5}}, $ok_res}" "key 'parameters.x_m'"
bad step "{\"robot\": \"$robot_rel\", \"parameters\": {\"a_m\": {\"value\": 0.5}}, \"resolution\": {\"z_step_m\": 0, \"angle_step_deg\": 2}}" "key 'resolution.z_step_m'"
bad branch "{\"robot\": \"$robot_rel\", \"parameters\": {\"a_m\": {\"value\": 0.5}}, $ok_res, \"branch\": \"sideways\"}" "key 'branch'"
bad robot "{\"robot\": \"nonexistent.urdf\", \"parameters\": {\"a_m\": {\"value\": 0.5}}, $ok_res}" "nonexistent.urdf"
bad json "{\"robot\": " "not valid JSON"
bad samples "{\"robot\": \"$robot_rel\", \"samples\": 0, \"parameters\": {\"a_m\": {\"range\": [0.5, 0.7]}}, $ok_res}" "key 'samples'"
"$swz" sweep "$tmp/none.json" --out "$tmp/bad_none" > /dev/null 2> "$tmp/none.err"
[ $? -eq 2 ] && grep -q "none.json: cannot read file" "$tmp/none.err" && [ ! -e "$tmp/bad_none" ] && pass \
  || fail "missing spec: $(cat "$tmp/none.err")"
# Another spec's journal is refused, not mixed in.
"$swz" sweep "$tmp/invalid.json" --out "$tmp/ref" > /dev/null 2> "$tmp/other.err"
[ $? -eq 2 ] && grep -q "ref/journal.jsonl: journal of another spec" "$tmp/other.err" && same_tables "$tmp/ref" "$tmp/t1" \
  && pass || fail "another spec's journal: $(cat "$tmp/other.err")"
"$swz" sweep "$spec" --out "$tmp/nothing" --resume > /dev/null 2> "$tmp/noj.err"
[ $? -eq 2 ] && grep -q "no journal to resume" "$tmp/noj.err" && pass || fail "--resume without a journal"

report sweep_test
