#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The results of `swz optimize` (docs/optimize.md) as a figure: with two or more objectives, every
feasible design in the first two objectives (grey), the Pareto front (line and dots), the best design
(star) and the best design of each objective (diamonds), each front design labelled with its evaluation
id; with one objective, the objective of every design against its evaluation id (grey; infeasible ones
crossed), the best so far per generation (convergence.csv, a step line) and the best design (star).

    build/src/swz optimize robots/optimize_pareto_example.json --out study && tools/plot_optimize.py study

Reads STUDY_DIR/summary.json, evaluations.csv, pareto.csv, convergence.csv (columns found by name).
Writes PREFIX.png and PREFIX.svg (default PREFIX: STUDY_DIR/optimize_pareto). Any problem with the input
gives one line on standard error, `plot_optimize.py: <file>: <problem>`, exit code 2, and nothing written.
Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""

import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "plot_optimize"  # the same SVG for the same input
import matplotlib.pyplot as plt  # noqa: E402

PROG = "plot_optimize.py"


def die(path, problem):
    print(f"{PROG}: {path}: {problem}", file=sys.stderr)
    sys.exit(2)


def read_csv(path, columns):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        die(path, f"cannot read file ({e.strerror})")
    if rows:
        missing = [c for c in columns if c not in rows[0]]
        if missing:
            die(path, "no column " + ", ".join(missing) + " (not a swz optimize table?)")
    return rows


def label(objective):
    column = objective["column"].replace("objective_", "")
    unit = {"_deg2_m": "deg² m", "_deg": "deg", "_m": "m"}
    for suffix, name in unit.items():
        if column.endswith(suffix):
            return f"{column[: -len(suffix)].replace('_', ' ')} ({name}, {objective['goal']})"
    return column


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("study_dir", help="swz optimize's output folder")
    parser.add_argument("--out", help="output prefix (PREFIX.png, PREFIX.svg)")
    args = parser.parse_args()
    d = args.study_dir
    summary_path = os.path.join(d, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except OSError as e:
        die(summary_path, f"cannot read file ({e.strerror})")
    except ValueError as e:
        die(summary_path, f"not valid JSON ({e})")
    if "objectives" not in summary or "pareto" not in summary:
        die(summary_path, "not a swz optimize summary (no objectives, pareto)")
    objectives = summary["objectives"]
    columns = [o["column"] for o in objectives]
    rows = read_csv(os.path.join(d, "evaluations.csv"), ["evaluation_id", "feasible", "pareto"] + columns)
    front = read_csv(os.path.join(d, "pareto.csv"), ["evaluation_id"] + columns)
    best = summary.get("best_design")
    prefix = args.out or os.path.join(d, "optimize_pareto")
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    feasible = [r for r in rows if r["feasible"] == "1"]
    if len(objectives) >= 2:
        x, y = columns[0], columns[1]
        ax.scatter([float(r[x]) for r in feasible], [float(r[y]) for r in feasible], s=10, c="0.75",
                   label=f"feasible designs ({len(feasible)} of {len(rows)})")
        pts = sorted((float(r[x]), float(r[y]), r["evaluation_id"]) for r in front)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-o", color="tab:blue", ms=4,
                label=f"Pareto front ({len(pts)} designs)")
        for px, py, pid in pts:
            ax.annotate(pid, (px, py), textcoords="offset points", xytext=(4, 4), fontsize=7, color="tab:blue")
        for k, (o, column) in enumerate(zip(objectives, columns)):
            pick = max if o["goal"] == "maximize" else min
            if front:
                b = pick(front, key=lambda r: float(r[column]))
                ax.plot(float(b[x]), float(b[y]), "D", color=("tab:green", "tab:purple", "tab:brown")[k % 3], ms=8, mfc="none", mew=1.5,
                        label=f"best {label(o).split(' (')[0]}: evaluation {b['evaluation_id']}")
        ax.set_xlabel(label(objectives[0]))
        ax.set_ylabel(label(objectives[1]))
        if best:
            ax.plot(best["objectives"][x.replace("objective_", "")], best["objectives"][y.replace("objective_", "")],
                    "*", color="tab:red", ms=14, label=f"best design: evaluation {best['evaluation_id']}")
    else:
        c = columns[0]
        ids = [int(r["evaluation_id"]) for r in rows]
        ax.scatter([i for i, r in zip(ids, rows) if r["feasible"] == "1"], [float(r[c]) for r in feasible], s=10,
                   c="0.6", label=f"feasible designs ({len(feasible)} of {len(rows)})")
        bad = [i for i, r in zip(ids, rows) if r["feasible"] != "1"]
        if bad:
            ax.scatter(bad, [0] * len(bad), marker="x", s=10, c="tab:orange", label=f"infeasible ({len(bad)})")
        conv = read_csv(os.path.join(d, "convergence.csv"), ["evaluations", "best_" + c.replace("objective_", "")])
        steps = [(int(r["evaluations"]), float(r["best_" + c.replace("objective_", "")])) for r in conv
                 if r["best_" + c.replace("objective_", "")]]
        if steps:
            ax.step([s[0] for s in steps], [s[1] for s in steps], where="post", color="tab:blue",
                    label="best so far (per generation)")
        if best:
            ax.plot(best["evaluation_id"], best["objectives"][c.replace("objective_", "")], "*", color="tab:red",
                    ms=14, label=f"best design: evaluation {best['evaluation_id']}")
        ax.set_xlabel("evaluation")
        ax.set_ylabel(label(objectives[0]))
    ax.set_title(f"swz optimize: {summary.get('algorithm', '?')}, {summary.get('evaluations', len(rows))} designs, "
                 f"seed {summary.get('seed', '?')}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{prefix}.{ext}", dpi=130)
    print(f"{PROG}: wrote {prefix}.png and {prefix}.svg")


if __name__ == "__main__":
    main()
