#!/usr/bin/python3
"""Draws the paper's Fig. 5 from a results folder of `swz run`: the radii r_s1, r_s2 and r_s3 of the
disks centred at alpha = beta = 0 against the heave z, the area under r_s3 (the safe working zone) shaded,
and the cylinders of summary.json (if any) as dotted rectangles.

    build/src/swz run --out results && tools/plot_swz.py results       # results/swz_fig5.png and .svg
    tools/plot_swz.py my_results --out docs/images/fig5 --title "My robot"

Reads RESULTS_DIR/slices.csv (columns z_m, r_s1_deg, r_s2_deg and, unless the run had --skip-s3,
r_s3_deg, found by name) and RESULTS_DIR/summary.json (robot.name and branch for the title, unless
--title; the optional key "cylinders" with entries largest_volume, for_height, for_radius, each null or
an object with radius_deg, height_m, z_min_m, z_max_m). Writes PREFIX.png and PREFIX.svg (default
PREFIX: RESULTS_DIR/swz_fig5; a trailing .png or .svg on PREFIX is dropped). Slices whose centre is
unreachable have radius 0 and draw as 0. Any problem with the input gives one line on standard error,
`plot_swz.py: <file>: <problem>`, exit code 2, and nothing written.
Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

PROG = "plot_swz.py"

# The levels, in the order drawn: column, legend label, colour.
LEVELS = [
    ("r_s1_deg", "S1: workspace (loss-type)", "tab:blue"),
    ("r_s2_deg", "S2: gain-type singularity", "tab:orange"),
    ("r_s3_deg", "S3: interference and joint limits", "tab:green"),
]
REQUIRED_COLUMNS = ["z_m", "r_s1_deg", "r_s2_deg"]
SWZ_COLOUR = "#7fc97f"

# The cylinders of summary.json: key, colour, label maker.
CYLINDERS = [
    ("largest_volume", "black",
     lambda c: f"largest volume: {c['radius_deg']:.1f} deg x {c['height_m']:.2f} m"),
    ("for_height", "tab:purple",
     lambda c: f"height {c['height_m']:.2f} m: radius {c['radius_deg']:.1f} deg"),
    ("for_radius", "tab:brown",
     lambda c: f"radius {c['radius_deg']:.1f} deg: height {c['height_m']:.2f} m"),
]
CYLINDER_FIELDS = ["radius_deg", "height_m", "z_min_m", "z_max_m"]


class InputProblem(Exception):
    def __init__(self, path, message):
        super().__init__(f"{path}: {message}")


def fail(message):
    print(f"{PROG}: {message}", file=sys.stderr)
    sys.exit(2)


def parse_number(text):
    """A finite float, or None."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def read_slices(path):
    """Returns (columns present among the levels, {column: [values]}), rows sorted by z."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise InputProblem(path, "no such file")
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputProblem(path, f"cannot read: {e}")
    if not rows or not any(cell.strip() for cell in rows[0]):
        raise InputProblem(path, "empty file (no header line)")
    header = [cell.strip() for cell in rows[0]]
    for name in set(header):
        if name and header.count(name) > 1 and name in REQUIRED_COLUMNS + [c for c, _, _ in LEVELS]:
            raise InputProblem(path, f"column {name} appears {header.count(name)} times")
    for name in REQUIRED_COLUMNS:
        if name not in header:
            raise InputProblem(path, f"missing column {name}")
    wanted = ["z_m"] + [c for c, _, _ in LEVELS if c in header]
    index = {name: header.index(name) for name in wanted}
    data = {name: [] for name in wanted}
    for line_number, row in enumerate(rows[1:], start=2):
        if not row or (len(row) == 1 and not row[0].strip()):
            continue  # a blank line (e.g. at the end)
        if len(row) != len(header):
            raise InputProblem(path, f"line {line_number}: {len(row)} fields, the header has {len(header)}")
        for name in wanted:
            value = parse_number(row[index[name]])
            if value is None:
                raise InputProblem(path, f"line {line_number}: {name} = '{row[index[name]]}' is not a finite number")
            if name != "z_m" and value < 0:
                raise InputProblem(path, f"line {line_number}: {name} = {value} is negative")
            data[name].append(value)
    if not data["z_m"]:
        raise InputProblem(path, "no slices (only a header line)")
    order = sorted(range(len(data["z_m"])), key=lambda i: data["z_m"][i])
    for name in wanted:
        data[name] = [data[name][i] for i in order]
    return [c for c in wanted if c != "z_m"], data


def read_summary(path, need_title):
    """Returns (title or None, [(key, colour, label, cylinder dict)])."""
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except FileNotFoundError:
        raise InputProblem(path, "no such file")
    except json.JSONDecodeError as e:
        raise InputProblem(path, f"malformed JSON: {e}")
    except (OSError, UnicodeDecodeError) as e:
        raise InputProblem(path, f"cannot read: {e}")
    if not isinstance(summary, dict):
        raise InputProblem(path, "not a JSON object")

    title = None
    if need_title:
        robot = summary.get("robot")
        if not isinstance(robot, dict) or not isinstance(robot.get("name"), str):
            raise InputProblem(path, "missing string robot.name (or give --title)")
        if not isinstance(summary.get("branch"), str):
            raise InputProblem(path, "missing string branch (or give --title)")
        title = f"{robot['name']} ({summary['branch']} branch): safe working zone"

    cylinders = []
    block = summary.get("cylinders")
    if block is not None:
        if not isinstance(block, dict):
            raise InputProblem(path, "cylinders is neither an object nor null")
        for key, colour, label in CYLINDERS:
            cylinder = block.get(key)
            if cylinder is None:
                continue
            if not isinstance(cylinder, dict):
                raise InputProblem(path, f"cylinders.{key} is neither an object nor null")
            for field in CYLINDER_FIELDS:
                value = cylinder.get(field)
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                    raise InputProblem(path, f"cylinders.{key}.{field} is missing or not a finite number")
            if cylinder["radius_deg"] < 0 or cylinder["z_max_m"] < cylinder["z_min_m"]:
                raise InputProblem(path, f"cylinders.{key}: negative radius or z_max_m below z_min_m")
            cylinders.append((key, colour, label(cylinder), cylinder))
    return title, cylinders


def place_cylinder_labels(fig, ax, texts):
    """Moves the cylinder labels up (in display space) until none overlaps another or leaves the axes."""
    renderer = fig.canvas.get_renderer()
    placed = []
    for text in texts:
        for _ in range(200):
            box = text.get_window_extent(renderer).expanded(1.0, 1.15)
            if not any(box.overlaps(other) for other in placed):
                break
            x, y = text.get_position()
            x_disp, y_disp = ax.transData.transform((x, y))
            text.set_position(ax.transData.inverted().transform((x_disp, y_disp + 3)))
        placed.append(text.get_window_extent(renderer).expanded(1.0, 1.15))


def draw(levels, data, title, cylinders):
    z = data["z_m"]
    fig, ax = plt.subplots(figsize=(9, 5.4), dpi=150)
    swz_column = "r_s3_deg" if "r_s3_deg" in levels else "r_s2_deg"
    ax.fill_between(z, 0, data[swz_column], color=SWZ_COLOUR, alpha=0.55, linewidth=0, zorder=1)
    handles = []
    for column, label, colour in LEVELS:
        if column in levels:
            (line,) = ax.plot(z, data[column], color=colour, linewidth=1.6, label=label, zorder=3)
            handles.append(line)
    swz_label = "SWZ (area under S3)" if swz_column == "r_s3_deg" else "SWZ (area under S2; no S3 computed)"
    handles.append(Patch(facecolor=SWZ_COLOUR, alpha=0.55, label=swz_label))

    z_lo, z_hi = min(z), max(z)
    if z_hi == z_lo:
        z_lo, z_hi = z_lo - 0.05, z_hi + 0.05
    r_top = max(max(data[c]) for c in levels)
    r_top = max(r_top, max((c["radius_deg"] for _, _, _, c in cylinders), default=0.0))
    ax.set_xlim(z_lo, z_hi)
    ax.set_ylim(0, r_top * 1.08 if r_top > 0 else 1.0)

    # "SWZ" inside the shaded area: at the slice where the area is tallest, at a third of its height.
    swz = data[swz_column]
    peak = max(range(len(z)), key=lambda i: swz[i])
    if swz[peak] > 0:
        ax.text(z[peak], swz[peak] * 0.3, "SWZ", ha="center", va="center", fontsize=13, fontweight="bold",
                color="#1b5e20", zorder=2)

    texts = []
    for _, colour, label, c in cylinders:
        ax.add_patch(Rectangle((c["z_min_m"], 0), c["z_max_m"] - c["z_min_m"], c["radius_deg"], fill=False,
                               edgecolor=colour, linestyle=":", linewidth=1.8, zorder=4))
        texts.append(ax.text(c["z_min_m"], c["radius_deg"], " " + label, ha="left", va="bottom", fontsize=8,
                             color=colour, zorder=5,
                             bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none",
                                       alpha=0.8)))
        handles.append(Rectangle((0, 0), 1, 1, fill=False, edgecolor=colour, linestyle=":", linewidth=1.8,
                                 label="cylinder: " + label))

    ax.set_xlabel("z (m)")
    ax.set_ylabel("radius of the SWZ disk (deg)")
    ax.set_title(title)
    ax.grid(True, color="0.88", linewidth=0.6, zorder=0)
    ax.set_axisbelow(True)
    ax.legend(handles=handles, loc="upper right", fontsize=8.5, framealpha=0.95)
    fig.tight_layout()
    if texts:
        place_cylinder_labels(fig, ax, texts)
    return fig


def save(fig, prefix):
    """Writes PREFIX.png and PREFIX.svg through temporary files, so that a failure leaves neither."""
    targets = [(prefix + ".png", "png", {"Software": None}), (prefix + ".svg", "svg", {"Date": None})]
    temps = []
    try:
        for target, fmt, metadata in targets:
            folder, name = os.path.split(target)
            temp = os.path.join(folder, f".{name}.tmp{os.getpid()}")
            temps.append(temp)
            try:
                fig.savefig(temp, format=fmt, metadata=metadata)
            except OSError as e:
                raise InputProblem(target, f"cannot write: {e.strerror or e}")
        for (target, _, _), temp in zip(targets, temps):
            try:
                os.replace(temp, target)
            except OSError as e:
                raise InputProblem(target, f"cannot write: {e.strerror or e}")
    finally:
        for temp in temps:
            if os.path.exists(temp):
                os.remove(temp)


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("results_dir", metavar="RESULTS_DIR", help="folder written by `swz run --out`")
    parser.add_argument("--out", metavar="PREFIX", help="write PREFIX.png and PREFIX.svg "
                        "(default: RESULTS_DIR/swz_fig5)")
    parser.add_argument("--title", metavar="TEXT", help="figure title "
                        "(default: '<robot.name> (<branch> branch): safe working zone')")
    args = parser.parse_args()

    try:
        if not os.path.isdir(args.results_dir):
            what = "not a folder" if os.path.exists(args.results_dir) else "no such folder"
            raise InputProblem(args.results_dir, what)
        levels, data = read_slices(os.path.join(args.results_dir, "slices.csv"))
        title, cylinders = read_summary(os.path.join(args.results_dir, "summary.json"), args.title is None)
        prefix = args.out if args.out is not None else os.path.join(args.results_dir, "swz_fig5")
        if prefix.lower().endswith((".png", ".svg")):
            prefix = prefix[:-4]
        if not prefix or os.path.basename(prefix) == "":
            raise InputProblem(args.out, "PREFIX names a folder, not a file prefix")
        folder = os.path.dirname(prefix) or "."
        if not os.path.isdir(folder):
            raise InputProblem(folder, "no such folder for the output")
        fig = draw(levels, data, args.title if args.title is not None else title, cylinders)
        save(fig, prefix)
    except InputProblem as e:
        fail(str(e))
    print(f"{prefix}.png\n{prefix}.svg")


if __name__ == "__main__":
    main()
