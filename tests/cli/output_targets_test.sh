#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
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

# --- item 5: FIFOs, devices and links are written into or through -----------------------------------
mkfifo fifo
timeout 30 cat fifo > fifo.read &
reader=$!
"$swz" run "$robot" "${small[@]}" --out r_fifo --csv fifo > /dev/null 2> fifo.err
code=$?
wait "$reader"
check "run --csv FIFO: exit 0 (got $code: $(head -c 200 fifo.err))" '[ "$code" -eq 0 ]'
check "run --csv FIFO: still a FIFO" '[ -p fifo ]'
check "run --csv FIFO: the reader got the table" 'head -1 fifo.read | grep -q "^z_m,centre_reachable,"'
if mknod null_device c 1 3 2> /dev/null; then
  "$swz" run "$robot" "${small[@]}" --out r_dev --csv null_device > /dev/null 2>&1
  check "run --csv a character device: exit 0" '[ $? -eq 0 ]'
  check "run --csv a character device: still the device" '[ -c null_device ]'
  timeout 30 cat fifo > fifo.read &
  reader=$!
  "$swz" compare "$robot" --samples 5 --csv fifo > /dev/null 2>&1
  code=$?
  wait "$reader"
  check "compare --csv FIFO: exit 0, still a FIFO, the header read" \
    '[ "$code" -eq 0 ] && [ -p fifo ] && grep -q "^z_m,alpha_deg," fifo.read'
else
  echo "output_targets: no mknod here (not root?); the device case is skipped"
fi
echo old > real.csv
ln -s real.csv link.csv
"$swz" run "$robot" "${small[@]}" --out r_link --csv link.csv > /dev/null 2>&1
check "run --csv a link: the link stays, the file it names gets the table" \
  '[ -L link.csv ] && [ "$(readlink link.csv)" = real.csv ] && head -1 real.csv | grep -q "^z_m,"'
mkfifo fifo_pack
timeout 30 cat fifo_pack > fifo_pack.read &
reader=$!
"$swz" pack "${robot%.urdf}_mesh.urdf" --json fifo_pack > /dev/null 2>&1
code=$?
wait "$reader"
check "pack --json FIFO: exit 0, still a FIFO, the JSON read" \
  '[ "$code" -eq 0 ] && [ -p fifo_pack ] && python3 -c "import json,sys; json.load(open(sys.argv[1]))" fifo_pack.read'
mkdir designs
ln -s designs/real_design.urdf design_link.urdf
"$swz" design "$robot" --a 0.5 --out design_link.urdf > /dev/null 2>&1
check "design --out a link: the link stays, its file and the SRDF beside it are the design" \
  '[ -L design_link.urdf ] && grep -q "<robot" designs/real_design.urdf && [ -s designs/real_design.srdf ]'
ln -s scene_real.stl scene_link.stl
"$swz" pose "$robot" --z 0.9 --scene scene_link.stl > /dev/null 2>&1
check "pose --scene a link: the link stays, its file is the scene" '[ -L scene_link.stl ] && [ -s scene_real.stl ]'

# --- item 7: standard output that cannot be written -------------------------------------------------
full_output() {  # WHAT ARGS...: exit 2, one line, standard output's failure named
  local what=$1
  shift
  "$swz" "$@" > /dev/full 2> full.err
  local code=$?
  check "$what > /dev/full: exit 2 (got $code)" '[ "$code" -eq 2 ]'
  check "$what > /dev/full: one line ($(head -c 200 full.err))" \
    '[ "$(wc -l < full.err)" -eq 1 ] && grep -q "^swz: error: standard output: write failed: No space left on device$" full.err'
}
full_output "run --csv -" run "$robot" "${small[@]}" --out r_full --csv -
check "run --csv - > /dev/full: no summary saying complete" '! grep -qs "\"complete\": true" r_full/summary.json'
full_output "pose" pose "$robot" --z 0.9
full_output "compare" compare "$robot" --samples 5
"$swz" run "$robot" "${small[@]}" --out r_path > /dev/null 2>&1
full_output "path" path --from 0,0,0.7 --to 1,1,0.8 --results r_path
full_output "collision-list" collision-list "$robot"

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

# --- item 9: names with commas, quotes and line breaks in the tables --------------------------------
mkdir odd
awkward='platform, "socket"
1'   # a comma, quotes and a line break; in the XML: platform, &quot;socket&quot;&#10;1
sed 's/platform_socket1/platform, \&quot;socket\&quot;\&#10;1/g' "$robot" > odd/odd.urdf
sed 's/platform_socket1/platform, \&quot;socket\&quot;\&#10;1/g' "${robot%.urdf}.srdf" > odd/odd.srdf
"$swz" run odd/odd.urdf "${small[@]}" --out r_odd > /dev/null 2> odd.err
check "a run of a robot whose joint name holds a comma, quotes and a line break ($(head -c 200 odd.err))" '[ $? -eq 0 ]'
python3 - r_odd/slices.csv "$awkward" << 'PY' && pass || fail "slices.csv: every row has the header's columns, the name read back"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
assert all(len(r) == len(rows[0]) for r in rows), [len(r) for r in rows]
assert sys.argv[2] in {c for r in rows for c in r}, rows[1]
PY
"$swz" path --from 0,0,0.7 --to 1,1,0.8 --results r_odd > /dev/null 2> odd_path.err
check "swz path reads swz's own table with a quoted name ($(head -c 200 odd_path.err))" '[ $? -eq 0 ]'

# --- item 10: the resume command pastes as itself ---------------------------------------------------
out='r $(touch PWNED) it'"'"'s'
"$swz" run "$robot" "${longer[@]}" --z-step 30mm --out "$out" --stop-after-slices 3 > /dev/null 2> quoted.err
check "a run into an awkward folder name, stopped: exit 130" '[ $? -eq 130 ]'
pasted=$(sed -n 's/.*; finish with: //p' quoted.err)
stored=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["resume"]["command"])' "$out/summary.partial.json")
check "the printed and the stored resume commands agree ($pasted | $stored)" '[ -n "$pasted" ] && [ "$pasted" = "$stored" ]'
bash -c "swz() { \"$swz\" \"\$@\"; }; $pasted" > /dev/null 2>&1
check "the pasted command resumes the run" '[ $? -eq 0 ] && grep -q "\"complete\": true" "$out/summary.json"'
check "the pasted command ran nothing else" '[ ! -e PWNED ]'

report output_targets
