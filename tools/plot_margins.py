#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The price of safety from `swz margins`'s folder (OUT/margins.csv): one panel per margin, the certified
cylinders' radius (the largest-volume one and the widest of the height asked) and the largest-volume
cylinder's volume against that margin, the others at 0. Writes OUT/margins.png and .svg (or --out FILE).

Usage: tools/plot_margins.py OUT [--out FILE.png]
"""
import argparse
import csv
import os
import sys

PROG = "plot_margins.py"


def read_table(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{PROG}: {path}: cannot read: {e.strerror} (run swz margins first)")
    if not rows or "varied" not in rows[0]:
        sys.exit(f"{PROG}: {path}: not a table of swz margins (no 'varied' column)")
    return rows


def margin_column(header, kind):
    """The column of a margin kind: its name and unit ("clearance" -> "clearance_m")."""
    for column in header:
        if column == kind or (column.startswith(kind + "_") and column != "pose_margin_m"):
            return column
    sys.exit(f"{PROG}: no column for the margin '{kind}'")


def axis_of(column):
    """The values' scale and axis label: metres shown in mm, degrees as they are."""
    name = column.replace("_", " ")
    if column.endswith("_m"):
        return 1e3, name[:-2] + " (mm)"
    if column.endswith("_deg"):
        return 1.0, name[:-4] + " (deg)"
    return 1.0, name + " (dimensionless)"


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", help="swz margins --out folder (margins.csv)")
    parser.add_argument("--out", help="picture to write [default: FOLDER/margins.png and .svg]")
    args = parser.parse_args()
    rows = read_table(os.path.join(args.folder, "margins.csv"))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kinds = list(dict.fromkeys(r["varied"] for r in rows))
    header = list(rows[0].keys())
    fig, axes = plt.subplots(1, len(kinds), figsize=(4.2 * len(kinds), 3.6), squeeze=False)
    for ax, kind in zip(axes[0], kinds):
        column = margin_column(header, kind)
        scale, label = axis_of(column)
        rs = sorted((r for r in rows if r["varied"] == kind), key=lambda r: float(r[column]))
        x = [float(r[column]) * scale for r in rs]
        ax.plot(x, [float(r["largest_volume_radius_deg"]) for r in rs], "o-", color="tab:blue",
                label="largest-volume cylinder")
        ax.plot(x, [float(r["for_height_radius_deg"]) for r in rs], "s--", color="tab:green",
                label="widest of the height asked")
        ax.set_xlabel(label)
        ax.set_ylabel("cylinder radius (deg)")
        ax.grid(True, alpha=0.3)
        vol = ax.twinx()
        vol.plot(x, [float(r["largest_volume_volume_deg2_m"]) for r in rs], "^:", color="tab:red",
                 label="largest volume")
        vol.set_ylabel("largest volume (deg$^2$ m)", color="tab:red")
        vol.tick_params(axis="y", colors="tab:red")
        ax.set_title(kind.replace("_", " "))
        if ax is axes[0][0]:
            lines = ax.get_legend_handles_labels()[0] + vol.get_legend_handles_labels()[0]
            ax.legend(lines, [h.get_label() for h in lines], fontsize=7, loc="lower left")
    fig.suptitle("The price of safety: certified cylinders under r_s3, each margin alone")
    fig.tight_layout()
    outputs = [args.out] if args.out else [os.path.join(args.folder, "margins.png"),
                                           os.path.join(args.folder, "margins.svg")]
    for path in outputs:
        try:
            fig.savefig(path, dpi=130)
        except OSError as e:
            sys.exit(f"{PROG}: {path}: cannot write: {e.strerror}")
        print(path)


if __name__ == "__main__":
    main()
