#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Golden slice tables: coarse runs (the box robot, the mesh robot, a mixed working mode, interference
# alone with both collision methods, the rays and scan methods, the engineering margins at 0 and set)
# must give
# the tables in tests/data/golden/ byte for byte. They guard refactors: a change of behaviour shows here.
# (Tables only: --no-cylinders; the cylinders are checked by cli_test.sh and the unit tests.)
# Usage: golden_tables_test.sh PATH/TO/swz [--update]   (run from the repository root; --update rewrites
# the golden tables after an intended change of results, which the commit message must explain)
source "$(dirname "$0")/cli_common.sh"
golden=tests/data/golden
update=0
[ "${2:-}" = "--update" ] && update=1

run_case() {  # NAME ARGS...: the table of NAME.csv
  run_case_as "$1" "$@"
}
run_case_as() {  # GOLDEN NAME ARGS...: the table of GOLDEN.csv (another case's, with options that must not change it)
  local golden_name=$1 name=$2
  shift 2
  local rc=0
  "$swz" run "$@" --no-cylinders --out "$tmp/$name" > "$tmp/$name.stdout" 2> "$tmp/$name.stderr" || rc=$?
  if [ "$rc" -ne 0 ]; then
    fail "$name: swz run exited $rc: $(head -c 300 "$tmp/$name.stderr")"
    return
  fi
  if [ "$update" -eq 1 ]; then
    mkdir -p "$golden"
    cp "$tmp/$name/slices.csv" "$golden/$golden_name.csv"
    pass
  elif cmp -s "$tmp/$name/slices.csv" "$golden/$golden_name.csv"; then
    pass
  else
    fail "$name: slices.csv differs from $golden/$golden_name.csv: $(diff "$golden/$golden_name.csv" "$tmp/$name/slices.csv" | head -4)"
  fi
}

run_case box --z-step 25mm --angle-step 0.5deg
run_case mesh robots/3rrs_iztech_mesh.urdf --z-min 0.1 --z-max 1.4 --z-step 50mm --angle-step 0.5deg
run_case mixed --branch out,in,out --z-step 50mm --angle-step 0.5deg
run_case box_interference_only --z-min 0.1 --z-max 0.4 --z-step 50mm --angle-step 0.5deg --ignore-joint-limits --collision both
run_case rays --z-min 0.5 --z-max 1.0 --z-step 0.1 --angle-step 0.5deg --method rays
run_case scan --z-min 0.5 --z-max 1.0 --z-step 0.1 --angle-step 1deg --method scan
# The engineering margins (issue 32): at 0 they are today's tables, byte for byte; set, their own tables.
run_case_as box box_zero_margins --z-step 25mm --angle-step 0.5deg --clearance 0 --joint-margin 0deg
run_case_as box_interference_only interference_zero_margins --z-min 0.1 --z-max 0.4 --z-step 50mm --angle-step 0.5deg --ignore-joint-limits --collision both --clearance 0mm
run_case box_margins --z-step 25mm --angle-step 0.5deg --clearance 5mm --joint-margin 2deg
run_case box_clearance --z-min 0.1 --z-max 0.4 --z-step 50mm --angle-step 0.5deg --ignore-joint-limits --clearance 5mm
report golden_tables
