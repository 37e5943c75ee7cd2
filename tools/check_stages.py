#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The pipeline's direction (docs/architecture.md): a stage of src/ includes only its own headers and those
of the stages to its left. Public headers (include/swz/NAME.h) belong to the stage whose NAME.cpp (or the
source that includes it first) implements them. Exit 1, one line per include against the pipeline.
Usage: tools/check_stages.py [REPO]"""
import pathlib
import re
import sys

ORDER = ["common", "geometry", "model", "io", "kinematics", "collision", "margins", "search", "results", "design", "study", "plan", "cli",
         "python"]
RANK = {s: i for i, s in enumerate(ORDER)}
RANK["python"] = RANK["cli"]  # the Python module and the CLI are siblings: both use the library, not each other
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)

def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    sources = [p for p in (root / "src").rglob("*") if p.suffix in (".h", ".cpp")]
    sources += [p for p in (root / "python").rglob("*") if p.suffix in (".h", ".cpp")]
    def stage_of(p):
        rel = p.relative_to(root).parts
        return "python" if rel[0] == "python" else rel[1]
    # Owner of each public header: the source whose first include it is (its implementation).
    owner = {}
    for p in sources:
        if p.suffix != ".cpp":
            continue
        first = INCLUDE.search(p.read_text())
        if first and first.group(1).startswith("swz/"):
            owner.setdefault(first.group(1), set()).add(stage_of(p))
    bad = []
    public = sorted((root / "include" / "swz").glob("*.h"))
    def stage_of_any(p):
        if p.parent.name == "swz":
            stages = owner.get("swz/" + p.name)
            return min(stages, key=RANK.get) if stages else None
        return stage_of(p)
    for p in sorted(sources) + public:
        stage = stage_of_any(p)
        if stage is None:
            continue  # a header-only public header (angles.h, error.h): checked where it is included
        if stage not in RANK:
            bad.append(f"{p.relative_to(root)}: stage '{stage}' is not in the pipeline (tools/check_stages.py)")
            continue
        for m in INCLUDE.finditer(p.read_text()):
            inc = m.group(1)
            if inc.startswith("swz/"):
                stages = owner.get(inc)
                if not stages:
                    continue  # header-only (angles.h, error.h, ...): any stage may use it
                target = min(stages, key=RANK.get)
            else:
                target = inc.split("/")[0]
                if target not in RANK:
                    continue  # a generated or third-party header
            if RANK[target] > RANK[stage] or (target != stage and RANK[target] == RANK[stage]):
                bad.append(f"{p.relative_to(root)}: includes \"{inc}\" of stage {target}, after {stage} in the pipeline")
    for line in bad:
        print(line)
    if bad:
        print(f"check_stages: {len(bad)} includes against the pipeline " + " -> ".join(ORDER[:-1]) +
              " (docs/architecture.md)", file=sys.stderr)
        return 1
    print(f"check_stages: {len(sources)} files follow the pipeline")
    return 0

sys.exit(main())
