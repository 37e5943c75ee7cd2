#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The docs' MPI commands (issue 36): README.md's `mpirun` line runs as it is written, with no OpenMPI
# variables set (as root when the test runs as root, as on CI), on a small spec instead of the 200
# designs; and no `mpirun` in README.md or docs/*.md asks for more than 2 ranks (the documented machine's
# cores) without --oversubscribe.
# Usage: mpi_docs_test.sh PATH/TO/swz WITH_MPI(0|1)   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
with_mpi="${2:-0}"
root=$(pwd)

# Every mpirun line of the docs: -n at most 2, or --oversubscribe on the line.
while IFS= read -r hit; do
  n=$(sed -nE 's/.*mpirun( [^ ]+)* -(n|np) ([0-9]+).*/\3/p' <<< "$hit")
  if [ -n "$n" ] && [ "$n" -gt 2 ] && ! grep -q -- "--oversubscribe" <<< "$hit"; then
    fail "asks for $n ranks without --oversubscribe: $hit"
  else
    pass
  fi
done < <(grep -Hn "^mpirun \|[\`]mpirun -n" README.md docs/*.md)

if [ "$with_mpi" != 1 ] || ! command -v mpirun > /dev/null; then
  echo "mpi_docs: swz built without MPI or no mpirun: the README line is not run"
  report mpi_docs
  exit
fi
line=$(grep -m1 "^mpirun .*sweep robots/sweep_lhs200.json" README.md)
check "README.md has an mpirun line for the sweep" '[ -n "$line" ]'
# The small spec in place of robots/sweep_lhs200.json, the test's folder in place of the output folder.
robot_rel=$(python3 -c "import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))" "$root/robots/3rrs_iztech.urdf" "$tmp")
cat > "$tmp/spec.json" <<SPEC
{"robot": "$robot_rel", "samples": 2, "seed": 7, "parameters": {"a_m": {"range": [0.5, 0.6]}},
 "resolution": {"z_min_m": 0.6, "z_max_m": 1.0, "z_step_m": 0.2, "angle_step_deg": 4}}
SPEC
command=${line%%#*}
command=${command//build\/src\/swz/$swz}
command=${command//robots\/sweep_lhs200.json/$tmp/spec.json}
command=${command//--out s200_mpi/--out $tmp/mpi}
echo "running: $command (as uid $(id -u))"
# As a user would type it: none of OpenMPI's variables that the sweep test exports.
env -u OMPI_ALLOW_RUN_AS_ROOT -u OMPI_ALLOW_RUN_AS_ROOT_CONFIRM -u OMPI_MCA_rmaps_base_oversubscribe \
  bash -c "$command" > "$tmp/mpi.txt" 2>&1
check "README.md's mpirun line runs as written (uid $(id -u)): $(tail -3 "$tmp/mpi.txt")" \
  '[ $? -eq 0 ] && [ -s "$tmp/mpi/designs.csv" ] && grep -q "2 ranks" "$tmp/mpi.txt"'
report mpi_docs
