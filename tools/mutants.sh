#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Mutation testing of the swz sources: does the test suite notice small, realistic bugs?
#
# Each mutant in MUTANTS_FILE (default tools/mutants.txt; format described there by example: blocks of
# id/file/why/from/to lines separated by lines holding only ---) replaces one literal single-line fragment
# `from`, which must occur exactly once in `file`, by `to`. For every mutant this script applies it to a
# private copy of the sources, rebuilds incrementally, runs the whole ctest suite until its first failure
# and restores the file. A mutant is
#   killed    some test failed (the first failing test is recorded),
#   survived  every test passed: a gap in the suite (or an equivalent mutant, which no test can tell
#             from the original),
#   invalid   its `from` is not found exactly once, or the mutated sources do not compile
#             (SWZ_WERROR is on, so a new warning counts as not compiling).
#
# Usage: tools/mutants.sh [MUTANTS_FILE] [ID...]
#   With no ID every mutant runs, in the file's order. A first argument that is not an existing file is
#   taken as an ID (the default mutants file is then used).
# Environment:
#   SWZ_MUTANTS_DIR  work directory (default /tmp/swz-mutants): src/ (the copy, fresh every invocation),
#                    build/, logs/ (per mutant: ID.build.log, ID.ctest.log), mutants.md (the summary).
#   SWZ_MUTANTS_REV  the revision copied (default HEAD; `git archive` of a commit, so uncommitted changes
#                    are not in it: SWZ_MUTANTS_REV=$(git stash create) takes the tracked working tree
#                    without touching it).
#
# The working tree is never touched: the copy is `git archive REV` extracted into the work directory,
# configured and built once unmutated, and the unmutated suite must pass first (a red baseline makes the
# verdicts meaningless; the script stops with exit 2 then). Slow: one incremental rebuild plus up to one
# full suite per mutant (a survivor runs the whole suite), so it is run by hand, not by CI or ctest.
# Results are recorded in docs/reliability.md.
#
# Exit status: 0 when every mutant was killed, 1 when some survived or were invalid, 2 when the run could
# not start (bad mutants file, unknown ID, baseline build or suite failing).
set -euo pipefail

repo=$(git -C "$(dirname "${BASH_SOURCE[0]}")" rev-parse --show-toplevel)
rev=${SWZ_MUTANTS_REV:-HEAD}
workdir=${SWZ_MUTANTS_DIR:-/tmp/swz-mutants}

mutants_file="$repo/tools/mutants.txt"
if [ $# -gt 0 ] && [ -f "$1" ]; then
  mutants_file=$1
  shift
fi

die() {
  echo "mutants.sh: $*" >&2
  exit 2
}

[ -f "$mutants_file" ] || die "no mutants file $mutants_file"
mutants_file=$(realpath "$mutants_file")
rev_short=$(git -C "$repo" rev-parse --short --verify --quiet "$rev^{commit}") || die "'$rev' is not a commit"
# The work directory's src/, build/, ... are deleted: never the repository's, nor a folder holding it.
workdir=$(realpath -m "$workdir")
case "$workdir/" in "$repo/"* | / | "$HOME/") die "refusing work directory $workdir (inside the repository, or / or ~)" ;; esac
case "$repo/" in "$workdir/"*) die "refusing work directory $workdir (it holds the repository)" ;; esac
mkdir -p "$workdir"
helper="$workdir/mutants_helper.py"

# The mutants file's parser and the literal replacement (bytes, so line endings and encodings stay).
cat > "$helper" <<'PY'
import re
import sys

KEYS = ["id", "file", "why", "from", "to"]


def parse(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, current = [], []
    for line in lines + ["---"]:
        if line.rstrip("\r") == "---":
            if any(l.strip() for l in current):
                blocks.append(current)
            current = []
        else:
            current.append(line.rstrip("\r"))
    mutants = []
    for number, block in enumerate(blocks, 1):
        block = [l for l in block if l.strip()]
        fields = {}
        for line in block:
            key, sep, value = line.partition(":")
            if not sep or key not in KEYS or key in fields:
                sys.exit(f"{path}: mutant {number}: bad line {line!r}")
            fields[key] = value[1:] if value.startswith(" ") else value
        if list(fields) != KEYS:
            sys.exit(f"{path}: mutant {number}: expected the lines {', '.join(KEYS)}, in that order")
        if not re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", fields["id"]):
            sys.exit(f"{path}: mutant {number}: id {fields['id']!r} is not short-kebab-case")
        if any(m["id"] == fields["id"] for m in mutants):
            sys.exit(f"{path}: mutant {number}: id {fields['id']!r} appears twice")
        if not fields["from"] or fields["from"] == fields["to"]:
            sys.exit(f"{path}: mutant {fields['id']}: from is empty or equal to to")
        mutants.append(fields)
    return mutants


def occurrences(haystack, needle):
    count, at = 0, haystack.find(needle)
    while at >= 0:  # overlapping occurrences count too
        count += 1
        at = haystack.find(needle, at + 1)
    return count


def main():
    command, path = sys.argv[1], sys.argv[2]
    if command == "first-failure":  # the first failing test of the ctest log PATH
        with open(path, encoding="utf-8", errors="replace") as f:
            log = f.read()
        # Progress lines, in the order the tests ended: "12/80 Test  #7: name ....***Failed  0.1 sec".
        progress = re.search(r"Test\s+#\d+: (\S+) \.*\s*\*\*\*", log)
        # The summary: "The following tests FAILED:" then "\t  7 - name (Failed)".
        summary = re.search(r"The following tests FAILED:\s*\n\s*\d+ - (.+?) \(", log)
        print(progress.group(1) if progress else summary.group(1) if summary else "?")
        return
    mutants = {m["id"]: m for m in parse(path)}
    if command == "ids":  # every id, in the file's order
        print("\n".join(mutants))
    elif command == "file":  # the file of mutant ID
        print(mutants[sys.argv[3]]["file"])
    elif command == "apply":  # apply mutant ID to the tree at ROOT; exit 3 (and why) when invalid
        m, root = mutants[sys.argv[3]], sys.argv[4]
        target = f"{root}/{m['file']}"
        try:
            with open(target, "rb") as f:
                text = f.read()
        except OSError:
            print(f"{m['file']} not found")
            sys.exit(3)
        old, new = m["from"].encode("utf-8"), m["to"].encode("utf-8")
        n = occurrences(text, old)
        if n != 1:
            print(f"from occurs {n} times in {m['file']}, not once")
            sys.exit(3)
        with open(target, "wb") as f:
            f.write(text.replace(old, new, 1))
    else:
        sys.exit(f"unknown command {command}")


main()
PY

helper_run() {
  python3 "$helper" "$@"
}

all_ids=$(helper_run ids "$mutants_file") || die "cannot read $mutants_file"
[ -n "$all_ids" ] || die "no mutants in $mutants_file"
if [ $# -gt 0 ]; then
  ids=("$@")
  for id in "${ids[@]}"; do
    grep -qxF -- "$id" <<< "$all_ids" || die "no mutant '$id' in $mutants_file"
  done
else
  mapfile -t ids <<< "$all_ids"
fi

src="$workdir/src"
build="$workdir/build"
logs="$workdir/logs"
pristine="$workdir/pristine"

echo "mutants.sh: ${#ids[@]} mutant(s) from $mutants_file on $rev ($rev_short)"
echo "mutants.sh: work directory $workdir"

# A fresh copy (current mtimes, -m: the incremental builds compare them), a fresh build directory.
rm -rf "$src" "$build" "$logs" "$pristine"
mkdir -p "$src" "$logs" "$pristine"
git -C "$repo" archive "$rev" | tar -x -m -C "$src"
# The npm test tools (tools/install-deps.sh) are installed, not tracked: the copy uses the repository's,
# or the suite's gltf_validate and viewers fail on the unmutated copy.
if [ -d "$repo/tools/node_modules" ]; then ln -s "$repo/tools/node_modules" "$src/tools/node_modules"; fi

cd "$workdir"
echo "mutants.sh: configuring and building the unmutated copy (log: $logs/baseline.build.log)"
if ! { cmake -S src -B build -DCMAKE_BUILD_TYPE=Release -DSWZ_BUILD_TESTS=ON &&
  cmake --build build -j2; } > "$logs/baseline.build.log" 2>&1; then
  tail -n 30 "$logs/baseline.build.log" >&2
  die "the unmutated copy does not build (see $logs/baseline.build.log)"
fi
echo "mutants.sh: running the unmutated suite (log: $logs/baseline.ctest.log)"
baseline_start=$(date +%s)
if ! ctest --test-dir build -j2 --timeout 600 > "$logs/baseline.ctest.log" 2>&1; then
  grep -A 1000 'The following tests FAILED' "$logs/baseline.ctest.log" >&2 || tail -n 30 "$logs/baseline.ctest.log" >&2
  die "the unmutated suite fails: fix it first (see $logs/baseline.ctest.log)"
fi
echo "mutants.sh: baseline green in $(($(date +%s) - baseline_start)) s"

# Interrupted (^C) mid-mutant: put the file back, so that the copy is left unmutated.
current=""
restore_current() {
  if [ -n "$current" ]; then
    cp "$pristine/$current" "$src/$current"
    touch "$src/$current"
    current=""
  fi
}
trap restore_current EXIT
trap 'exit 130' INT TERM

rows=()
killed=0
survived=0
invalid=0
for id in "${ids[@]}"; do
  file=$(helper_run file "$mutants_file" "$id")
  start=$(date +%s)
  if [ -f "$src/$file" ]; then
    mkdir -p "$pristine/$(dirname "$file")"
    cp "$src/$file" "$pristine/$file"
  fi
  failing=""
  if ! why=$(helper_run apply "$mutants_file" "$id" "$src"); then
    outcome="invalid ($why)"
    invalid=$((invalid + 1))
  else
    current=$file
    # Without the previous run's cost data ctest runs the tests in their order (the unit tests first,
    # seconds each) instead of the longest first (soak, mesh_cli: minutes before the first verdict).
    rm -f build/Testing/Temporary/CTestCostData.txt
    if ! cmake --build build -j2 > "$logs/$id.build.log" 2>&1; then
      outcome="invalid (does not compile)"
      invalid=$((invalid + 1))
    elif ctest --test-dir build -j2 --stop-on-failure --timeout 600 > "$logs/$id.ctest.log" 2>&1; then
      outcome="survived"
      survived=$((survived + 1))
    else
      outcome="killed"
      failing=$(helper_run first-failure "$logs/$id.ctest.log")
      killed=$((killed + 1))
    fi
    # Restore the original: cp gives it a new mtime, so the next build recompiles it (touch to be sure).
    restore_current
  fi
  seconds=$(($(date +%s) - start))
  case $outcome in
    killed) echo "mutant $id: killed by $failing ($seconds s)" ;;
    *) echo "mutant $id: $outcome ($seconds s)" ;;
  esac
  rows+=("| $id | $file | $outcome | ${failing:--} | $seconds |")
done

# Leave the copy's build unmutated for whoever looks at it next.
cmake --build build -j2 > "$logs/restored.build.log" 2>&1 || echo "mutants.sh: warning: the restored copy does not build" >&2

total=${#ids[@]}
{
  echo "Mutants of $rev ($rev_short) from $(basename "$mutants_file"), $(date -u +%Y-%m-%dT%H:%MZ)"
  echo
  echo "| id | file | outcome | first failing test | seconds |"
  echo "| --- | --- | --- | --- | --- |"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Totals: $total mutants, $killed killed, $survived survived, $invalid invalid."
} > "$workdir/mutants.md"
echo
cat "$workdir/mutants.md"
echo
echo "mutants.sh: summary written to $workdir/mutants.md"

if [ "$survived" -eq 0 ] && [ "$invalid" -eq 0 ]; then
  exit 0
fi
exit 1
