#!/usr/bin/env bash
# tools/plot_swz.py turns a run's table into a PNG and an SVG, and refuses a folder without a table.
set -u
swz="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$swz" run --z-min 0.3 --z-max 1.2 --z-step 0.05 --angle-step 1 --cylinder-height 0.2 --out "$tmp/r" > /dev/null || exit 1
tools/plot_swz.py "$tmp/r" > /dev/null || { echo "FAIL: plot exit code"; exit 1; }
head -c 8 "$tmp/r/swz_fig5.png" | od -An -c | grep -q "P   N   G" || { echo "FAIL: not a PNG"; exit 1; }
grep -q "<svg" "$tmp/r/swz_fig5.svg" || { echo "FAIL: not an SVG"; exit 1; }
tools/plot_swz.py "$tmp/r" --limiting-poses --swz "$swz" > "$tmp/limits.txt" || { echo "FAIL: limiting poses exit code"; exit 1; }
for level in s1 s2 s3; do
  head -c 8 "$tmp/r/limiting_$level.png" | od -An -c | grep -q "P   N   G" || { echo "FAIL: no limiting_$level.png"; exit 1; }
  /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['reachable'], d" \
    "$tmp/r/limiting_$level.json" || { echo "FAIL: limiting_$level pose not reachable"; exit 1; }
done
mkdir "$tmp/empty"
tools/plot_swz.py "$tmp/empty" > /dev/null 2> "$tmp/err.txt"
[ $? -eq 2 ] && [ "$(wc -l < "$tmp/err.txt")" -eq 1 ] || { echo "FAIL: missing table not refused in one line"; exit 1; }
[ ! -e "$tmp/empty/swz_fig5.png" ] || { echo "FAIL: wrote a plot without a table"; exit 1; }
echo "plot: 7 passed, 0 failed"
