#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# swz optimize on threads against MPI ranks (issue 33's "mpirun -n 2 against threads"): one study, run
# with --threads 1, --threads 2, mpirun -n 1 --threads 1 and mpirun -n 2 --threads 1 (rank 0's one
# design thread and rank 1), ROUNDS times interleaved; checks that every run's result files
# (evaluations.csv, pareto.csv, convergence.csv, design_commands.sh) are byte for byte those of the
# first, and prints each configuration's wall and user CPU time (medians over the rounds; mpirun's
# figure includes its ranks). Not a ctest (timing); the figures go to docs/benchmarks.md.
# Usage: tools/optimize_mpi_scaling.sh PATH/TO/swz OUT [EVALUATIONS [SPEC]]   (from the repository root)
#   EVALUATIONS: the study's budget (default 40); SPEC: default bench/optimize_lhs_single.json.
#   Environment: ROUNDS (default 1); Z_STEP_M, ANGLE_STEP_DEG: a coarser resolution than the spec's
#   (default: the spec's own).
# Exit code: 0 when all files are identical, 1 when any differs, 2 on a failed run.
set -euo pipefail
swz="$1"
out="$2"
evaluations="${3:-40}"
spec_in="${4:-bench/optimize_lhs_single.json}"
rounds="${ROUNDS:-1}"
command -v mpirun > /dev/null || { echo "optimize_mpi_scaling: no mpirun on PATH" >&2; exit 2; }
# OpenMPI as root (containers) and on a shared machine: allowed, shared memory without CMA.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out"
python3 - "$spec_in" "$out/spec.json" "$evaluations" "${Z_STEP_M:-}" "${ANGLE_STEP_DEG:-}" <<'PY'
import json, os, sys
spec = json.load(open(sys.argv[1]))
for key in ("robot", "srdf"):
    if key in spec:
        spec[key] = os.path.normpath(os.path.join(os.path.abspath(os.path.dirname(sys.argv[1])), spec[key]))
spec.pop("generations", None)
spec["evaluations"] = int(sys.argv[3])
if sys.argv[4]:
    spec.setdefault("resolution", {})["z_step_m"] = float(sys.argv[4])
if sys.argv[5]:
    spec.setdefault("resolution", {})["angle_step_deg"] = float(sys.argv[5])
json.dump(spec, open(sys.argv[2], "w"), indent=1)
PY
configs=(threads1 threads2 mpi1 mpi2)
run() {  # run CONFIG ROUND
  local dir="$out/$1.$2"
  local -a cmd
  case "$1" in
    threads1) cmd=("$swz" optimize "$out/spec.json" --threads 1) ;;
    threads2) cmd=("$swz" optimize "$out/spec.json" --threads 2) ;;
    mpi1) cmd=(mpirun -n 1 "$swz" optimize "$out/spec.json" --threads 1) ;;
    mpi2) cmd=(mpirun -n 2 "$swz" optimize "$out/spec.json" --threads 1) ;;
  esac
  rm -rf "$dir"
  if ! /usr/bin/time -f "%e %U" -o "$out/$1.$2.time" "${cmd[@]}" --out "$dir" --quiet > "$out/$1.$2.log" 2>&1; then
    echo "optimize_mpi_scaling: $1 (round $2) failed: $(tail -3 "$out/$1.$2.log")" >&2
    exit 2
  fi
}
for round in $(seq 1 "$rounds"); do
  for config in "${configs[@]}"; do run "$config" "$round"; done
done
status=0
reference="$out/threads1.1"
for round in $(seq 1 "$rounds"); do
  for config in "${configs[@]}"; do
    for f in evaluations.csv pareto.csv convergence.csv design_commands.sh; do
      if ! cmp -s "$reference/$f" "$out/$config.$round/$f"; then
        echo "DIFFERS: $config (round $round) $f" && status=1
      fi
    done
  done
done
designs=$(($(wc -l < "$reference/evaluations.csv") - 1))
python3 - "$out" "$rounds" "$designs" "${configs[@]}" <<'PY'
import statistics, sys
out, rounds, designs, configs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
label = {"threads1": "--threads 1", "threads2": "--threads 2", "mpi1": "mpirun -n 1 --threads 1",
         "mpi2": "mpirun -n 2 --threads 1"}
print("%d designs a study, %d round(s); medians:" % (designs, rounds))
print("| run | workers | wall | user CPU | CPU-s per design | speed-up (wall) |")
print("| --- | ---: | ---: | ---: | ---: | ---: |")
base = None
for c in configs:
    t = [tuple(map(float, open("%s/%s.%d.time" % (out, c, r)).read().split()[-2:])) for r in range(1, rounds + 1)]
    wall, user = statistics.median(x[0] for x in t), statistics.median(x[1] for x in t)
    base = base or wall
    print("| `%s` | %d | %.1f s | %.1f s | %.3f | %.2f |" % (label[c], 2 if c in ("threads2", "mpi2") else 1,
                                                         wall, user, user / designs, base / wall))
PY
[ "$status" -eq 0 ] && echo "result files: identical in every run (evaluations.csv, pareto.csv, convergence.csv, design_commands.sh)"
exit "$status"
