#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmark of swz plan (issue 34, docs/benchmarks.md): random start/goal pairs drawn inside the whole S3
region of a `swz boundary` folder (not only its cylinder): a heave uniform over the region's levels, a
direction uniform, a tilt uniform in the disk up to the smaller radius of the two levels about that heave
in that direction (interpolated between the neighbouring directions), kept only when the pose verdict
says safe (swz.pose_report). Each pair is planned by swz.plan with the box of the region (as
`swz plan --results`), and reports the share solved with a proven path, the planning CPU time (median,
worst), how often the straight segment was proven (no planning needed), and the path length against the
straight line's where the straight line is safe (proven).

Usage: PYTHONPATH=build/python tools/bench_plan.py RESULTS [--pairs 100] [--seed 1] [--time-budget 1]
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
    a = p.parse_args()
    robot = swz.load_robot(a.robot)
    zs, levels = region(a.results + "/boundary.csv")
    live = [z for z in zs if max(r for _, r in levels[z]) > 0]
    step = zs[1] - zs[0]
    bounds = {"tilt_max_rad": math.radians(min(89, 1.1 * max(r for z in live for _, r in levels[z]) + 2)),
              "z_min_m": live[0] - step, "z_max_m": live[-1] + step}
    rng = random.Random(a.seed)

    def sample():
        while True:
            z = rng.uniform(live[0], live[-1])
            lo = max(zz for zz in zs if zz <= z + 1e-12)
            hi = min(zz for zz in zs if zz >= z - 1e-12)
            w = rng.uniform(0, 360)
            r_max = min(radius_at(levels[lo], w), radius_at(levels[hi], w))
            if r_max <= 0:
                continue
            t = r_max * math.sqrt(rng.random())
            x = (math.radians(t * math.cos(math.radians(w))), math.radians(t * math.sin(math.radians(w))), z)
            if swz.pose_report(robot, *x)["verdict"]["safe"]:
                return x

    solved, straight, cpu, ratios, failures = 0, 0, [], [], []
    for k in range(a.pairs):
        s, g = sample(), sample()
        try:
            plan = swz.plan(robot, [s, g], time_budget_s=a.time_budget, iterations=a.iterations, seed=a.seed,
                            bounds=bounds)
        except RuntimeError as e:
            failures.append((k, s, g, str(e)))
            continue
        leg = plan["legs"][0]
        solved += 1
        cpu.append(leg["planning_cpu_s"])
        if leg["method"] == "straight":
            straight += 1
        else:
            # The straight line's length where it is safe: proven by the proof (swz.check_path).
            proof = swz.check_path(robot, [s, g], angle_step_rad=math.radians(1), z_step_m=0.01)[0]["proof"]
            if proof == "proven_safe":
                ratios.append(plan["length"] / plan["straight_length"])
    print(f"pairs {a.pairs}, solved with a proven path {solved} ({100.0 * solved / a.pairs:.1f} %), "
          f"straight (segment proof) {straight}, planned {solved - straight}")
    if cpu:
        print(f"planning CPU per pair: median {statistics.median(cpu):.4f} s, "
              f"90th percentile {sorted(cpu)[int(0.9 * (len(cpu) - 1))]:.3f} s, worst {max(cpu):.3f} s")
    planned = [c for c in cpu]
    if ratios:
        print(f"planned pairs whose straight line is safe but was not proven by the first proof: {len(ratios)}, "
              f"length / straight median {statistics.median(ratios):.3f}")
    print("length / straight line, all solved pairs: 1.000 for the straight ones")
    for f in failures:
        print("not solved:", f)
    return 0 if solved >= 0.95 * a.pairs else 1


sys.exit(main())
