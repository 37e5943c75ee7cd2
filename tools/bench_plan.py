#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark of swz plan (issue 34, docs/benchmarks.md): random start/goal pairs drawn inside the whole S3
region of a `swz boundary` folder (not only its cylinder): a heave uniform over the region's levels, a
direction uniform, a tilt uniform in the disk up to the smaller radius of the two levels about that heave
in that direction (interpolated between the neighbouring directions), kept only when the pose verdict
says safe (swz.pose_report). Each pair is planned by swz.plan with the box of the region (as
`swz plan --results`), and reports the share solved with a proven path within the budget, the planning
CPU time (median, 90th percentile, worst), how often the straight segment was proven (no planning), and
for the planned pairs their path length against the straight line's, and whether the straight line is
safe by the dense check (swz.check_path at 0.05 deg / 0.5 mm).

--hard draws both poses on the region's levels at low heaves (z in 0.45 .. 0.55 m), in the outer part of
their lobes (tilt at least 70 % of the level's radius there), and keeps only the pairs whose straight
segment the segment proof does not prove (about 1 in 50 there; almost none elsewhere in the region): the
planner's own figures.

Usage: PYTHONPATH=build/python tools/bench_plan.py RESULTS [--pairs 100] [--seed 1] [--time-budget 1] [--hard]
"""
import argparse
import csv
import math
import random
import statistics
import sys

import swz


def region(path):
    levels = {}
    for row in csv.DictReader(open(path)):
        levels.setdefault(float(row["z_m"]), []).append((float(row["direction_deg"]), float(row["r_s3_deg"])))
    zs = sorted(levels)
    return zs, {z: sorted(v) for z, v in levels.items()}


def radius_at(rays, w_deg):
    """The star polygon's radius at direction w (deg), linear between its vertices (a lower bound of the
    polygon's boundary is not needed: the verdict decides)."""
    n = len(rays)
    step = 360.0 / n
    k = int(w_deg // step) % n
    f = (w_deg - rays[k][0]) / step
    return (1 - f) * rays[k][1] + f * rays[(k + 1) % n][1]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("results")
    p.add_argument("--robot", default="robots/3rrs_iztech.urdf")
    p.add_argument("--pairs", type=int, default=100)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--time-budget", type=float, default=1.0)
    p.add_argument("--iterations", type=int, default=300)
    p.add_argument("--hard", action="store_true")
    a = p.parse_args()
    robot = swz.load_robot(a.robot)
    zs, levels = region(a.results + "/boundary.csv")
    live = [z for z in zs if max(r for _, r in levels[z]) > 0]
    step = zs[1] - zs[0]
    bounds = {"tilt_max_rad": math.radians(min(89, 1.1 * max(r for z in live for _, r in levels[z]) + 2)),
              "z_min_m": live[0] - step, "z_max_m": live[-1] + step}
    rng = random.Random(a.seed)

    t_lo = 0.7 if a.hard else 0.0
    hard_levels = [z for z in live if 0.45 - 1e-9 <= z <= 0.55 + 1e-9]

    def sample():
        while True:
            z = rng.choice(hard_levels) if a.hard else rng.uniform(live[0], live[-1])
            lo = max(zz for zz in zs if zz <= z + 1e-12)
            hi = min(zz for zz in zs if zz >= z - 1e-12)
            w = rng.uniform(0, 360)
            r_max = min(radius_at(levels[lo], w), radius_at(levels[hi], w))
            if r_max <= 0:
                continue
            t = r_max * math.sqrt(rng.uniform(t_lo * t_lo, 1))
            x = (math.radians(t * math.cos(math.radians(w))), math.radians(t * math.sin(math.radians(w))), z)
            if swz.pose_report(robot, *x)["verdict"]["safe"]:
                return x

    solved, straight, cpu, planned_cpu, ratios, straight_safe, failures = 0, 0, [], [], [], 0, []
    drawn = 0

    def pair():
        nonlocal drawn
        while True:
            s, g = sample(), sample()
            drawn += 1
            if not a.hard:
                return s, g
            proof = swz.check_path(robot, [s, g], angle_step_rad=math.radians(4), z_step_m=0.05)[0]["proof"]
            if proof != "proven_safe":
                return s, g

    for k in range(a.pairs):
        s, g = pair()
        try:
            plan = swz.plan(robot, [s, g], time_budget_s=a.time_budget, iterations=a.iterations, seed=a.seed,
                            bounds=bounds)
        except RuntimeError as e:
            failures.append((k, s, g, str(e)))
            continue
        leg = plan["legs"][0]
        solved += 1
        cpu.append(leg["planning_cpu_s"])
        if leg["method"] in ("straight", "solid"):
            straight += 1
        else:
            planned_cpu.append(leg["planning_cpu_s"])
            ratios.append(plan["length"] / plan["straight_length"])
            dense = swz.check_path(robot, [s, g], angle_step_rad=math.radians(0.2), z_step_m=2e-3)[0]
            straight_safe += dense["verified_safe"]

    def spread(values):
        values = sorted(values)
        return (f"median {statistics.median(values):.4f} s, 90th percentile {values[int(0.9 * (len(values) - 1))]:.4f} s, "
                f"worst {values[-1]:.4f} s")

    print(f"pairs {a.pairs} (of {drawn} drawn), solved with a proven path {solved} ({100.0 * solved / a.pairs:.1f} %), "
          f"straight (segment proof) {straight}, planned {solved - straight}")
    if cpu:
        print(f"planning CPU per pair: {spread(cpu)}")
    if planned_cpu:
        print(f"planned pairs: CPU {spread(planned_cpu)}; length / straight line: median "
              f"{statistics.median(ratios):.3f}, worst {max(ratios):.3f}; straight line safe by the dense "
              f"check (not proven) {straight_safe} of {len(ratios)}")
    for f in failures:
        print("not solved:", f)
    return 0 if solved >= 0.95 * a.pairs else 1


sys.exit(main())
