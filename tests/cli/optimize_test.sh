#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# swz optimize end to end (issue 33), on the robots/ examples at a coarse resolution and a tiny budget:
# single-objective (CMA-ES) and multi-objective (NSGA-II, MOEA/D); the best design's URDF (its printed
# swz design command), rerun with swz run, gives the recorded cylinder; identical files on 1 and 2 threads
# and on mpirun -n 1 and -n 2; a study stopped by --max-evaluations resumes without recomputing a design
# and ends with the same files; the examples' specs are valid.
# Usage: optimize_test.sh PATH/TO/swz WITH_MPI(0|1)   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
with_mpi="${2:-0}"
root=$(pwd)
swz_abs="$(cd "$(dirname "$swz")" && pwd)/$(basename "$swz")"
tables="evaluations.csv pareto.csv convergence.csv design_commands.sh"
same_tables() { for f in $tables; do cmp -s "$1/$f" "$2/$f" || return 1; done; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"

# The examples, coarsened (10 cm, 4 deg) and with a budget of a few generations; the robot beside them.
coarse() {  # coarse EXAMPLE OUT.json [key=json ...]
  python3 - "$@" <<'PY'
import json, os, sys
spec = json.load(open(sys.argv[1]))
for name in ("robot", "srdf"):
    spec[name] = os.path.join(os.path.abspath(os.path.dirname(sys.argv[1])), spec[name])
spec["resolution"] = {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 4.0}
spec.pop("evaluations", None)
spec.update({"population": 8, "generations": 2})
for change in sys.argv[3:]:
    key, value = change.split("=", 1)
    spec[key] = json.loads(value)
json.dump(spec, open(sys.argv[2], "w"))
PY
}
coarse robots/optimize_example.json "$tmp/single.json"
coarse robots/optimize_pareto_example.json "$tmp/multi.json"
coarse robots/optimize_pareto_example.json "$tmp/moead.json" algorithm='"moead"' generations=1

# The examples as shipped: valid specs (one design computed, then the study stops, resumable: exit 3).
for example in robots/optimize_example.json robots/optimize_pareto_example.json; do
  "$swz" optimize "$example" --max-evaluations 1 --out "$tmp/example" --quiet > /dev/null 2>&1
  check "$example is a valid spec" '[ $? -eq 3 ]'
  rm -rf "$tmp/example"
done

# --- single objective --------------------------------------------------------------------------------
"$swz" optimize "$tmp/single.json" --threads 2 --out "$tmp/s2" > "$tmp/s2.txt" 2>&1 || fail "optimize: $(cat "$tmp/s2.txt")"
for f in $tables summary.json journal.jsonl; do [ -s "$tmp/s2/$f" ] || fail "missing $f"; done
python3 - "$tmp/s2" <<'PY' && pass || fail "single-objective tables"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/evaluations.csv")))
conv = list(csv.DictReader(open(d + "/convergence.csv")))
front = list(csv.DictReader(open(d + "/pareto.csv")))
s = json.load(open(d + "/summary.json"))
assert [int(r["evaluation_id"]) for r in rows] == list(range(len(rows))) and len(rows) == 24, len(rows)
for key in ("a_m", "b_m", "l_m", "r_m", "objective_cylinder_volume_deg2_m", "cylinder_radius_deg",
            "cylinder_height_m", "feasible", "pareto", "generation"):
    assert key in rows[0], key
# Every candidate within the bounds; each generation of 8 asked for.
for r in rows:
    assert 0.40 <= float(r["a_m"]) <= 0.70 and 0.60 <= float(r["r_m"]) <= 0.95, r
assert [int(r["generation"]) for r in rows] == [g for g in range(3) for _ in range(8)]
# The best: the largest cylinder volume of the feasible designs, in summary, pareto.csv and convergence.
feasible = [r for r in rows if r["feasible"] == "1"]
best = max(feasible, key=lambda r: (float(r["objective_cylinder_volume_deg2_m"]), -int(r["evaluation_id"])))
assert s["best_design"]["evaluation_id"] == int(best["evaluation_id"]), (s["best_design"], best)
assert front[0]["evaluation_id"] == best["evaluation_id"] and best["pareto"] == "1"
assert [int(r["generation"]) for r in conv] == [0, 1, 2]
running = 0
for c in conv:
    upto = [float(r["objective_cylinder_volume_deg2_m"]) for r in feasible if int(r["generation"]) <= int(c["generation"])]
    assert abs(float(c["best_cylinder_volume_deg2_m"]) - max(upto)) < 1e-6, (c, max(upto))
    assert float(c["best_cylinder_volume_deg2_m"]) >= running
    running = float(c["best_cylinder_volume_deg2_m"])
# The volume is the cylinder's: pi r^2 h in deg^2 m.
import math
r = float(best["cylinder_radius_deg"]); h = float(best["cylinder_height_m"])
assert abs(math.pi * r * r * h - float(best["objective_cylinder_volume_deg2_m"])) < 1e-3 * max(1, math.pi * r * r * h)
PY
# The goal is followed: the same study minimising the volume draws smaller cylinders after its first
# (shared) population than the maximising one.
coarse robots/optimize_example.json "$tmp/single_min.json" objectives='[{"name": "cylinder_volume", "goal": "minimize"}]'
"$swz" optimize "$tmp/single_min.json" --threads 2 --out "$tmp/smin" --quiet > /dev/null 2>&1 || fail "minimise study"
python3 - "$tmp/s2/evaluations.csv" "$tmp/smin/evaluations.csv" <<'PY' && pass || fail "maximise and minimise: the searches do not follow their goals"
import csv, sys
def later(path):
    v = [float(r["objective_cylinder_volume_deg2_m"]) for r in csv.DictReader(open(path)) if int(r["generation"]) > 0]
    return sum(v) / len(v)
assert later(sys.argv[1]) > later(sys.argv[2]), (later(sys.argv[1]), later(sys.argv[2]))
PY
# The best design's printed command writes its URDF; swz run on it gives the recorded cylinder.
grep -q "^    swz design .* --out design_[0-9]*\.urdf$" "$tmp/s2.txt" && pass || fail "no swz design command printed"
best_cmd=$(sed -n 3p "$tmp/s2/design_commands.sh")
mkdir -p "$tmp/best" && (cd "$tmp/best" && eval "\"$swz_abs\" ${best_cmd#swz }") > /dev/null 2>&1
check "the best design's swz design command writes its URDF + SRDF" '[ $? -eq 0 ] && ls "$tmp/best"/design_*.urdf > /dev/null && ls "$tmp/best"/design_*.srdf > /dev/null'
read -r best_id zmax < <(python3 -c "
import json, sys; b = json.load(open(sys.argv[1]))['best_design']
print(b['evaluation_id'], repr(b['parameters']['l_m'] + b['parameters']['r_m']))" "$tmp/s2/summary.json")
# At the design studies' defaults the spec's parser gives every study (docs/sweeps.md: a 0.1 deg bracket, a
# 60 deg search cap, 40 mm blocks, 8 first cover sectors), stated in summary.json as the sweep's are, with
# the swz run flags that reproduce a design.
python3 - "$tmp/s2/summary.json" <<'PY' && pass || fail "summary.json's resolution: $(grep -A14 '"resolution"' "$tmp/s2/summary.json")"
import json, sys
r = json.load(open(sys.argv[1]))["resolution"]
assert abs(r["tolerance_deg"] - 0.1) < 1e-12 and abs(r["max_radius_deg"] - 60) < 1e-12 and r["block_heave_m"] == 0.04, r
assert r["s1_s2_to_s3"] is True and r["cover_sectors"] == 8, r
assert r["swz_run_flags"] == "--z-min 0.2m --z-step 0.1m --angle-step 4deg --tolerance 0.1deg --max-radius 60deg --block-heave 0.04m --s1-s2-to-s3 --cover-sectors 8", r
PY
read -r -a run_flags < <(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['resolution']['swz_run_flags'])" "$tmp/s2/summary.json")
"$swz" run "$tmp/best/design_$best_id.urdf" "${run_flags[@]}" --z-max "$zmax" --out "$tmp/best_run" > /dev/null 2>&1
check "swz run on the best design's URDF" '[ $? -eq 0 ]'
python3 - "$tmp/s2/evaluations.csv" "$best_id" "$tmp/best_run/summary.json" <<'PY' && pass || fail "swz run's cylinder differs from the recorded one"
import csv, json, sys
row = [r for r in csv.DictReader(open(sys.argv[1])) if r["evaluation_id"] == sys.argv[2]][0]
c = json.load(open(sys.argv[3]))["cylinders"]["largest_volume"]
assert "%.6f" % c["slice_radius_deg"] == row["cylinder_radius_deg"], (c, row["cylinder_radius_deg"])
assert "%.6f" % c["z_min_m"] == row["cylinder_z_min_m"] and "%.6f" % c["z_max_m"] == row["cylinder_z_max_m"], (c, row)
PY

# --- threads and ranks -------------------------------------------------------------------------------
"$swz" optimize "$tmp/single.json" --threads 1 --out "$tmp/s1" --quiet > /dev/null 2>&1
check "1 thread and 2 threads: identical files" '[ $? -eq 0 ] && same_tables "$tmp/s1" "$tmp/s2"'
if [ "$with_mpi" = 1 ]; then
  timeout 300 mpirun -n 1 "$swz" optimize "$tmp/moead.json" --out "$tmp/m1" --quiet > /dev/null 2>&1
  check "mpirun -n 1" '[ $? -eq 0 ]'
  timeout 300 mpirun -n 2 "$swz" optimize "$tmp/moead.json" --out "$tmp/m2" --quiet > /dev/null 2>&1
  check "mpirun -n 2" '[ $? -eq 0 ]'
  check "mpirun -n 1 and -n 2: identical files" 'same_tables "$tmp/m1" "$tmp/m2"'
  check "mpirun -n 2: rank 1 computed designs" 'grep -q "\"rank\":1" "$tmp/m2/journal.jsonl"'
  "$swz" optimize "$tmp/moead.json" --threads 2 --out "$tmp/m0" --quiet > /dev/null 2>&1
  check "mpirun and threads: identical files" 'same_tables "$tmp/m0" "$tmp/m2"'
fi

# --- resume ------------------------------------------------------------------------------------------
"$swz" optimize "$tmp/single.json" --threads 2 --max-evaluations 11 --out "$tmp/r" --quiet > /dev/null 2>&1
check "--max-evaluations stops the study (exit 3)" '[ $? -eq 3 ] && [ ! -e "$tmp/r/evaluations.csv" ]'
check "11 designs journaled" '[ "$(tail -n +2 "$tmp/r/journal.jsonl" | wc -l)" -eq 11 ]'
# A kill or a crash mid-write leaves a torn last line (no newline): dropped and cut off on resume.
printf '{"evaluation_id":11,"generation":1,"x":["3fe3' >> "$tmp/r/journal.jsonl"
"$swz" optimize "$tmp/single.json" --threads 2 --out "$tmp/r" > "$tmp/r.txt" 2>&1
check "the study resumes (a torn last journal line dropped)" '[ $? -eq 0 ] && grep -q "11 designs already in" "$tmp/r.txt" && grep -q "24 designs evaluated, 13 new" "$tmp/r.txt"'
python3 - "$tmp/r/journal.jsonl" <<'PY' && pass || fail "a design computed twice"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]).read().splitlines()[1:]]
ids = [l["evaluation_id"] for l in lines]
xs = [tuple(l["x"]) for l in lines]
assert len(ids) == len(set(ids)) == len(set(xs)) == 24, (len(ids), len(set(xs)))
PY
check "the journal has only whole lines after the resume" '[ "$(tail -c 1 "$tmp/r/journal.jsonl" | od -An -c | tr -d " ")" = "\\n" ]'
check "resumed and uninterrupted studies: identical files" 'same_tables "$tmp/r" "$tmp/s2"'
"$swz" optimize "$tmp/single.json" --out "$tmp/r" > "$tmp/r2.txt" 2>&1
check "a finished study run again computes nothing" '[ $? -eq 0 ] && grep -q "24 designs evaluated, 0 new" "$tmp/r2.txt" && same_tables "$tmp/r" "$tmp/s2"'
# SIGTERM (Ctrl-C is ignored in a background job): the designs in flight are dropped (not journaled), exit
# 143; the same command resumes and ends
# with the same files, each design computed once.
coarse robots/optimize_example.json "$tmp/long.json" generations=8
"$swz" optimize "$tmp/long.json" --threads 2 --out "$tmp/long_ref" --quiet > /dev/null 2>&1 || fail "72-design study"
"$swz" optimize "$tmp/long.json" --threads 2 --out "$tmp/int" --quiet > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1200); do  # the first design journaled, 71 to go
  [ "$(tail -n +2 "$tmp/int/journal.jsonl" 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.02
done
kill -TERM "$pid"
wait "$pid"
code=$?
check "SIGTERM stops the study (exit 143, no tables)" '[ "$code" -eq 143 ] && [ ! -e "$tmp/int/evaluations.csv" ]'
before=$(tail -n +2 "$tmp/int/journal.jsonl" | wc -l)
"$swz" optimize "$tmp/long.json" --threads 2 --out "$tmp/int" > "$tmp/int.txt" 2>&1
check "after SIGTERM the study resumes with the same files" '[ $? -eq 0 ] && grep -q "72 designs evaluated, $((72 - before)) new" "$tmp/int.txt" && same_tables "$tmp/int" "$tmp/long_ref"'
# Durable journal: each design's line is on disk (fdatasync) before the next is recorded (where strace
# can trace: the header and each of 3 designs, at least 4 calls).
if strace -f -qq -e trace=fdatasync true > /dev/null 2>&1; then
  strace -f -qq -e trace=fdatasync -o "$tmp/strace.txt" "$swz" optimize "$tmp/single.json" --threads 1 \
    --max-evaluations 3 --out "$tmp/sync" --quiet > /dev/null 2>&1
  check "the journal's lines are fdatasync'd (header + 3 designs)" '[ "$(grep -c "fdatasync(" "$tmp/strace.txt")" -ge 4 ]'
else
  echo "optimize: strace cannot trace here: the fdatasync check is skipped"
fi
# A journal of another spec is refused.
coarse robots/optimize_example.json "$tmp/other.json" seed=5
"$swz" optimize "$tmp/other.json" --out "$tmp/r" > /dev/null 2> "$tmp/other.txt"
check "a journal of another spec is refused" '[ $? -eq 2 ] && grep -q "journal of another spec" "$tmp/other.txt"'

# --- multi-objective ---------------------------------------------------------------------------------
"$swz" optimize "$tmp/multi.json" --threads 2 --out "$tmp/mo" --quiet > /dev/null 2>&1 || fail "nsga2 study"
python3 - "$tmp/mo" <<'PY' && pass || fail "multi-objective front"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/evaluations.csv")))
front = list(csv.DictReader(open(d + "/pareto.csv")))
s = json.load(open(d + "/summary.json"))
v, c = "objective_cylinder_volume_deg2_m", "objective_l_plus_r_m"
def dominates(p, q):
    return float(p[v]) >= float(q[v]) and float(p[c]) <= float(q[c]) and (float(p[v]) > float(q[v]) or float(p[c]) < float(q[c]))
feasible = [r for r in rows if r["feasible"] == "1"]
assert len(front) >= 2, len(front)
ids = {r["evaluation_id"] for r in front}
assert ids == {r["evaluation_id"] for r in rows if r["pareto"] == "1"}
for p in front:  # on the front: feasible, the constraint met, dominated by no feasible design
    assert p["feasible"] == "1" and float(p["cylinder_height_m"]) >= 0.2 - 1e-9, p
    assert not any(dominates(q, p) for q in feasible), p
for q in feasible:  # off the front: dominated by a front design
    assert q["evaluation_id"] in ids or any(dominates(p, q) for p in front), q
for r in rows:  # the constraint: a cylinder below 0.2 m is infeasible
    if r["status"] == "ok" and r["cylinder_height_m"] and float(r["cylinder_height_m"]) < 0.2 - 1e-9:
        assert r["feasible"] == "0", r
assert abs(float(front[0][c]) - (float(front[0]["l_m"]) + float(front[0]["r_m"]))) < 1e-5
assert [p["evaluation_id"] for p in s["pareto"]] == [int(r["evaluation_id"]) for r in front]
assert all(p["design_command"].startswith("swz design ") for p in s["pareto"])
# the volume largest first
vols = [float(r[v]) for r in front]
assert vols == sorted(vols, reverse=True), vols
PY
cmds=$(tail -n +3 "$tmp/mo/design_commands.sh" | wc -l)
check "a swz design command per Pareto design" '[ "$cmds" -eq "$(tail -n +2 "$tmp/mo/pareto.csv" | wc -l)" ]'
# The plot: the front with the best designs marked (two objectives), the convergence (one); a folder
# without a study is refused in one line.
for study in mo s2; do
  /usr/bin/python3 tools/plot_optimize.py "$tmp/$study" > /dev/null 2>&1
  check "plot_optimize.py on the $study study" '[ $? -eq 0 ] && head -c 8 "$tmp/$study/optimize_pareto.png" | od -An -c | grep -q "P   N   G" && grep -q "<svg" "$tmp/$study/optimize_pareto.svg"'
done
/usr/bin/python3 tools/plot_optimize.py "$tmp/nowhere" > /dev/null 2> "$tmp/plot_err.txt"
check "plot_optimize.py refuses a folder without a study" '[ $? -eq 2 ] && [ "$(wc -l < "$tmp/plot_err.txt")" -eq 1 ]'
report optimize
