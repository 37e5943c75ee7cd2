#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One run per output folder (src/study/output_lock.h): while a run holds DIR, a second swz run or swz
# sweep into DIR is refused in one line naming the holder, and leaves DIR as it was; once the holder is
# killed (kill -9: its lock file stays), the next run takes the stale lock over, says so in one line, and
# finishes; a finished run leaves no lock file.
# Usage: lock_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
set -o pipefail
robot=robots/3rrs_iztech.urdf
grid=(--z-min 0.3 --z-max 1.2 --z-step 3mm --angle-step 0.5 --threads 1)   # 301 slices, a few seconds

# Start a run and pause it (SIGSTOP) once it holds the folder and has written its first slices.
"$swz" run "$robot" "${grid[@]}" --out "$tmp/d" > "$tmp/holder.out" 2>&1 &
holder=$!
for _ in $(seq 1 600); do
  [ -s "$tmp/d/.swz.lock" ] && [ -s "$tmp/d/slices.partial.jsonl" ] && break
  sleep 0.05
done
kill -STOP "$holder"
check "the holder is paused mid-run, holding the lock" \
  '[ -s "$tmp/d/.swz.lock" ] && [ ! -e "$tmp/d/slices.csv" ] && grep -q "^pid $holder on host .*, swz run since " "$tmp/d/.swz.lock"'
cp -r "$tmp/d" "$tmp/d_before"

refused() {  # WHAT ARGS...: exit 2, one line naming the holder, the folder unchanged
  local what=$1
  shift
  "$swz" "$@" > /dev/null 2> "$tmp/refused.err"
  local code=$?
  check "$what: exit 2 (got $code)" '[ "$code" -eq 2 ]'
  check "$what: one line naming the holder ($(head -c 300 "$tmp/refused.err"))" \
    '[ "$(wc -l < "$tmp/refused.err")" -eq 1 ] && grep -q "d: the output folder is in use by another run (pid $holder on host " "$tmp/refused.err"'
  check "$what: the folder is unchanged" 'diff -r "$tmp/d" "$tmp/d_before" > /dev/null'
}
refused "a second run" run "$robot" --z-min 0.5 --z-max 0.6 --z-step 50mm --out "$tmp/d"
refused "a resume of the running run" run --resume "$tmp/d"
cat > "$tmp/spec.json" << EOF_SPEC
{"robot": "$(pwd)/$robot", "samples": 2, "seed": 1, "parameters": {"a_m": {"range": [0.5, 0.6]}},
 "resolution": {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 2}}
EOF_SPEC
refused "a sweep" sweep "$tmp/spec.json" --out "$tmp/d"

# The holder is killed: its lock file stays, naming it; the resume takes the lock over and finishes.
kill -KILL "$holder"
wait "$holder" 2> /dev/null
check "kill -9 leaves the lock file" 'grep -q "^pid $holder " "$tmp/d/.swz.lock"'
"$swz" run --resume "$tmp/d" > /dev/null 2> "$tmp/resume.err"
code=$?
check "the resume after the kill finishes (exit $code)" '[ "$code" -eq 0 ] && [ -s "$tmp/d/slices.csv" ]'
check "the takeover is said in one line ($(head -c 300 "$tmp/resume.err"))" \
  '[ "$(grep -c "taking over the lock" "$tmp/resume.err")" -eq 1 ] && grep -q "d: taking over the lock of a run that ended without releasing it (pid $holder on host " "$tmp/resume.err"'
check "a finished run leaves no lock file" '[ ! -e "$tmp/d/.swz.lock" ]'
"$swz" run "$robot" --z-min 0.5 --z-max 0.6 --z-step 50mm --out "$tmp/d" > /dev/null 2> "$tmp/again.err"
check "a run into the released folder says nothing about locks" '[ $? -eq 0 ] && ! grep -q lock "$tmp/again.err"'
"$swz" sweep "$tmp/spec.json" --out "$tmp/s" > /dev/null 2>&1
check "a finished sweep leaves no lock file" '[ $? -eq 0 ] && [ -s "$tmp/s/designs.csv" ] && [ ! -e "$tmp/s/.swz.lock" ]'
report lock_test
