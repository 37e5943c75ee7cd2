#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The benchmark of swz optimize (docs/benchmarks.md, issue 33): on the design space of
# robots/sweep_lhs200.json (a, b, l, r; 10 mm, 1 deg), the 200-design Latin hypercube sweep against
#   - a single-objective study (bench/optimize_lhs_single.json: CMA-ES, the largest-volume cylinder) and
#   - a multi-objective one (bench/optimize_lhs_pareto.json: NSGA-II, cylinder volume vs l + r),
# each of EVALUATIONS designs (default the specs' 2,000), timed (wall and user CPU), then compared: the
# single-objective study's best cylinder against the sweep's best, and the multi-objective study's front
# against the sweep's front (volume vs l + r): how many of the sweep's front designs the study's front
# dominates (strictly, or only equals) and how many it does not, and the hypervolume of each front
# (deg² m x m) from the reference point (volume 0 deg² m, l + r = the bounds' largest, 1.80 m).
# Not a ctest: it takes CPU-hours at 2,000 evaluations.
# Usage: tools/optimize_bench.sh PATH/TO/swz OUT [EVALUATIONS [THREADS]]   (from the repository root)
#   Environment, for a quick check of the script only (the figures then mean nothing):
#   SWEEP_SAMPLES (the sweep's design count, default the spec's 200); Z_STEP_M, ANGLE_STEP_DEG (a coarser
#   resolution for the sweep and both studies alike).
# A run stopped part way resumes: run the same command again (each finished part is kept in OUT).
set -euo pipefail
swz="$1"
out="$2"
evaluations="${3:-2000}"
threads="${4:-2}"
mkdir -p "$out"
timed() {  # timed NAME COMMAND...: appends "NAME WALL_S USER_S" to OUT/times.txt
  /usr/bin/time -f "$1 %e %U" -a -o "$out/times.txt" "${@:2}" > "$out/$1.log" 2>&1
}
# spec IN OUT [EVALUATIONS]: IN with absolute robot paths, the budget and the environment's overrides.
spec() {
  python3 - "$1" "$2" "${3:-}" "${SWEEP_SAMPLES:-}" "${Z_STEP_M:-}" "${ANGLE_STEP_DEG:-}" <<'PY'
import json, os, sys
spec = json.load(open(sys.argv[1]))
for key in ("robot", "srdf"):
    spec[key] = os.path.normpath(os.path.join(os.path.abspath(os.path.dirname(sys.argv[1])), spec[key]))
if sys.argv[3]:
    spec["evaluations"] = int(sys.argv[3])
elif sys.argv[4]:
    spec["samples"] = int(sys.argv[4])
if sys.argv[5]:
    spec["resolution"]["z_step_m"] = float(sys.argv[5])
if sys.argv[6]:
    spec["resolution"]["angle_step_deg"] = float(sys.argv[6])
json.dump(spec, open(sys.argv[2], "w"), indent=1)
PY
}
spec robots/sweep_lhs200.json "$out/spec_sweep.json"
[ -f "$out/sweep/designs.csv" ] || timed sweep "$swz" sweep "$out/spec_sweep.json" --threads "$threads" --out "$out/sweep" --quiet
for name in single pareto; do
  spec "bench/optimize_lhs_$name.json" "$out/spec_$name.json" "$evaluations"
  [ -f "$out/$name/summary.json" ] || timed "$name" "$swz" optimize "$out/spec_$name.json" --threads "$threads" --out "$out/$name" --quiet
done
python3 - "$out" "$threads" <<'PY'
import csv, json, sys
out, threads = sys.argv[1], sys.argv[2]
times = {}
for line in open(out + "/times.txt"):
    name, wall, user = line.split()[-3:]  # the last run of each part (a resumed one: its own time)
    times[name] = (float(wall), float(user))
def timing(name, designs):
    if name not in times:
        return "time not measured (the part was already in %s)" % out
    wall, user = times[name]
    return "%.1f s wall, %.1f s user CPU (%.3f CPU-s per design, --threads %s)" % (wall, user, user / designs, threads)

V, C = "cylinder_volume_deg2_m", "l_plus_r_m"
def point(volume, cost): return {V: float(volume), C: float(cost)}
sweep_rows = [r for r in csv.DictReader(open(out + "/sweep/designs.csv")) if r["status"] == "ok" and r[V]]
sweep = [dict(point(r[V], float(r["l_m"]) + float(r["r_m"])), row=r) for r in sweep_rows]
def weakly(q, p):  # q at least as good as p in both objectives (volume up, l + r down)
    return q[V] >= p[V] and q[C] <= p[C]
def strictly(q, p): return weakly(q, p) and (q[V] > p[V] or q[C] < p[C])
def front(points): return [p for p in points if not any(strictly(q, p) for q in points)]
REFERENCE = point(0.0, 0.85 + 0.95)  # volume 0, the largest l + r of the bounds
def hypervolume(points):  # the area the front dominates up to REFERENCE (deg² m x m)
    pts = sorted({(p[C], p[V]) for p in points if p[C] < REFERENCE[C] and p[V] > REFERENCE[V]})
    area, best_volume = 0.0, REFERENCE[V]
    for k, (cost, volume) in enumerate(pts):  # l + r ascending: each step to the next cost
        best_volume = max(best_volume, volume)
        next_cost = pts[k + 1][0] if k + 1 < len(pts) else REFERENCE[C]
        area += (next_cost - cost) * (best_volume - REFERENCE[V])
    return area

print("sweep (%d designs, %d with a cylinder): %s" % (len(list(csv.DictReader(open(out + "/sweep/designs.csv")))),
      len(sweep), timing("sweep", max(1, len(sweep_rows)))))
best_sweep = max(sweep, key=lambda p: p[V])
r = best_sweep["row"]
print("  best cylinder %.4f deg2 m (design %s: a %s, b %s, l %s, r %s)" % (best_sweep[V], r["design_id"], r["a_m"],
      r["b_m"], r["l_m"], r["r_m"]))

single = json.load(open(out + "/single/summary.json"))
print("single-objective study (CMA-ES, the largest-volume cylinder; %d evaluations): %s" % (
    single["evaluations"], timing("single", single["evaluations"])))
if "single" in times:
    print("  under 5 min of wall time (the goal, on 2 idle cores):", times["single"][0] < 300)
b = single["best_design"]
if b:
    best = b["objectives"]["cylinder_volume_deg2_m"]
    print("  best cylinder %.4f deg2 m (evaluation %d: %s)" % (best, b["evaluation_id"],
          ", ".join("%s %.4f" % kv for kv in b["parameters"].items())))
    print("  beats the sweep's best (%.4f): %s (%+.1f %%)" % (best_sweep[V], best > best_sweep[V],
          100 * (best / best_sweep[V] - 1)))
else:
    print("  no feasible design")

pareto = json.load(open(out + "/pareto/summary.json"))
study = [point(r["objective_" + V], r["objective_" + C]) for r in csv.DictReader(open(out + "/pareto/pareto.csv"))]
sweep_front = sorted(front(sweep), key=lambda p: p[C])
print("multi-objective study (NSGA-II, cylinder volume vs l + r; %d evaluations): %s" % (
    pareto["evaluations"], timing("pareto", pareto["evaluations"])))
strict = [p for p in sweep_front if any(strictly(q, p) for q in study)]
equal = [p for p in sweep_front if p not in strict and any(weakly(q, p) for q in study)]
print("  the study's front: %d designs; the sweep's front: %d designs, of which %d dominated by the study's "
      "front, %d only equalled, %d not dominated" % (len(study), len(sweep_front), len(strict), len(equal),
                                                    len(sweep_front) - len(strict) - len(equal)))
print("  the study's front dominates the sweep's (every sweep front design dominated or equalled):",
      len(strict) + len(equal) == len(sweep_front))
print("  hypervolume from the reference point (volume %.0f deg2 m, l + r %.2f m): study %.2f, sweep %.2f "
      "deg2 m x m" % (REFERENCE[V], REFERENCE[C], hypervolume(study), hypervolume(sweep_front)))
for p in sweep_front:
    print("    sweep front: volume %9.4f deg2 m, l + r %.4f m: %s" % (p[V], p[C], "dominated" if p in strict else
          ("equalled" if p in equal else "NOT dominated")))
PY
