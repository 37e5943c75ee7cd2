#!/usr/bin/env bash
# tools/plot_swz.py turns a run's table into a PNG and an SVG, and refuses a folder without a table.
# Usage: plot_test.sh PATH/TO/swz   (run from the repository root)
source "$(dirname "$0")/cli_common.sh"
"$swz" run --z-min 0.3 --z-max 1.2 --z-step 0.05 --angle-step 1 --cylinder-height 0.2 --out "$tmp/r" > /dev/null \
  || { fail "run exit code"; report plot; exit 1; }
tools/plot_swz.py "$tmp/r" > /dev/null && pass || fail "plot exit code"
head -c 8 "$tmp/r/swz_fig5.png" | od -An -c | grep -q "P   N   G" && pass || fail "swz_fig5.png is not a PNG"
grep -q "<svg" "$tmp/r/swz_fig5.svg" && pass || fail "swz_fig5.svg is not an SVG"
tools/plot_swz.py "$tmp/r" --limiting-poses --swz "$swz" > "$tmp/limits.txt" && pass || fail "limiting poses exit code"
for level in s1 s2 s3; do
  head -c 8 "$tmp/r/limiting_$level.png" | od -An -c | grep -q "P   N   G" && pass || fail "no limiting_$level.png"
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['reachable'], d" \
    "$tmp/r/limiting_$level.json" && pass || fail "limiting_$level pose not reachable"
done
mkdir "$tmp/empty"
tools/plot_swz.py "$tmp/empty" > /dev/null 2> "$tmp/err.txt"
code=$?
[ "$code" -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] && pass \
  || fail "missing table: exit $code, expected 2 and one line: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/empty/swz_fig5.png" ] && pass || fail "wrote a plot without a table"
report plot
