#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Soak test (issue 16): random 3-RRS designs, valid and broken, written as URDF files (with STL meshes for
some), each run through `swz run` on a coarse grid. Every design must either compute (exit 0: a complete
slices.csv and summary.json, no partial file, no lock left) or be refused in one line (exit 2: one
"swz: error:" line, no output folder); none may crash, hang (60 s), or write a partial file. Broken
designs of the kinds that must be refused (NaN origin, zero length, an open mesh in the collision list, a
missing mesh, a negative box size) must be refused, and a fair share of the valid ones must compute.

Usage: soak_test.py PATH/TO/swz [--designs N] [--seed S] [--jobs J] [--keep DIR]
"""
import argparse
import concurrent.futures
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

LEG_AZIMUTHS = (0.0, 2 * math.pi / 3, 4 * math.pi / 3)


def box_stl(path, size, open_face=False):
    """A closed box (12 triangles, outward) centred at the origin; open_face drops the +z face."""
    hx, hy, hz = (s / 2 for s in size)
    v = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for k, (a, b, c, d) in enumerate(quads):
        if open_face and k == 5:
            continue
        tris += [(a, b, c), (a, c, d)]
    with open(path, "wb") as f:
        f.write(bytes(80) + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                f.write(struct.pack("<3f", *v[i]))
            f.write(b"\0\0")


def fmt(x):
    return "nan" if isinstance(x, float) and math.isnan(x) else repr(float(x))


def geometry(shape):
    if shape[0] == "box":
        return '<box size="%s %s %s"/>' % tuple(fmt(s) for s in shape[1])
    return '<mesh filename="%s" scale="%s %s %s"/>' % ((shape[1],) + tuple(fmt(s) for s in shape[2]))


def collision(name, xyz, shape):
    return ('<collision name="%s"><origin xyz="%s %s %s" rpy="0 0 0"/><geometry>%s</geometry></collision>'
            % ((name,) + tuple(fmt(c) for c in xyz) + (geometry(shape),)))


def urdf(d):
    """The URDF text of design d (a dict: a, b, l, r, sections, tilt, shapes, axes, origins)."""
    a, b, l, r = d["a"], d["b"], d["l"], d["r"]
    out = ['<?xml version="1.0"?>', '<robot name="soak">', '<link name="base_link">']
    for i, az in enumerate(LEG_AZIMUTHS):
        x, y = b * math.cos(az), b * math.sin(az)
        out.append(collision("leg%d_plate" % (i + 1), (x * 0.6, y * 0.6, -0.2), ("box", (0.3, 0.3, 0.03))))
    out.append("</link>")
    for i, az in enumerate(LEG_AZIMUTHS):
        n = i + 1
        bx, by = d["origins"][i] if d.get("origins") else (b * math.cos(az), b * math.sin(az))
        axis = d["axes"][i]
        out += [
            '<joint name="leg%d_active_joint" type="revolute"><parent link="base_link"/>'
            '<child link="leg%d_active_link"/><origin xyz="%s %s 0" rpy="0 0 %s"/><axis xyz="0 %s 0"/>'
            '<limit lower="-0.7" upper="1.9" effort="400" velocity="1.5"/></joint>'
            % (n, n, fmt(bx), fmt(by), fmt(az), fmt(axis)),
            '<link name="leg%d_active_link">%s</link>' % (n, collision("leg%d_active_bar" % n, (l / 2, 0, 0), d["active_shape"])),
            '<joint name="leg%d_passive_joint" type="revolute"><parent link="leg%d_active_link"/>'
            '<child link="leg%d_passive_link"/><origin xyz="%s 0 0" rpy="0 0 0"/><axis xyz="0 %s 0"/>'
            '<limit lower="-0.52" upper="2.6" effort="0" velocity="6"/></joint>' % (n, n, n, fmt(l), fmt(axis)),
            '<link name="leg%d_passive_link">%s</link>' % (n, collision("leg%d_passive_beam" % n, (r / 2, 0, 0), d["passive_shape"])),
            '<joint name="leg%d_ball_joint" type="fixed"><parent link="leg%d_passive_link"/>'
            '<child link="leg%d_ball"/><origin xyz="%s 0 0" rpy="0 1.5707963267948966 0"/></joint>' % (n, n, n, fmt(r)),
            '<link name="leg%d_ball"/>' % n,
        ]
    out += ['<joint name="platform_joint" type="floating"><parent link="base_link"/><child link="platform_link"/>'
            '<origin xyz="0 0 %s" rpy="0 0 0"/></joint>' % fmt(0.8 * (l + r)),
            '<link name="platform_link">%s</link>' % collision("platform_hub", (0, 0, 0), ("box", (a * 0.5, a * 0.5, 0.04)))]
    for i, az in enumerate(LEG_AZIMUTHS):
        n = i + 1
        out += ['<joint name="platform_socket%d_joint" type="fixed"><parent link="platform_link"/>'
                '<child link="platform_socket%d"/><origin xyz="%s %s 0" rpy="0 0 %s"/></joint>'
                % (n, n, fmt(a * math.cos(az)), fmt(a * math.sin(az)), fmt(az)),
                '<link name="platform_socket%d">%s</link>' % (n, collision("platform_socket%d_housing" % n, (0, 0, 0), ("box", (0.08, 0.08, 0.08))))]
    out.append("</robot>")
    return "\n".join(out) + "\n"


def random_design(rng, kind, folder):
    d = {
        "a": rng.uniform(0.3, 0.7), "b": rng.uniform(0.3, 0.7), "l": rng.uniform(0.4, 0.9), "r": rng.uniform(0.5, 1.0),
        "axes": [-1, -1, -1],
    }
    section = rng.uniform(0.03, 0.1)
    d["active_shape"] = ("box", (d["l"] + 0.1, section, section))
    d["passive_shape"] = ("box", (d["r"] + 0.05, section * 0.8, section * 1.2))
    if kind == "valid_mesh":  # the active bar as a closed STL box, maybe mirrored by its scale
        box_stl(os.path.join(folder, "bar.stl"), d["active_shape"][1])
        d["active_shape"] = ("mesh", "bar.stl", (rng.choice((1, -1)), 1, 1))
    elif kind == "open_mesh":
        box_stl(os.path.join(folder, "bar.stl"), d["active_shape"][1], open_face=True)
        d["active_shape"] = ("mesh", "bar.stl", (1, 1, 1))
    elif kind == "missing_mesh":
        d["active_shape"] = ("mesh", "no_such_bar.stl", (1, 1, 1))
    elif kind == "zero_length":
        d[rng.choice(("l", "r", "a"))] = 0.0
    elif kind == "nan_origin":
        origins = [(d["b"] * math.cos(az), d["b"] * math.sin(az)) for az in LEG_AZIMUTHS]
        k = rng.randrange(3)
        origins[k] = (float("nan"), origins[k][1])
        d["origins"] = origins
    elif kind == "negative_box":
        d["passive_shape"] = ("box", (d["r"], -section, section))
    elif kind == "mirrored_leg":  # one leg's joint axes flipped: a mirrored leg (refused or computed)
        d["axes"][rng.randrange(3)] = 1
    elif kind == "moved_leg":  # one leg's base joint moved off the circle (legs no longer alike)
        origins = [(d["b"] * math.cos(az), d["b"] * math.sin(az)) for az in LEG_AZIMUTHS]
        origins[1] = (origins[1][0] * 1.2, origins[1][1])
        d["origins"] = origins
    return d


# Kind, how many of 500, whether it must be refused (True), must compute is never required one by one.
KINDS = [("valid_box", 300, False), ("valid_mesh", 60, False), ("open_mesh", 20, True), ("missing_mesh", 20, True),
         ("zero_length", 25, True), ("nan_origin", 25, True), ("negative_box", 20, True), ("mirrored_leg", 15, False),
         ("moved_leg", 15, False)]


def run_one(swz, work, index, kind, seed):
    rng = random.Random(seed * 100003 + index)
    folder = os.path.join(work, "d%03d" % index)
    os.makedirs(folder)
    d = random_design(rng, kind, folder)
    path = os.path.join(folder, "design.urdf")
    with open(path, "w") as f:
        f.write(urdf(d))
    out = os.path.join(folder, "out")
    # The random designs have no SRDF, on purpose: every pair of links is checked, no ball cones.
    command = [swz, "run", path, "--no-srdf", "--z-step", "0.2", "--angle-step", "3deg", "--tolerance", "0.5deg",
               "--threads", "1", "--out", out]
    try:
        p = subprocess.run(command, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return index, kind, "hang", "no answer in 60 s: " + " ".join(command)
    err = p.stderr.strip().splitlines()
    if p.returncode == 0:
        files = sorted(os.listdir(out)) if os.path.isdir(out) else []
        problems = [f for f in files if "partial" in f or f == ".swz.lock"]
        if "slices.csv" not in files or "summary.json" not in files or problems:
            return index, kind, "bad", "exit 0 but the folder holds %s" % files
        return index, kind, "computed", ""
    if p.returncode == 2:
        if len(err) != 1 or not err[0].startswith("swz: error: "):
            return index, kind, "bad", "exit 2 with %d stderr lines: %r" % (len(err), err[:3])
        if os.path.exists(out):
            return index, kind, "bad", "refused but wrote %s" % os.listdir(out)
        return index, kind, "refused", err[0]
    return index, kind, "bad", "exit %d: %r" % (p.returncode, err[-3:])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("swz")
    parser.add_argument("--designs", type=int, default=500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--keep", help="keep the designs in this folder")
    args = parser.parse_args()
    swz = os.path.abspath(args.swz)
    total = sum(n for _, n, _ in KINDS)
    plan = []
    for kind, n, _ in KINDS:
        plan += [kind] * max(1, round(n * args.designs / total))
    work = args.keep or tempfile.mkdtemp(prefix="swz_soak_")
    os.makedirs(work, exist_ok=True)
    must_refuse = {k for k, _, refuse in KINDS if refuse}
    counts = {}
    failures = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for index, kind, outcome, detail in pool.map(lambda a: run_one(swz, work, *a, args.seed),
                                                      list(enumerate(plan))):
            counts.setdefault(kind, {}).setdefault(outcome, 0)
            counts[kind][outcome] += 1
            if outcome in ("bad", "hang"):
                failures.append("design %d (%s): %s" % (index, kind, detail))
            elif kind in must_refuse and outcome != "refused":
                failures.append("design %d (%s): computed, but it must be refused" % (index, kind))
    for kind, _, _ in KINDS:
        if kind in counts:
            print("soak: %-13s %s" % (kind, ", ".join("%s %d" % kv for kv in sorted(counts[kind].items()))))
    valid = sum(counts.get(k, {}).get(o, 0) for k in ("valid_box", "valid_mesh") for o in ("computed", "refused"))
    computed = sum(counts.get(k, {}).get("computed", 0) for k in ("valid_box", "valid_mesh"))
    if valid and computed < 0.5 * valid:
        failures.append("only %d of %d valid designs computed (at least half expected)" % (computed, valid))
    for line in failures[:20]:
        print("FAIL: " + line)
    print("soak: %d designs, %d failures (designs in %s)" % (len(plan), len(failures), work))
    if not args.keep and not failures:
        shutil.rmtree(work)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
