#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws the paper's Fig. 5 from a results folder of `swz run`: the radii r_s1, r_s2 and r_s3 of the
disks centred at alpha = beta = 0 against the heave z, the area under r_s3 (the safe working zone) shaded,
and the cylinders of summary.json (if any) as dotted rectangles.

    build/src/swz run --out results && tools/plot_swz.py results       # results/swz_fig5.png and .svg
    tools/plot_swz.py my_results --out docs/images/fig5 --title "My robot"

Reads RESULTS_DIR/slices.csv (columns z_m, r_s1_deg, r_s2_deg and, unless the run had --skip-s3,
r_s3_deg, found by name) and RESULTS_DIR/summary.json (robot.name and branch for the title, unless
--title; the optional key "cylinders" with entries largest_volume, for_height, for_radius, each null or
an object with radius_deg, height_m, z_min_m, z_max_m). Writes PREFIX.png and PREFIX.svg (default
PREFIX: RESULTS_DIR/swz_fig5; a trailing .png or .svg on PREFIX is dropped; listed in summary.json's
"files" when they are in RESULTS_DIR). slices.csv must be the table of summary.json (its fingerprint,
tools/swz_results.py), and with --polar the boundary must be of the run's robot, SRDF and branch. Slices whose centre is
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
import textwrap

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "plot_swz"  # the same SVG for the same input
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import swz_results  # noqa: E402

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
        with open(path, newline="", encoding="utf-8-sig") as f:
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


class FreeSpace:
    """A raster of the axes in display pixels marking what is drawn, to put labels where nothing is."""

    PAD = 5  # pixels kept clear around a label

    def __init__(self, fig, ax):
        self.fig, self.ax = fig, ax
        self.renderer = fig.canvas.get_renderer()
        box = ax.bbox
        self.x0, self.y0 = box.x0, box.y0
        self.width, self.height = int(box.width), int(box.height)
        self.occupied = np.zeros((self.height, self.width), dtype=bool)

    def to_pixels(self, xs, ys):
        points = self.ax.transData.transform(np.column_stack([xs, ys]))
        return points[:, 0] - self.x0, points[:, 1] - self.y0

    def mark_polyline(self, xs, ys):
        """Marks a polyline given in data coordinates, densified to one point per pixel."""
        px, py = self.to_pixels(np.asarray(xs, float), np.asarray(ys, float))
        if len(px) > 1:
            steps = np.maximum(1, np.ceil(np.hypot(np.diff(px), np.diff(py)))).astype(int)
            t = np.concatenate([np.arange(n) / n + i for i, n in enumerate(steps)] + [[len(px) - 1]])
            px = np.interp(t, np.arange(len(px)), px)
            py = np.interp(t, np.arange(len(py)), py)
        cols, rows = np.round(px).astype(int), np.round(py).astype(int)
        keep = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height)
        self.occupied[rows[keep], cols[keep]] = True

    def mark_box(self, bbox):
        c0, c1 = int(np.floor(bbox.x0 - self.x0)), int(np.ceil(bbox.x1 - self.x0))
        r0, r1 = int(np.floor(bbox.y0 - self.y0)), int(np.ceil(bbox.y1 - self.y0))
        self.occupied[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = True

    def text_size(self, text):
        extent = text.get_window_extent(self.renderer)
        return int(np.ceil(extent.width)), int(np.ceil(extent.height))

    def free_lower_lefts(self, w, h):
        """Boolean array [row, col]: a w x h box with its lower left corner at (col, row), plus PAD all round,
        lies inside the axes and covers nothing marked."""
        wp, hp = w + 2 * self.PAD, h + 2 * self.PAD
        if wp > self.width or hp > self.height:
            return np.zeros((0, 0), dtype=bool)
        s = np.zeros((self.height + 1, self.width + 1), dtype=np.int64)
        s[1:, 1:] = self.occupied.cumsum(0).cumsum(1)
        count = s[hp:, wp:] - s[:-hp, wp:] - s[hp:, :-wp] + s[:-hp, :-wp]
        return count == 0  # index [row, col] of the padded box; the text starts PAD further in

    def place(self, text, score, allowed=None):
        """Moves `text` (ha=left, va=bottom) to the free position of least score(x0, y0, x1, y1) (arrays, in
        axes pixels), and marks it. Returns its box in axes pixels, or None when nothing is free."""
        w, h = self.text_size(text)
        free = self.free_lower_lefts(w, h)
        if allowed is not None and free.size:
            free &= allowed(w, h, free.shape)
        rows, cols = np.nonzero(free)
        if len(rows) == 0:
            return None
        x0, y0 = cols + self.PAD, rows + self.PAD
        best = int(np.argmin(score(x0, y0, x0 + w, y0 + h)))
        bx, by = x0[best], y0[best]
        xy = self.ax.transData.inverted().transform((bx + self.x0, by + self.y0))
        text.set_position(xy)
        self.occupied[max(by - 2, 0):by + h + 2, max(bx - 2, 0):bx + w + 2] = True
        return bx, by, bx + w, by + h


def draw(levels, data, title, cylinders):
    z = data["z_m"]
    fig, ax = plt.subplots(figsize=(9, 5.4), dpi=150)
    swz_column = "r_s3_deg" if "r_s3_deg" in levels else "r_s2_deg"
    swz = data[swz_column]
    ax.fill_between(z, 0, swz, color=SWZ_COLOUR, alpha=0.55, linewidth=0, zorder=1)
    handles = []
    for column, label, colour in LEVELS:
        if column in levels:
            (line,) = ax.plot(z, data[column], color=colour, linewidth=1.6, label=label, zorder=3, clip_on=False,
                              marker="o" if len(z) == 1 else None)
            handles.append(line)
    swz_label = "SWZ (area under S3)" if swz_column == "r_s3_deg" else "SWZ (area under S2; S3 not computed)"
    if max(swz) == 0:
        swz_label += ": empty"
    handles.append(Patch(facecolor=SWZ_COLOUR, alpha=0.55, label=swz_label))

    z_lo = min([min(z)] + [c["z_min_m"] for _, _, _, c in cylinders])
    z_hi = max([max(z)] + [c["z_max_m"] for _, _, _, c in cylinders])
    if z_hi == z_lo:
        z_lo, z_hi = z_lo - 0.05, z_hi + 0.05
    r_top = max(max(data[c]) for c in levels)
    r_top = max(r_top, max((c["radius_deg"] for _, _, _, c in cylinders), default=0.0))
    ax.set_xlim(z_lo, z_hi)
    ax.set_ylim(0, r_top * 1.08 if r_top > 0 else 1.0)

    edges = []
    for _, colour, _, c in cylinders:
        ax.add_patch(Rectangle((c["z_min_m"], 0), c["z_max_m"] - c["z_min_m"], c["radius_deg"], fill=False,
                               edgecolor=colour, linestyle=":", linewidth=1.8, zorder=4))
        edges.append(([c["z_min_m"], c["z_min_m"], c["z_max_m"], c["z_max_m"]],
                      [0, c["radius_deg"], c["radius_deg"], 0]))

    ax.set_xlabel("z (m)")
    ax.set_ylabel("radius of the SWZ disk (deg)")
    ax.set_title("\n".join(textwrap.wrap(title, 90)) if len(title) > 90 else title)
    ax.grid(True, color="0.88", linewidth=0.6, zorder=0)
    ax.set_axisbelow(True)
    legend = ax.legend(handles=handles, loc="best", fontsize=8.5, framealpha=0.95)
    fig.tight_layout()
    fig.canvas.draw()  # fixes the layout and the legend's place

    space = FreeSpace(fig, ax)
    for column in levels:
        space.mark_polyline(z, data[column])
    for xs, ys in edges:
        space.mark_polyline(xs, ys)
    space.mark_box(legend.get_window_extent(space.renderer))

    # "SWZ" inside the shaded area, as near its centroid as it fits; else outside, pointing at the centroid.
    area = sum((z[i + 1] - z[i]) * (swz[i] + swz[i + 1]) / 2 for i in range(len(z) - 1))
    if area > 0:
        z_bar = sum((z[i + 1] - z[i]) * (z[i] * swz[i] + z[i + 1] * swz[i + 1]) / 2
                    for i in range(len(z) - 1)) / area
        r_bar = sum((z[i + 1] - z[i]) * (swz[i] ** 2 + swz[i + 1] ** 2) / 4 for i in range(len(z) - 1)) / area
        cx, cy = space.to_pixels([z_bar], [r_bar])
        cx, cy = cx[0], cy[0]
        text = ax.text(0, 0, "SWZ", ha="left", va="bottom", fontsize=13, fontweight="bold", color="#1b5e20",
                       zorder=2)
        # The height of the shaded area at each pixel column, in pixels.
        columns = np.arange(space.width) + 0.5
        col_z = ax.transData.inverted().transform(np.column_stack([columns + space.x0,
                                                                   np.full(space.width, space.y0)]))[:, 0]
        _, top = space.to_pixels(col_z, np.interp(col_z, z, swz, left=0, right=0))

        def inside(w, h, shape):
            rows, cols = shape
            lowest_top = np.lib.stride_tricks.sliding_window_view(top, w + 2 * space.PAD).min(axis=1)[:cols]
            # padded box [row, row + h + 2 PAD) must end below the curve
            return (np.arange(rows)[:, None] + h + 2 * space.PAD) <= lowest_top[None, :]

        def near_centroid(x0, y0, x1, y1):
            return np.hypot((x0 + x1) / 2 - cx, (y0 + y1) / 2 - cy)

        if space.place(text, near_centroid, inside) is None:
            box = space.place(text, near_centroid)  # somewhere free, with an arrow to the centroid
            text.remove()
            if box is not None:
                ax.annotate("SWZ", xy=(z_bar, r_bar), xytext=text.get_position(), ha="left", va="bottom",
                            fontsize=13, fontweight="bold", color="#1b5e20", zorder=6,
                            arrowprops=dict(arrowstyle="->", color="#1b5e20", linewidth=1))

    # The cylinders' labels: as near the top edge of their rectangle as they fit, with a leader line when
    # not right at it.
    style = dict(ha="left", va="bottom", fontsize=8, zorder=6)
    for _, colour, label, c in cylinders:
        (xa, xb), (yt, _) = space.to_pixels([c["z_min_m"], c["z_max_m"]], [c["radius_deg"], 0])
        frame = dict(boxstyle="round,pad=0.2", facecolor="white", edgecolor=colour, linewidth=0.6, alpha=0.9)
        text = ax.text(0, 0, label, color=colour, bbox=frame, **style)

        def distance(x0, y0, x1, y1, xa=xa, xb=xb, yt=yt):
            dx = np.maximum(0, np.maximum(x0 - xb, xa - x1))
            dy = np.maximum(0, np.maximum(y0 - yt, yt - y1))
            return np.hypot(dx, dy) + np.where(y1 < yt, 25, 0)  # rather above the edge than below it

        box = space.place(text, distance)
        if box is None:  # nowhere free: just above the top left corner
            text.set_position((c["z_min_m"], c["radius_deg"]))
            continue
        x0, y0, x1, y1 = box
        if distance(*(np.array([v]) for v in box))[0] <= 8:
            continue
        text.remove()
        target_x = min(max((x0 + x1) / 2, xa), xb)
        target = ax.transData.inverted().transform((target_x + space.x0, yt + space.y0))
        ax.annotate(label, xy=target, xytext=text.get_position(), color=colour, bbox=frame,
                    arrowprops=dict(arrowstyle="-", color=colour, linewidth=0.8, shrinkA=0, shrinkB=0),
                    **style)
        start = ax.transData.inverted().transform(((x0 + x1) / 2 + space.x0, (y0 + y1) / 2 + space.y0))
        space.mark_polyline([start[0], target[0]], [start[1], target[1]])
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
    parser.add_argument("--limiting-poses", action="store_true",
                        help="also draw the run's S1, S2, S3 limiting poses (tools/plot_limiting_poses.py)")
    parser.add_argument("--swz", default="build/src/swz", help="the swz program, for --limiting-poses")
    parser.add_argument("--polar", metavar="Z,Z,...",
                        help="also draw polar plots of the safe region per direction at these heights (m) "
                        "from RESULTS_DIR/boundary.csv of `swz boundary` (tools/plot_boundary.py)")
    args = parser.parse_args()

    try:
        if not os.path.isdir(args.results_dir):
            what = "not a folder" if os.path.exists(args.results_dir) else "no such folder"
            raise InputProblem(args.results_dir, what)
        # One run per folder: the table is the summary's (and a boundary drawn beside it, that run's).
        run = swz_results.read_json(os.path.join(args.results_dir, "summary.json"))
        swz_results.check_run_table(args.results_dir, run)
        if args.polar is not None:
            boundary = swz_results.read_json(os.path.join(args.results_dir, "boundary_summary.json"))
            swz_results.check_boundary_of_run(args.results_dir, run, boundary)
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
        for target in (prefix + ".png", prefix + ".svg"):
            if os.path.isdir(target):
                raise InputProblem(target, "is a folder")
        fig = draw(levels, data, args.title if args.title is not None else title, cylinders)
        with swz_results.folder_lock(args.results_dir):  # no picture written while a run writes there
            swz_results.check_unchanged(args.results_dir, "summary.json", run)
            save(fig, prefix)
            swz_results.register_files(args.results_dir, "summary.json", [prefix + ".png", prefix + ".svg"], run,
                                       take_lock=False)
    except (InputProblem, swz_results.ResultsProblem) as e:
        fail(str(e))
    print(f"{prefix}.png\n{prefix}.svg")
    if args.polar is not None:
        import plot_boundary
        try:
            heights = [float(t) for t in args.polar.split(",") if t.strip()]
            if not heights:
                raise ValueError
        except ValueError:
            fail(f"--polar: expected heights in metres, comma-separated, got '{args.polar}'")
        try:
            for path in plot_boundary.draw_polar(args.results_dir, heights):
                print(path)
        except (plot_boundary.InputProblem, swz_results.ResultsProblem) as e:
            fail(str(e))
    if args.limiting_poses:
        import subprocess
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_limiting_poses.py")
        sys.exit(subprocess.run([sys.executable, script, args.results_dir, "--swz", args.swz]).returncode)


if __name__ == "__main__":
    main()
