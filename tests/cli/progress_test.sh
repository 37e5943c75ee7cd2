#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Long work that says how it goes (issue 36): the progress lines of swz run, swz boundary and swz sweep
# with --progress on a pipe (they parse, the last of each stage says 100 %), nothing of them without it,
# --quiet, results byte-identical with and without progress; Ctrl-C (SIGINT, SIGTERM) on swz boundary
# mid-run (exit 130 / 143, one line saying why nothing was kept, the folder's earlier files unchanged);
# the long-run guard refusing an estimate above the limit before its sample is done, nothing written.
# Usage: progress_test.sh PATH/TO/swz [WITH_MPI(0|1)]   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
with_mpi="${2:-0}"
robot=robots/3rrs_iztech.urdf   # with its SRDF beside it
grid=(--z-min 0.3 --z-max 1.2 --z-step 3mm --angle-step 0.5)   # 301 slices, about a second
[ "$checked_build" = 1 ] && grid=(--z-min 0.3 --z-max 1.2 --z-step 30mm --angle-step 0.5)   # 31 slices

# The progress lines of file $1 (stderr of a command run with --progress): every line that starts with
# "swz COMMAND: " and holds a "%" parses; for each stage named in $3.. its last line says 100.0 %, N/N.
check_progress() {
  local file="$1" command="$2"
  shift 2
  python3 - "$file" "$command" "$@" <<'PY' && pass || fail "progress lines of $command ($(head -c 600 "$file"))"
import re, sys
path, command, stages = sys.argv[1], sys.argv[2], sys.argv[3:]
line_re = re.compile(r"^swz " + command + r": (\w+) (\d+\.\d) % \((\d+)/(\d+) ([a-z ]+)\), "
                     r"(\d+(\.\d)? s|\d+ min \d\d s|\d+ h \d\d min) elapsed, "
                     r"(\? left|(\d+(\.\d)? s|\d+ min \d\d s|\d+ h \d\d min) left)$")
last = {}
for line in open(path).read().splitlines():
    if "%" not in line:
        continue  # --verbose's stage lines
    m = line_re.match(line)
    assert m, "does not parse: %r" % line
    stage, percent, done, total = m.group(1), float(m.group(2)), int(m.group(3)), int(m.group(4))
    assert 0 <= done <= total and abs(percent - 100.0 * done / total) <= 0.1, line
    last[stage] = (percent, done, total)
for stage in stages:
    assert stage in last, "no line for stage %s: %s" % (stage, sorted(last))
    percent, done, total = last[stage]
    assert percent == 100.0 and done == total, "last %s line: %s" % (stage, last[stage])
PY
}

# --- swz run -----------------------------------------------------------------------------------------------
"$swz" run "$robot" "${grid[@]}" --out "$tmp/plain" > "$tmp/plain.out" 2> "$tmp/plain.err"
check "run: exit code 0" '[ $? -eq 0 ]'
"$swz" run "$robot" "${grid[@]}" --progress --verbose --out "$tmp/progress" > "$tmp/progress.out" 2> "$tmp/progress.err"
check "run --progress: exit code 0" '[ $? -eq 0 ]'
check_progress "$tmp/progress.err" run estimate slices cylinders
check "run --verbose: the stages' timings" \
  'grep -q "^swz run: estimate: " "$tmp/progress.err" && grep -q "^swz run: slices: " "$tmp/progress.err" && grep -q "^swz run: cylinders: " "$tmp/progress.err"'
"$swz" run "$robot" "${grid[@]}" --quiet --out "$tmp/quiet" > "$tmp/quiet.out" 2> "$tmp/quiet.err"
check "run --quiet: exit code 0" '[ $? -eq 0 ]'
# On a pipe without --progress nothing goes to stderr, as with --quiet; stdout has the summary alone.
check "run on a pipe: stderr empty, as with --quiet" '[ ! -s "$tmp/plain.err" ] && cmp -s "$tmp/plain.err" "$tmp/quiet.err"'
check "run --quiet: nothing on stdout" '[ ! -s "$tmp/quiet.out" ]'
check "run: the summary on stdout, the same with --progress" \
  'grep -q "^  table:" "$tmp/plain.out" && diff <(grep -v " s on " "$tmp/plain.out" | sed "s|$tmp/plain/|OUT/|") <(grep -v " s on " "$tmp/progress.out" | sed "s|$tmp/progress/|OUT/|") > /dev/null'
check "run: progress never on stdout" '! grep -q "%" "$tmp/progress.out"'
for dir in progress quiet; do
  check "run: slices.csv identical with $dir" 'cmp -s "$tmp/plain/slices.csv" "$tmp/$dir/slices.csv"'
  python3 - "$tmp/plain/summary.json" "$tmp/$dir/summary.json" <<'PY' && pass || fail "run: summary.json differs with $dir"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for key in ("timings", "table", "command_line"):  # the command lines differ by the option tested
    a.pop(key); b.pop(key)
assert a == b, [k for k in a if a[k] != b.get(k)]
PY
done
# The table on standard output: the same bytes with --quiet and with --progress (which goes to stderr).
"$swz" run "$robot" "${grid[@]}" --csv - --quiet --out "$tmp/csvq" > "$tmp/csvq.out" 2> "$tmp/csvq.err"
"$swz" run "$robot" "${grid[@]}" --csv - --progress --out "$tmp/csvp" > "$tmp/csvp.out" 2> "$tmp/csvp.err"
check "run --csv - --quiet: the table alone, nothing on stderr" \
  'cmp -s "$tmp/csvq.out" "$tmp/plain/slices.csv" && [ ! -s "$tmp/csvq.err" ]'
check "run --csv - --progress: the same table on stdout" 'cmp -s "$tmp/csvp.out" "$tmp/plain/slices.csv"'
check_progress "$tmp/csvp.err" run slices
# --quiet and --progress exclude each other.
"$swz" run "$robot" "${grid[@]}" --quiet --progress --out "$tmp/both" > /dev/null 2> "$tmp/both.err"
check "run --quiet --progress: exit code 2, one line" '[ $? -eq 2 ] && [ "$(wc -l < "$tmp/both.err")" -eq 1 ]'

# --- the long-run guard: refused before the sample is done, nothing written -----------------------------
# At 0.01 deg the estimate is minutes (about 10 min on the 2-core test machine), far above a 10 s limit:
# the timing stops as soon as the time it took puts the estimate above the limit (0.3 s here), long
# before its 87 slices are done, and says so; --yes would run it.
"$swz" run "$robot" --angle-step 0.01deg --max-estimate 10 --out "$tmp/guard" > "$tmp/guard.out" 2> "$tmp/guard.err"
code=$?
check "guard: exit code 2 (got $code)" '[ "$code" -eq 2 ]'
check "guard: one line, stopped before the sample was done ($(cat "$tmp/guard.err"))" \
  '[ "$(wc -l < "$tmp/guard.err")" -eq 1 ] && grep -Eq "^swz: error: run: estimated over .* \(timing stopped after .*, [0-9]+ of 87 sample slices done\), above 10 s; give --yes" "$tmp/guard.err"'
check "guard: nothing written" '[ ! -e "$tmp/guard" ] && [ ! -s "$tmp/guard.out" ]'
"$swz" boundary "$robot" --angle-step 0.01deg --max-estimate 2 --out "$tmp/bguard" > "$tmp/bguard.out" 2> "$tmp/bguard.err"
code=$?
check "boundary guard: exit code 2 (got $code)" '[ "$code" -eq 2 ]'
check "boundary guard: one line, stopped early ($(cat "$tmp/bguard.err"))" \
  '[ "$(wc -l < "$tmp/bguard.err")" -eq 1 ] && grep -Eq "^swz: error: boundary: estimated over .* \(timing stopped after .*, [0-9]+ of 3 sample slices done\)" "$tmp/bguard.err"'
check "boundary guard: nothing written" '[ ! -e "$tmp/bguard" ] && [ ! -s "$tmp/bguard.out" ]'

# --- swz boundary ----------------------------------------------------------------------------------------
bgrid=(--z-min 0.6 --z-max 1.0 --z-step 100mm --directions 24)
"$swz" boundary "$robot" "${bgrid[@]}" --out "$tmp/bplain" > "$tmp/bplain.out" 2> "$tmp/bplain.err"
check "boundary: exit code 0" '[ $? -eq 0 ]'
"$swz" boundary "$robot" "${bgrid[@]}" --progress --verbose --out "$tmp/bprog" > "$tmp/bprog.out" 2> "$tmp/bprog.err"
check "boundary --progress: exit code 0" '[ $? -eq 0 ]'
check_progress "$tmp/bprog.err" boundary estimate slices solids
"$swz" boundary "$robot" "${bgrid[@]}" --quiet --out "$tmp/bquiet" > "$tmp/bquiet.out" 2> "$tmp/bquiet.err"
check "boundary on a pipe: stderr empty, as with --quiet; --quiet: stdout empty" \
  '[ ! -s "$tmp/bplain.err" ] && [ ! -s "$tmp/bquiet.err" ] && [ ! -s "$tmp/bquiet.out" ] && [ -s "$tmp/bplain.out" ]'
for dir in bprog bquiet; do
  check "boundary: tables and mesh identical with $dir" \
    'cmp -s "$tmp/bplain/boundary.csv" "$tmp/$dir/boundary.csv" && cmp -s "$tmp/bplain/boundary_slices.csv" "$tmp/$dir/boundary_slices.csv" && cmp -s "$tmp/bplain/swz_volume.ply" "$tmp/$dir/swz_volume.ply"'
done

# --- Ctrl-C on swz boundary, mid-run: nothing kept, and why; the folder's earlier files as they were -----
for sig in INT TERM; do
  dir="$tmp/bsig$sig"
  cp -r "$tmp/bplain" "$dir"
  (cd "$dir" && find . -type f | sort | xargs md5sum) > "$tmp/before.md5"
  # A long boundary (201 slices x 360 directions, minutes) into the same folder, stopped once its slices
  # stage has begun (after the guard): about a second into it.
  "$swz" boundary "$robot" --z-min 0.3 --z-max 1.3 --z-step 5mm --progress \
    --out "$dir" > /dev/null 2> "$tmp/bsig.err" &
  pid=$!
  for _ in $(seq 1 3000); do   # at most 300 s
    grep -q "^swz boundary: slices " "$tmp/bsig.err" && break
    sleep 0.1
  done
  kill -"$sig" "$pid"
  wait "$pid"
  code=$?
  expected=$([ "$sig" = INT ] && echo 130 || echo 143)
  check "boundary SIG$sig: exit code $expected (got $code)" '[ "$code" -eq "$expected" ]'
  check "boundary SIG$sig: says why nothing was kept ($(tail -n 1 "$tmp/bsig.err"))" \
    '[ "$(grep -c "^swz: " "$tmp/bsig.err")" -eq 1 ] && grep -q "^swz: boundary interrupted by SIG$sig: nothing written (.*has no resume); .* files are as they were$" "$tmp/bsig.err"'
  check "boundary SIG$sig: the folder's files unchanged, no lock left" \
    '(cd "$dir" && find . -type f | sort | xargs md5sum) | cmp -s - "$tmp/before.md5"'
done

# --- swz sweep -------------------------------------------------------------------------------------------
robot_rel=$(python3 -c "import os,sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))" "$(pwd)/$robot" "$tmp")
cat > "$tmp/spec.json" <<EOF
{"robot": "$robot_rel", "samples": 4, "seed": 7,
 "parameters": {"a_m": {"range": [0.45, 0.65]}, "l_m": {"range": [0.6, 0.8]}},
 "resolution": {"z_min_m": 0.2, "z_step_m": 0.05, "angle_step_deg": 2}}
EOF
"$swz" sweep "$tmp/spec.json" --out "$tmp/splain" > "$tmp/splain.out" 2> "$tmp/splain.err"
check "sweep: exit code 0" '[ $? -eq 0 ]'
"$swz" sweep "$tmp/spec.json" --progress --verbose --out "$tmp/sprog" > "$tmp/sprog.out" 2> "$tmp/sprog.err"
check "sweep --progress: exit code 0" '[ $? -eq 0 ]'
check_progress "$tmp/sprog.err" sweep designs
check "sweep --verbose: a line per design" '[ "$(grep -c "^swz sweep: design [0-9]* " "$tmp/sprog.err")" -eq 4 ]'
"$swz" sweep "$tmp/spec.json" --quiet --out "$tmp/squiet" > "$tmp/squiet.out" 2> "$tmp/squiet.err"
check "sweep on a pipe: stderr empty, as with --quiet; --quiet: stdout empty" \
  '[ ! -s "$tmp/splain.err" ] && [ ! -s "$tmp/squiet.err" ] && [ ! -s "$tmp/squiet.out" ] && [ -s "$tmp/splain.out" ]'
for dir in sprog squiet; do
  check "sweep: tables identical with $dir" \
    'cmp -s "$tmp/splain/designs.csv" "$tmp/$dir/designs.csv" && cmp -s "$tmp/splain/curves.csv" "$tmp/$dir/curves.csv"'
  check "sweep: the best design's URDF written with $dir too" \
    'diff <(ls "$tmp/splain/best_design") <(ls "$tmp/$dir/best_design") > /dev/null'
done

# Under mpirun only rank 0 prints: one progress line a stage (not one per rank), every design once.
if [ "$with_mpi" = 1 ] && command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
  export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
  mpirun -n 2 "$swz" sweep "$tmp/spec.json" --progress --verbose --out "$tmp/smpi" > /dev/null 2> "$tmp/smpi.err"
  check "sweep under mpirun -n 2: exit code 0" '[ $? -eq 0 ]'
  check_progress "$tmp/smpi.err" sweep designs
  check "sweep under mpirun: one last progress line, each design once" \
    '[ "$(grep -c "designs 100.0 %" "$tmp/smpi.err")" -eq 1 ] && [ "$(grep "^swz sweep: design [0-9]* " "$tmp/smpi.err" | cut -d" " -f4 | sort -u | wc -l)" -eq 4 ] && [ "$(grep -c "^swz sweep: design [0-9]* " "$tmp/smpi.err")" -eq 4 ]'
  check "sweep under mpirun: tables identical" 'cmp -s "$tmp/splain/designs.csv" "$tmp/smpi/designs.csv"'
fi

report progress
