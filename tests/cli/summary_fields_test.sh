#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# docs/summary_json.md lists every field of summary.json, and only those: the fields of real summaries
# (a run with every optional part: cross-check, the three cylinders, a singularity margin; and one with none: --skip-s3, rays,
# --no-cylinders, --csv -) against the field column of the document's table.
# Usage: tests/cli/summary_fields_test.sh PATH/TO/swz   (from the repository root)
source "$(dirname "$0")/cli_common.sh"
grid=(--z-min 0.6 --z-max 1.1 --z-step 0.1 --angle-step 1)
"$swz" run "${grid[@]}" --collision both --cylinder-height 0.2 --cylinder-radius 5 --singularity-margin 0.05 \
  --out "$tmp/full" > /dev/null \
  && "$swz" run "${grid[@]}" --skip-s3 --method rays --no-cylinders --csv - --out "$tmp/bare" > /dev/null 2>&1 \
  || { fail "the runs"; report summary_fields; exit 1; }
/usr/bin/python3 - docs/summary_json.md "$tmp/full/summary.json" "$tmp/bare/summary.json" <<'PY' && pass \
  || fail "docs/summary_json.md and summary.json disagree"
import json, re, sys
doc = open(sys.argv[1], encoding="utf-8").read()
rows = [m.group(1) for m in re.finditer(r"^\| `([^`]+)`", doc, re.M)]
rows += [m for line in re.findall(r"^\| (`[^|]+`) \|", doc, re.M) for m in re.findall(r"`([^`]+)`", line)]
documented = sorted(set(rows) - {"field"})
alternatives = {"<level>": "(s1|s2|s3)", "<cylinder>": "(largest_volume|for_height|for_radius)"}
def pattern(field):
    p = re.escape(field).replace(r"\[\]", r"\[\]")
    for key, alt in alternatives.items():
        p = p.replace(re.escape(key), alt)
    return re.compile(p + "$")
patterns = {f: pattern(f) for f in documented}
leaves, every = set(), set()
def walk(j, path):
    if path:
        every.add(path)
    if isinstance(j, dict) and j:
        for k, v in j.items():
            walk(v, f"{path}.{k}" if path else k)
    elif isinstance(j, list) and j and all(isinstance(v, dict) for v in j):
        for v in j:
            walk(v, path + "[]")
    else:
        leaves.add(path)
for path in sys.argv[2:]:
    walk(json.load(open(path)), "")
undocumented = sorted(p for p in leaves if not any(r.match(p) for r in patterns.values()))
unused = sorted(f for f, r in patterns.items() if not any(r.match(p) for p in every))
assert not undocumented, f"fields of summary.json missing from docs/summary_json.md: {undocumented}"
assert not unused, f"fields in docs/summary_json.md that no summary.json has: {unused}"
print(f"{len(leaves)} fields, {len(documented)} rows")
PY
report summary_fields
