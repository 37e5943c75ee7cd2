#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Polar plots of the safe region per direction (`swz boundary`), one panel per chosen slice: the S2 and
S3 regions (star polygons, proven whole) filled, the S3 boundary coloured by what limits it in each
direction, the largest convex polygon inside it (its scaled hull, proven too) dotted, and the largest
centred disk (the slice table's r_S3) dashed.

    build/src/swz boundary --out results && tools/plot_boundary.py results --z 0.6,0.9,1.2
    tools/plot_swz.py results --polar 0.6,0.9,1.2      # the same, beside Fig. 5

Reads RESULTS_DIR/boundary.csv (columns z_m, direction_deg, r_s2_deg, r_s3_deg, s3_limit, s3_element,
found by name), after checking it (and boundary_slices.csv) against the fingerprints in
RESULTS_DIR/boundary_summary.json (tools/swz_results.py). Each --z picks the nearest slice of the file.
Writes PREFIX.png and PREFIX.svg (default PREFIX: RESULTS_DIR/swz_boundary; listed in the summary's
"files" when they are in RESULTS_DIR). Any problem with the input gives one line on standard error,
`plot_boundary.py: <file>: <problem>`, exit code 2, and nothing written.
Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "plot_boundary"  # the same SVG for the same input
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import swz_results  # noqa: E402

PROG = "plot_boundary.py"
COLUMNS = ["z_m", "direction_deg", "r_s2_deg", "r_s3_deg", "s3_limit", "s3_element"]
# What limits S3 in a direction: colour and legend label, by limit (and for joint limits, by element).
CAUSES = [
    ("ball cone", "tab:red", lambda lim, el: lim == "joint_limit" and el.startswith("platform_socket")),
    ("revolute joint limit", "tab:purple", lambda lim, el: lim == "joint_limit"),
    ("interference", "black", lambda lim, el: lim == "interference"),
    ("S2 (gain-type singularity)", "tab:orange", lambda lim, el: lim == "s2_sign_change"),
    ("S1 (leg reach)", "tab:blue", lambda lim, el: lim in ("leg_stretched", "leg_folded", "unreachable")),
]
OTHER = ("other", "grey")


class InputProblem(Exception):
    pass


def read_boundary(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputProblem(f"{path}: cannot read ({e.strerror})")
    if not rows:
        raise InputProblem(f"{path}: no rows")
    missing = [c for c in COLUMNS if c not in rows[0]]
    if missing:
        raise InputProblem(f"{path}: missing column {missing[0]}")
    slices = {}
    for n, row in enumerate(rows, start=2):
        try:
            z, w = float(row["z_m"]), float(row["direction_deg"])
            r2, r3 = float(row["r_s2_deg"]), float(row["r_s3_deg"])
        except ValueError:
            raise InputProblem(f"{path}: line {n}: not a number")
        if not all(map(math.isfinite, (z, w, r2, r3))):
            raise InputProblem(f"{path}: line {n}: not finite")
        convex = float(row["r_s3_convex_deg"]) if row.get("r_s3_convex_deg") else None
        slices.setdefault(z, []).append((w, r2, r3, row["s3_limit"], row["s3_element"], convex))
    return slices


def cause_of(limit, element):
    for label, colour, test in CAUSES:
        if test(limit, element):
            return label, colour
    return OTHER


def draw_polar(results_dir, heights, prefix=None):
    """Draws the panels for `heights` (m) from RESULTS_DIR/boundary.csv; returns the files written."""
    # One run per folder: the tables are those of the folder's boundary_summary.json.
    summary = swz_results.read_json(os.path.join(results_dir, "boundary_summary.json"))
    swz_results.check_boundary_tables(results_dir, summary)
    slices = read_boundary(os.path.join(results_dir, "boundary.csv"))
    chosen = []
    for z in heights:
        nearest = min(slices, key=lambda s: abs(s - z))
        if nearest not in chosen:
            chosen.append(nearest)
    fig, axes = plt.subplots(1, len(chosen), subplot_kw={"projection": "polar"},
                             figsize=(4.2 * len(chosen), 4.6), squeeze=False)
    shown = {}
    for ax, z in zip(axes[0], chosen):
        rows = sorted(slices[z])
        w = [math.radians(r[0]) for r in rows] + [math.radians(rows[0][0]) + 2 * math.pi]
        r2 = [r[1] for r in rows] + [rows[0][1]]
        r3 = [r[2] for r in rows] + [rows[0][2]]
        ax.fill(w, r2, color="tab:orange", alpha=0.18, lw=0)
        ax.plot(w, r2, color="tab:orange", lw=0.8)
        ax.fill(w, r3, color="#7fc97f", alpha=0.55, lw=0)
        for k in range(len(rows)):
            label, colour = cause_of(rows[k][3], rows[k][4])
            ax.plot(w[k:k + 2], r3[k:k + 2], color=colour, lw=2.2, solid_capstyle="butt")
            shown.setdefault(label, colour)
        if all(r[5] is not None for r in rows) and max(r[5] for r in rows) > 0:
            hull = [r[5] for r in rows] + [rows[0][5]]
            ax.plot(w, hull, color="darkgreen", ls=":", lw=1.4)
        disk = min(r[2] for r in rows)
        circle = [k * 2 * math.pi / 180 for k in range(181)]
        ax.plot(circle, [disk] * len(circle), "k--", lw=0.9)
        ax.set_title(f"z = {z:.3f} m: disk {disk:.1f} deg, reach {max(r[2] for r in rows):.1f} deg", fontsize=9)
        ax.set_rlabel_position(112.5)
        ax.tick_params(labelsize=7)
        ax.set_xticks([math.radians(a) for a in range(0, 360, 45)])
        ax.set_xticklabels(["+alpha", "", "+beta", "", "-alpha", "", "-beta", ""])
    handles = [plt.Line2D([], [], color="tab:orange", lw=6, alpha=0.4, label="S1 + S2 region"),
               plt.Line2D([], [], color="#7fc97f", lw=6, label="S3 region (the SWZ), proven whole"),
               plt.Line2D([], [], color="darkgreen", ls=":", lw=1.4, label="largest convex polygon (scaled hull)"),
               plt.Line2D([], [], color="black", ls="--", lw=0.9, label="largest centred disk (r_S3)")]
    handles += [plt.Line2D([], [], color=c, lw=2.2, label=f"S3 limited by {l}") for l, c in shown.items()]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle("Safe region per direction (tilt in deg; direction from +alpha towards +beta)", fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 0.95))
    prefix = prefix or os.path.join(results_dir, "swz_boundary")
    for ext in (".png", ".svg"):
        if prefix.endswith(ext):
            prefix = prefix[: -len(ext)]
    written = []
    for ext, options in ((".png", {"dpi": 130}), (".svg", {"metadata": {"Date": None}})):
        temp = prefix + ".tmp" + ext
        fig.savefig(temp, **options)
        os.replace(temp, prefix + ext)
        written.append(prefix + ext)
    plt.close(fig)
    swz_results.register_files(results_dir, "boundary_summary.json", written, summary)
    return written


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("results_dir", metavar="RESULTS_DIR", help="folder written by `swz boundary --out`")
    parser.add_argument("--z", default="0.6,0.9,1.2", help="slices to draw, m, comma-separated (nearest)")
    parser.add_argument("--out", metavar="PREFIX", help="write PREFIX.png and PREFIX.svg")
    args = parser.parse_args()
    try:
        heights = [float(t) for t in args.z.split(",") if t.strip()]
        if not heights or not all(map(math.isfinite, heights)):
            raise ValueError
    except ValueError:
        print(f"{PROG}: --z: expected heights in metres, comma-separated, got '{args.z}'", file=sys.stderr)
        return 2
    try:
        for path in draw_polar(args.results_dir, heights, args.out):
            print(f"wrote {path}")
    except (InputProblem, swz_results.ResultsProblem) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
