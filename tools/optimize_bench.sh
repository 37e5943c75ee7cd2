#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark of swz optimize (docs/benchmarks.md, issue 33): on the design space of
# robots/sweep_lhs200.json (a, b, l, r; 10 mm, 1 deg), the 200-design Latin hypercube sweep against
#   - a single-objective study (bench/optimize_lhs_single.json: CMA-ES, the largest-volume cylinder) and
#   - a multi-objective one (bench/optimize_lhs_pareto.json: NSGA-II, cylinder volume vs l + r),
# each of EVALUATIONS designs (default the specs' 2,000), timed (wall and user CPU), then compared: the
# best cylinder of each, and how many of the sweep's Pareto designs (volume vs l + r) the study's front
# dominates. Not a ctest: it takes CPU-hours at 2,000 evaluations.
# Usage: tools/optimize_bench.sh PATH/TO/swz OUT [EVALUATIONS [THREADS]]   (from the repository root)
set -euo pipefail
swz="$1"
out="$2"
evaluations="${3:-2000}"
threads="${4:-2}"
mkdir -p "$out"
timed() {  # timed NAME COMMAND...
  /usr/bin/time -f "$1: %e s wall %U s user" -a -o "$out/times.txt" "${@:2}" > "$out/$1.log" 2>&1
}
[ -f "$out/sweep/designs.csv" ] || timed sweep "$swz" sweep robots/sweep_lhs200.json --threads "$threads" --out "$out/sweep" --quiet
for name in single pareto; do
  python3 - "bench/optimize_lhs_$name.json" "$out/spec_$name.json" "$evaluations" <<'PY'
import json, os, sys
spec = json.load(open(sys.argv[1]))
for key in ("robot", "srdf"):
    spec[key] = os.path.normpath(os.path.join(os.path.abspath(os.path.dirname(sys.argv[1])), spec[key]))
spec["evaluations"] = int(sys.argv[3])
json.dump(spec, open(sys.argv[2], "w"), indent=1)
PY
  [ -f "$out/$name/summary.json" ] || timed "$name" "$swz" optimize "$out/spec_$name.json" --threads "$threads" --out "$out/$name" --quiet
done
python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
sweep = [r for r in csv.DictReader(open(out + "/sweep/designs.csv")) if r["status"] == "ok" and r["cylinder_volume_deg2_m"]]
def cost(r): return float(r["l_m"]) + float(r["r_m"])
def vol(r, key): return float(r[key])
def front(rows, key):
    return [p for p in rows if not any(vol(q, key) >= vol(p, key) and cost(q) <= cost(p) and
                                        (vol(q, key) > vol(p, key) or cost(q) < cost(p)) for q in rows)]
best_sweep = max(sweep, key=lambda r: vol(r, "cylinder_volume_deg2_m"))
single = json.load(open(out + "/single/summary.json"))
b = single["best_design"]
print("sweep (200 designs): best cylinder %.4f deg2 m (design %s: a %s b %s l %s r %s)" % (
    vol(best_sweep, "cylinder_volume_deg2_m"), best_sweep["design_id"], best_sweep["a_m"], best_sweep["b_m"],
    best_sweep["l_m"], best_sweep["r_m"]))
print("single-objective study (%d designs): best cylinder %.4f deg2 m (evaluation %d: %s)" % (
    single["evaluations"], b["objectives"]["cylinder_volume_deg2_m"], b["evaluation_id"],
    ", ".join("%s %.4f" % kv for kv in b["parameters"].items())))
print("  beats the sweep's best:", b["objectives"]["cylinder_volume_deg2_m"] > vol(best_sweep, "cylinder_volume_deg2_m"))
sf = front(sweep, "cylinder_volume_deg2_m")
study = [r for r in csv.DictReader(open(out + "/pareto/pareto.csv"))]
key = "objective_cylinder_volume_deg2_m"
def weakly(q, p):  # study design q at least as good as sweep design p in both
    return vol(q, key) >= vol(p, "cylinder_volume_deg2_m") and float(q["objective_l_plus_r_m"]) <= cost(p)
dominated = [p for p in sf if any(weakly(q, p) for q in study)]
print("multi-objective study (%d designs): %d Pareto designs; the sweep's front: %d designs, %d of them "
      "dominated (weakly) by the study's front" % (json.load(open(out + "/pareto/summary.json"))["evaluations"],
                                                  len(study), len(sf), len(dominated)))
for p in sf:
    print("  sweep front: volume %9.4f deg2 m, l + r %.4f m: %s" % (vol(p, "cylinder_volume_deg2_m"), cost(p),
          "dominated" if p in dominated else "NOT dominated"))
PY
cat "$out/times.txt"
