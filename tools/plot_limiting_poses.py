#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Pictures of a run's limiting poses: for each of S1, S2, S3, the pose on the limiting ray at the
radius found, in the slice where that radius is largest (the loss-type singular pose, the gain-type
singular pose, and the first interference or joint limit of Fig. 2 / Sec. 3). Uses `swz pose` for the
pose and tools/plot_pose.py for the drawing; writes RESULTS_DIR/limiting_s1.png, _s2.png, _s3.png and
the pose JSON beside each (listed in summary.json's "files"). Refuses a run whose robot (URDF, SRDF)
changed since (tools/swz_results.py).

usage: tools/plot_limiting_poses.py RESULTS_DIR [--swz build/src/swz]
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import swz_results  # noqa: E402
PROG = "plot_limiting_poses.py"


def fail(where, problem):
    print(f"{PROG}: {where}: {problem}", file=sys.stderr)
    sys.exit(2)


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("results_dir", metavar="RESULTS_DIR", help="folder written by `swz run --out`")
    parser.add_argument("--swz", default="build/src/swz", help="the swz program (default: build/src/swz)")
    args = parser.parse_args()
    summary_path = os.path.join(args.results_dir, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
        robot = summary["robot"]["file"]
        srdf = summary["robot"].get("srdf_file") or (summary.get("collision") or {}).get("srdf") or ""
        branch = summary["branch"]
        largest = summary["largest"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(summary_path, f"cannot read the run's summary ({e})")
    # One run per folder: a complete run's summary, its robot files unchanged since (swz pose reads them).
    try:
        swz_results.check_run_table(args.results_dir, summary)
        swz_results.check_robot_unchanged(args.results_dir, summary)
    except swz_results.ResultsProblem as e:
        fail(*str(e).split(": ", 1))
    if not os.access(args.swz, os.X_OK):
        fail(args.swz, "not an executable swz program (give --swz)")
    written = []
    for level in ("s1", "s2", "s3"):
        entry = largest.get(level)
        if not entry:
            continue
        r = entry["radius"]
        radius, direction = math.radians(r["radius_deg"]), math.radians(r["direction_deg"])
        z = entry["z_m"]
        alpha, beta = math.degrees(radius * math.cos(direction)), math.degrees(radius * math.sin(direction))
        command = [args.swz, "pose", robot, "--alpha", f"{alpha:.12g}", "--beta", f"{beta:.12g}",
                   "--z", f"{z:.12g}", "--branch", branch]
        if srdf:
            command += ["--srdf", srdf]
        pose = subprocess.run(command, capture_output=True, text=True)
        if pose.returncode not in (0, 4):  # 4: unsafe (S3 fails at the S1 and S2 radii), report written
            fail(args.swz, pose.stderr.strip() or f"exit code {pose.returncode}")
        json_path = os.path.join(args.results_dir, f"limiting_{level}.json")
        png_path = os.path.join(args.results_dir, f"limiting_{level}.png")
        with open(json_path, "w") as f:
            f.write(pose.stdout)
        what = r["limit"] + (" " + r["leg"] if r.get("leg") else "") + (" " + r["element"] if r.get("element") else "")
        title = (f"{level.upper()} limit at z = {z:.4f} m: {what}\n"
                 f"alpha = {alpha:.3f} deg, beta = {beta:.3f} deg (radius {r['radius_deg']:.3f} deg)")
        plot = subprocess.run([sys.executable, os.path.join(HERE, "plot_pose.py"), "--json", json_path, "--out",
                               png_path, "--title", title, "--urdf", robot, "--side"], capture_output=True, text=True)
        if plot.returncode != 0:
            fail(json_path, plot.stderr.strip() or f"plot_pose.py exit code {plot.returncode}")
        written.append(png_path)
        try:
            swz_results.register_files(args.results_dir, "summary.json", [json_path, png_path], summary)
        except swz_results.ResultsProblem as e:
            fail(*str(e).split(": ", 1))
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
