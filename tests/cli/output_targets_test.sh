#!/usr/bin/env bash
# Writers that keep what is not theirs (issue 37, items 5 to 10; docs/reliability.md, "Output targets"):
# a FIFO, a device or a symbolic link given as an output is written into or through, never replaced; a
# failed write on standard output is exit 2 and one line, never a summary saying complete; a new run into
# a finished run's folder keeps the old table until it completes; run, sweep and boundary do not share a
# folder unlocked; names with commas, quotes and line breaks survive the CSV tables; the printed resume
# command pastes as itself. The refusals that write nothing are in bad_input_test.sh.
# Usage: output_targets_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
swz="$(cd "$(dirname "$swz")" && pwd)/$(basename "$swz")"  # the test works in $tmp
robot="$(pwd)/robots/3rrs_iztech.urdf"
small=(--z-min 0.6 --z-max 0.9 --z-step 0.1 --angle-step 1)         # 4 slices, well under a second
longer=(--z-min 0.3 --z-max 1.2 --angle-step 1 --threads 1)  # with --z-step 30mm: 31 slices, enough to stop
cd "$tmp" || exit 1

# --- item 8: a new run keeps the finished one until it completes; one owner per folder --------------
"$swz" run "$robot" "${longer[@]}" --z-step 30mm --out r_keep > /dev/null 2>&1
cp r_keep/slices.csv old_slices.csv
cp r_keep/summary.json old_summary.json
"$swz" run "$robot" "${longer[@]}" --z-step 20mm --out r_keep --stop-after-slices 3 > /dev/null 2> stop.err
check "a new run into a finished run's folder, stopped: exit 130" '[ $? -eq 130 ]'
check "the stopped new run kept the finished run's slices.csv and summary.json" \
  'cmp -s r_keep/slices.csv old_slices.csv && cmp -s r_keep/summary.json old_summary.json'
check "the stopped new run is marked in summary.partial.json" \
  'grep -q "\"complete\": false" r_keep/summary.partial.json && [ -s r_keep/slices.partial.jsonl ]'
"$swz" run --resume r_keep > /dev/null 2>&1
check "its resume completes and replaces the old result" \
  '[ $? -eq 0 ] && ! cmp -s r_keep/slices.csv old_slices.csv && grep -q "\"complete\": true" r_keep/summary.json'
check "the resume leaves no partial file" \
  '[ ! -e r_keep/summary.partial.json ] && [ ! -e r_keep/slices.partial.jsonl ] && [ ! -e r_keep/slices.partial.csv ]'
# swz boundary takes the run's lock: while a run holds the folder (paused), boundary is refused.
"$swz" run "$robot" --z-min 0.3 --z-max 1.2 --z-step 3mm --angle-step 0.5 --threads 1 --out r_held > /dev/null 2>&1 &
holder=$!
for _ in $(seq 1 600); do
  [ -s r_held/.swz.lock ] && [ -s r_held/slices.partial.jsonl ] && break
  sleep 0.05
done
kill -STOP "$holder"
"$swz" boundary "$robot" --z-min 0.6 --z-max 0.7 --z-step 0.1 --directions 16 --out r_held > boundary.out 2> boundary.err
code=$?
check "boundary into a folder a run holds: exit 2, one line naming the holder ($(head -c 200 boundary.err))" \
  '[ "$code" -eq 2 ] && [ "$(wc -l < boundary.err)" -eq 1 ] && grep -q "in use by another run (pid $holder" boundary.err'
check "the refused boundary wrote nothing" '[ ! -e r_held/boundary.csv ] && [ ! -s boundary.out ]'
kill -KILL "$holder"
wait "$holder" 2> /dev/null

report output_targets
