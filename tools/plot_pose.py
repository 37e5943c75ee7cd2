#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws one pose of a 3-RRS from the JSON that `swz pose` prints: its collision boxes (translucent,
coloured by link), the legs b_i - a_i - p_i and the platform triangle p_1 p_2 p_3, in the base frame B,
with axes in metres.

    build/src/swz pose --z 0.9 | tools/plot_pose.py --out docs/images/robot_home.png --title "Home pose"
    tools/plot_pose.py --json pose.json --out pose.png --urdf my_robot.urdf

The JSON gives each leg's knee a_i and ball centre p_i but not the active joint centre b_i; b_i is read
from the URDF (--urdf, default robots/3rrs_iztech.urdf): the origin of the leg's active joint (a revolute
joint of the root link), matched by the joint name that the JSON lists first for the leg.
Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""

import argparse
import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg" if "--out" in sys.argv else matplotlib.get_backend())
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

DEFAULT_URDF = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "robots", "3rrs_iztech.urdf")

# Colours by the kind of link (matched on the name), then a cycle for anything else.
KIND_COLOURS = [
    ("socket", "#3b3b3b"),
    ("platform", "#2e9b57"),
    ("active", "#2659bf"),
    ("passive", "#e6801a"),
    ("base", "#7a7f87"),
]
OTHER_COLOURS = ["#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]

# The six faces of a box, as corner indices; corner k has signs from bits of k (x: 1, y: 2, z: 4).
BOX_FACES = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]


def fail(message):
    print(f"plot_pose.py: {message}", file=sys.stderr)
    sys.exit(2)


def link_colour(link, others):
    for kind, colour in KIND_COLOURS:
        if kind in link:
            return colour
    if link not in others:
        others[link] = OTHER_COLOURS[len(others) % len(OTHER_COLOURS)]
    return others[link]


def box_corners(shape):
    centre = np.asarray(shape["centre_m"], dtype=float)
    rotation = np.asarray(shape["rotation"], dtype=float)
    half = np.asarray(shape["half_extents_m"], dtype=float)
    signs = np.array([[1 if k & 1 else -1, 1 if k & 2 else -1, 1 if k & 4 else -1] for k in range(8)])
    return centre + (signs * half) @ rotation.T


def active_joint_origins(urdf_path):
    """Active joint name -> origin (xyz, in B) of every revolute/continuous joint of the root link."""
    try:
        robot = ET.parse(urdf_path).getroot()
    except (OSError, ET.ParseError) as e:
        fail(f"{urdf_path}: cannot read URDF: {e}")
    children = {j.find("child").get("link") for j in robot.iter("joint") if j.find("child") is not None}
    roots = [l.get("name") for l in robot.iter("link") if l.get("name") not in children]
    if len(roots) != 1:
        fail(f"{urdf_path}: expected one root link, found {len(roots)}")
    origins = {}
    for j in robot.iter("joint"):
        parent = j.find("parent")
        if j.get("type") in ("revolute", "continuous") and parent is not None and parent.get("link") == roots[0]:
            origin = j.find("origin")
            xyz = origin.get("xyz", "0 0 0") if origin is not None else "0 0 0"
            origins[j.get("name")] = np.array([float(v) for v in xyz.split()])
    return origins


def draw(ax, pose, legs, elev, azim, label):
    """Boxes, meshes, legs and platform triangle on one 3-D axes; returns link -> colour of the shapes drawn."""
    points = []
    others = {}
    legend = {}
    for shape in pose.get("collision_shapes", []):
        colour = link_colour(shape["link"], others)
        if shape.get("type") == "box":
            corners = box_corners(shape)
            faces = [[corners[k] for k in face] for face in BOX_FACES]
            edges = 0.4
        elif shape.get("type") == "mesh" and shape.get("vertices_m"):
            corners = np.asarray(shape["vertices_m"], dtype=float)
            faces = [[corners[k] for k in tri] for tri in shape["triangles"]]
            edges = 0.0
        else:
            continue  # cylinders and spheres are not drawn
        points.append(corners)
        ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, edgecolor=colour, linewidths=edges,
                                             alpha=0.22))
        legend.setdefault(shape["link"], colour)
    balls = []
    for i, b, a, p in legs:
        chain = np.array([b, a, p])
        points.append(chain)
        balls.append(p)
        ax.plot(chain[:, 0], chain[:, 1], chain[:, 2], color="black", linewidth=2.2, marker="o", markersize=4)
        for name, point, dz in (("b", b, -0.08), ("a", a, 0.05), ("p", p, 0.07)):
            ax.text(*(point + np.array([0, 0, dz])), f"{name}{i}", fontsize=8)
    triangle = np.array(balls + [balls[0]])
    ax.plot(triangle[:, 0], triangle[:, 1], triangle[:, 2], color="#1b6e3c", linewidth=2.2)

    # Equal scale on the three axes.
    allp = np.vstack(points)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 * 1.02
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_proj_type("ortho")
    ax.view_init(elev=elev, azim=azim)
    if elev == 0:  # a side view: the depth axis has nothing to show
        ax.set_yticks([]) if abs(abs(azim) - 90) < 1e-9 else ax.set_xticks([])
        ax.set_ylabel("") if abs(abs(azim) - 90) < 1e-9 else ax.set_xlabel("")
    if label:
        ax.set_title(label)
    return legend


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", default="-", help="JSON from `swz pose` (default: standard input)")
    parser.add_argument("--out", help="PNG to write (default: show a window)")
    parser.add_argument("--title", default=None, help="figure title (default: the pose)")
    parser.add_argument("--urdf", default=DEFAULT_URDF, help="URDF for the active joint centres b_i")
    parser.add_argument("--elev", type=float, default=20, help="view elevation, deg")
    parser.add_argument("--azim", type=float, default=75, help="view azimuth, deg")
    parser.add_argument("--side", action="store_true", help="add a side view (along +y, orthographic)")
    args = parser.parse_args()

    try:
        pose = json.load(sys.stdin if args.json == "-" else open(args.json))
    except (OSError, ValueError) as e:
        fail(f"{args.json}: cannot read pose JSON: {e}")
    if not pose.get("reachable"):
        fail(f"{args.json}: the pose is not reachable: nothing to draw")
    origins = active_joint_origins(args.urdf)

    legs = []
    for leg in pose["legs"]:
        name = leg["joints"][0]["name"]
        if name not in origins:
            fail(f"{args.urdf}: no active joint '{name}' (leg {leg['leg']}); pass the robot's URDF with --urdf")
        legs.append((leg["leg"], origins[name], np.array(leg["knee_m"]), np.array(leg["ball_centre_m"])))

    views = [(args.elev, args.azim, "3-D view")]
    if args.side:
        views.append((0, -90, "side view (from -y)"))
    fig = plt.figure(figsize=(8 * len(views), 8))
    for k, (elev, azim, label) in enumerate(views):
        ax = fig.add_subplot(1, len(views), k + 1, projection="3d")
        legend = draw(ax, pose, legs, elev, azim, label if len(views) > 1 else None)
        if k == 0:
            handles = [matplotlib.patches.Patch(facecolor=c, alpha=0.5, label=l) for l, c in legend.items()]
            handles.append(matplotlib.lines.Line2D([], [], color="black", linewidth=2.2, marker="o",
                                                   label="legs b_i - a_i - p_i"))
            handles.append(matplotlib.lines.Line2D([], [], color="#1b6e3c", linewidth=2.2,
                                                   label="platform p_1 p_2 p_3"))
            ax.legend(handles=handles, loc="upper left", fontsize=7, ncol=2, framealpha=0.8)
    q = pose["pose"]
    fig.suptitle(args.title or f"alpha = {q['alpha_deg']:g} deg, beta = {q['beta_deg']:g} deg, z = {q['z_m']:g} m")
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.03, top=0.92, wspace=0.05)
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        fig.savefig(args.out, dpi=130)
    else:
        plt.show()


if __name__ == "__main__":
    main()
