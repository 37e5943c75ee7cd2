#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer targets (tests/fuzz) with clang, AddressSanitizer and UndefinedBehaviorSanitizer in
# build-fuzz/, then runs each for SECONDS (default 600), two at a time (one per core), niced, and prints each target's
# executions and findings. Seeds come from tests/fuzz/corpus/<target>/ (copied: the seed folders are never
# written); new inputs collect in build-fuzz/corpus/<target>/, findings in build-fuzz/findings/<target>/.
# Exit code: 0 when no target found anything, 1 otherwise.
# Usage: tools/run_fuzzers.sh [SECONDS [TARGET...]]   (SECONDS=0: each target runs once over its seeds only;
#        TARGETs: some of fuzz_robot_loader fuzz_csv_readers fuzz_mesh_reader fuzz_sweep_spec, default all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
build=build-fuzz
targets=(fuzz_robot_loader fuzz_csv_readers fuzz_mesh_reader fuzz_sweep_spec)
[ $# -gt 1 ] && targets=("${@:2}")
CC=clang CXX=clang++ cmake -S . -B "$build" -DSWZ_FUZZ=ON -DSWZ_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
nice -n 10 cmake --build "$build" -j2 --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/fuzz/lsan_suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge 2 ]; then wait -n || true; running=$((running - 1)); fi
  running=$((running + 1))
  seeds="tests/fuzz/corpus/${t#fuzz_}"
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  touch "$build/$t.log.start"
  cp -n "$seeds"/* "$build/corpus/$t/"
  dict=tests/fuzz/dictionary_${t#fuzz_}.txt
  [ -f "$dict" ] || dict=tests/fuzz/dictionary.txt
  flags=(-dict="$dict" -max_len=32768 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1
         -artifact_prefix="$build/findings/$t/")
  if [ "$seconds" -gt 0 ]; then
    nice -n 10 "$build/tests/fuzz/$t" "${flags[@]}" -max_total_time="$seconds" "$build/corpus/$t" \
      > "$build/$t.log" 2>&1 &
  else
    nice -n 10 "$build/tests/fuzz/$t" "${flags[@]}" -runs=0 "$seeds" > "$build/$t.log" 2>&1 &
  fi
done
status=0
wait || true
for t in "${targets[@]}"; do
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/$t.log" | grep -o '[0-9]*$' || true)
  # libFuzzer stops at its first finding and writes it to findings/<target>/ (a crash without an input
  # file still counts as one).
  found=$(find "$build/findings/$t" -newer "$build/$t.log.start" -type f | wc -l)
  # A run that did not end with libFuzzer's "Done N runs" died: a finding even without an input file.
  # Sanitizer reports in a run that did end come from the mesh reader's child process (assimp runs
  # there, src/io/isolated_read.h), whose death the target turned into an InputError: contained.
  contained=""
  if grep -q -E '^Done [0-9]+ runs in' "$build/$t.log"; then
    reports=$(grep -c -E 'ERROR: (AddressSanitizer|LeakSanitizer)' "$build/$t.log" || true)
    if [ "$reports" -gt 0 ]; then contained=", $reports sanitizer reports of the mesh reader's child (contained)"; fi
  elif [ "$found" -eq 0 ]; then
    found=1
  fi
  echo "$t: ${seconds} s, ${runs:-?} executions, $found findings$contained (log: $build/$t.log)"
  if [ "$found" -gt 0 ] || [ -z "$runs" ]; then status=1; fi
done
exit $status
