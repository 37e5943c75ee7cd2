#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws the SWZ in 3-D from `swz boundary`'s output folder: the closed mesh OUT/swz_volume.ply (the S3
region of every slice, coloured by what limits it) and, from OUT/boundary_summary.json, the outline of the
largest proven convex solid beside the paper's centred cylinder. Writes OUT/swz_volume.png and .svg.

Usage: tools/plot_volume.py OUT [--out FILE.png] [--elevation DEG] [--azimuth DEG]
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import swz_results  # noqa: E402

PROG = "plot_volume.py"


class InputProblem(Exception):
    pass


def read_ply(path):
    """Vertices (x, y, z, r, g, b) and triangles of an ASCII PLY as swz writes it (assimp's exporter)."""
    try:
        with open(path) as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise InputProblem(f"{path}: cannot read: {e.strerror} (run swz boundary first)")
    if not lines or lines[0].strip() != "ply" or "format ascii 1.0" not in lines[1]:
        raise InputProblem(f"{path}: not an ASCII PLY file")
    n_vertices = n_faces = None
    properties = []
    end = None
    for i, line in enumerate(lines):
        words = line.split()
        if words[:2] == ["element", "vertex"]:
            n_vertices = int(words[2])
        elif words[:2] == ["element", "face"]:
            n_faces = int(words[2])
        elif words[:1] == ["property"] and n_faces is None:
            properties.append(words[-1])
        elif line.strip() == "end_header":
            end = i
            break
    if end is None or n_vertices is None or n_faces is None:
        raise InputProblem(f"{path}: PLY header without vertex and face elements")
    try:
        index = {name: properties.index(name) for name in ("x", "y", "z", "red", "green", "blue")}
    except ValueError:
        raise InputProblem(f"{path}: PLY vertices need x, y, z, red, green, blue")
    vertices, faces = [], []
    try:
        for line in lines[end + 1:end + 1 + n_vertices]:
            v = line.split()
            vertices.append([float(v[index[k]]) for k in ("x", "y", "z")] +
                            [int(v[index[k]]) / 255 for k in ("red", "green", "blue")])
        for line in lines[end + 1 + n_vertices:end + 1 + n_vertices + n_faces]:
            f = [int(w) for w in line.split()]
            if f[0] != 3:
                raise InputProblem(f"{path}: a face that is not a triangle")
            faces.append(f[1:4])
    except (ValueError, IndexError):
        raise InputProblem(f"{path}: truncated or malformed PLY body")
    if len(vertices) != n_vertices or len(faces) != n_faces:
        raise InputProblem(f"{path}: fewer vertices or faces than its header says")
    return vertices, faces


def solid_outline(solid, steps=120):
    """The solid's cross-section boundary (alpha_deg, beta_deg lists) at heave z, as a function of z."""
    kind = solid["kind"]
    if kind == "convex_prism":
        radii = solid["vertex_radius_deg"]
        n = len(radii)
        pts = [(radii[k % n] * math.cos(2 * math.pi * k / n), radii[k % n] * math.sin(2 * math.pi * k / n))
               for k in range(n + 1)]
        return lambda z: pts
    if kind == "elliptic_cylinder":
        a, b, t = solid["a_deg"], solid["b_deg"], math.radians(solid["angle_deg"])
        pts = [(a * math.cos(s) * math.cos(t) - b * math.sin(s) * math.sin(t),
                a * math.cos(s) * math.sin(t) + b * math.sin(s) * math.cos(t))
               for s in (2 * math.pi * i / steps for i in range(steps + 1))]
        return lambda z: pts
    r = solid["radius_deg"]
    lo = solid.get("axis_at_z_min_deg", [0, 0])
    hi = solid.get("axis_at_z_max_deg", [0, 0])

    def at(z):
        s = (z - solid["z_min_m"]) / max(solid["z_max_m"] - solid["z_min_m"], 1e-12)
        c = (lo[0] + s * (hi[0] - lo[0]), lo[1] + s * (hi[1] - lo[1]))
        return [(c[0] + r * math.cos(2 * math.pi * i / steps), c[1] + r * math.sin(2 * math.pi * i / steps))
                for i in range(steps + 1)]
    return at


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", help="output folder of swz boundary")
    parser.add_argument("--out", help="PNG to write (an SVG beside it) [default: FOLDER/swz_volume.png]")
    parser.add_argument("--elevation", type=float, default=22, help="view elevation (deg)")
    parser.add_argument("--azimuth", type=float, default=-58, help="view azimuth (deg)")
    args = parser.parse_args(argv)
    vertices, faces = read_ply(os.path.join(args.folder, "swz_volume.ply"))
    summary_path = os.path.join(args.folder, "boundary_summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        raise InputProblem(f"{summary_path}: cannot read: {e}")
    # One run per folder: the mesh is the one this summary's boundary wrote.
    tables = summary.get("tables_fnv1a64") if isinstance(summary, dict) else None
    try:
        swz_results.check_table(args.folder, "boundary_summary.json", "swz_volume.ply",
                                tables.get("swz_volume.ply") if isinstance(tables, dict) else None)
    except swz_results.ResultsProblem as e:
        raise InputProblem(str(e))
    solids = {s["kind"]: s for s in summary.get("solids", [])}

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    # The file is Y-up, (alpha, beta, z) -> (alpha, z, -beta) in rad and m: back to (alpha, beta) in deg, z.
    d = 180 / math.pi
    p = [(v[0] * d, -v[2] * d, v[1]) for v in vertices]
    fig = plt.figure(figsize=(8.4, 7.2))
    ax = fig.add_subplot(projection="3d")
    polys = [[p[i] for i in f] for f in faces]
    colours = [tuple(sum(vertices[i][3 + c] for i in f) / 3 for c in range(3)) + (0.42,) for f in faces]
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colours, edgecolors="none"))
    handles = []
    for kind, colour, label in (("convex_prism", "darkgreen", "largest convex prism (proven)"),
                                ("centred_cylinder", "black", "centred cylinder (the paper's)")):
        solid = solids.get(kind)
        if solid is None:
            continue
        outline = solid_outline(solid)
        for z in (solid["z_min_m"], solid["z_max_m"]):
            pts = outline(z)
            ax.plot([q[0] for q in pts], [q[1] for q in pts], [z] * len(pts), color=colour, lw=1.6)
        for q in outline(solid["z_min_m"])[::max(1, len(outline(solid["z_min_m"])) // 12)]:
            ax.plot([q[0], q[0]], [q[1], q[1]], [solid["z_min_m"], solid["z_max_m"]], color=colour, lw=0.8)
        gain = solid.get("volume_over_centred_cylinder", 1)
        handles.append(plt.Line2D([], [], color=colour, lw=1.6,
                                  label=f"{label}: {solid['volume_deg2_m']:.0f} deg² m ({gain:.3f}x)"))
    for name, colour in (("ball cone", (0.839, 0.153, 0.157)), ("revolute joint limit", (0.580, 0.404, 0.741)),
                         ("interference", (0.2, 0.2, 0.2)), ("S2", (1.0, 0.498, 0.055)),
                         ("S1 (leg reach)", (0.122, 0.467, 0.706))):
        if any(abs(v[3] - colour[0]) < 0.01 and abs(v[4] - colour[1]) < 0.01 for v in vertices):
            handles.append(plt.Line2D([], [], color=colour, lw=6, alpha=0.6, label=f"S3 limited by {name}"))
    span = max(max(abs(q[0]), abs(q[1])) for q in p)
    ax.set_xlim(-span, span)
    ax.set_ylim(-span, span)
    ax.set_zlim(min(q[2] for q in p), max(q[2] for q in p))
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel("beta (deg)")
    ax.set_zlabel("z (m)")
    ax.view_init(elev=args.elevation, azim=args.azimuth)
    region = summary.get("region", {})
    ax.set_title(f"{summary.get('robot', '')}: the SWZ in 3-D, {region.get('mesh_volume_deg2_m', 0):.0f} deg² m "
                 f"(z {region.get('mesh_z_min_m', 0):.2f}-{region.get('mesh_z_max_m', 0):.2f} m)")
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    out = args.out or os.path.join(args.folder, "swz_volume.png")
    fig.savefig(out, dpi=110, bbox_inches="tight", pad_inches=0.4)
    fig.savefig(os.path.splitext(out)[0] + ".svg", bbox_inches="tight", pad_inches=0.4)
    try:
        swz_results.register_files(args.folder, "boundary_summary.json", [out, os.path.splitext(out)[0] + ".svg"],
                                   summary)
    except swz_results.ResultsProblem as e:
        raise InputProblem(str(e))
    print(f"{PROG}: wrote {out} and {os.path.splitext(out)[0]}.svg")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputProblem as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        sys.exit(2)
