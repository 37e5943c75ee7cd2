#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Generates the mesh robot from the box robot, so the two stay consistent.

Reads robots/3rrs_iztech.urdf and writes:
  robots/3rrs_iztech.urdf       itself, with an <inertial> in every moving link that has collision
                                geometry: DENSITY_KG_M3 times that geometry (mass, centre of mass,
                                inertia about it), so that dynamics libraries (Pinocchio, Gazebo, KDL)
                                load a usable model; swz ignores it;
  meshes/*.stl                  closed, outward-oriented ASCII STL meshes of the parts, each inside the
                                collision box it replaces (same frame, same centre);
  robots/3rrs_iztech_mesh.urdf  the same robot, those boxes replaced by the meshes (collision and visual),
                                its inertials from the meshes;
  robots/3rrs_iztech_mesh.srdf  a copy of robots/3rrs_iztech.srdf (same links, same collision list).

The passive link is the paper's I-section (Sec. 3.3.1, Fig. 3): its section is chosen so that the
packing efficiencies of its tight bounding cuboid and of its bounding cylinder about the link axis are
0.541 and 0.311, as the paper reports. For a prism of section area A inside a w x h rectangle:
cuboid efficiency = A / (w h) and cylinder efficiency = A / (pi (w^2 + h^2) / 4), so their ratio fixes
h / w (k / (1 + k^2) = (pi / 4) 0.311 / 0.541) and the first fixes A; the flange thickness is chosen and
the web thickness follows. It is written in millimetres, with scale 0.001 in the URDF, as CAD exports are.

Usage: tools/make_meshes.py [--check]   (--check: exit 1 if a generated file differs from the repository's)
"""
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOX_URDF = os.path.join(ROOT, "robots", "3rrs_iztech.urdf")
MESH_URDF = os.path.join(ROOT, "robots", "3rrs_iztech_mesh.urdf")
BOX_SRDF = os.path.join(ROOT, "robots", "3rrs_iztech.srdf")
MESH_SRDF = os.path.join(ROOT, "robots", "3rrs_iztech_mesh.srdf")
MESH_DIR = os.path.join(ROOT, "meshes")

CUBOID_EFFICIENCY = 0.541   # the paper's values for the passive link
DENSITY_KG_M3 = 2700.0      # aluminium: the inertials are this times the collision geometry
CYLINDER_EFFICIENCY = 0.311


# ---- closed meshes -------------------------------------------------------------------------------

def prism(polygon, triangles, length, axis):
    """Extrudes a counter-clockwise polygon (list of (u, v)) by `length`, centred, along `axis` ('x',
    'y' or 'z'); `triangles` triangulates the polygon (index triples, counter-clockwise) using only its
    vertices. Returns (vertices, faces), faces outward."""
    n = len(polygon)
    half = 0.5 * length
    # (u, v, w) -> (x, y, z) with w along the axis and (u, v, w) right-handed.
    place = {"x": lambda u, v, w: (w, u, v), "y": lambda u, v, w: (v, w, u), "z": lambda u, v, w: (u, v, w)}[axis]
    vertices = [place(u, v, -half) for u, v in polygon] + [place(u, v, half) for u, v in polygon]
    faces = []
    for a, b, c in triangles:
        faces.append((n + a, n + b, n + c))  # +w cap, normal +w
        faces.append((a, c, b))              # -w cap
    for i in range(n):
        j = (i + 1) % n
        faces.append((i, j, n + j))
        faces.append((i, n + j, n + i))
    return vertices, faces


def fan(n):
    return [(0, i, i + 1) for i in range(1, n - 1)]


def regular_polygon(radius, sides, phase=0.0):
    return [(radius * math.cos(phase + 2 * math.pi * k / sides), radius * math.sin(phase + 2 * math.pi * k / sides))
            for k in range(sides)]


def i_section(w, h, tf, tw):
    """The I (flanges w wide, tf thick; web tw thick; depth h), counter-clockwise in (u, v) = (across,
    depth), with a triangulation that has no T-junctions."""
    p = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, -h / 2 + tf), (tw / 2, -h / 2 + tf),
         (tw / 2, h / 2 - tf), (w / 2, h / 2 - tf), (w / 2, h / 2), (-w / 2, h / 2),
         (-w / 2, h / 2 - tf), (-tw / 2, h / 2 - tf), (-tw / 2, -h / 2 + tf), (-w / 2, -h / 2 + tf)]
    t = [(0, 1, 2), (0, 2, 3), (0, 3, 10), (0, 10, 11),  # bottom flange
         (10, 3, 4), (10, 4, 9),                          # web
         (7, 8, 9), (7, 9, 4), (7, 4, 5), (7, 5, 6)]      # top flange
    return p, t


def chamfered_rectangle(w, h, c):
    """A w x h rectangle with its corners cut by c, counter-clockwise (convex: fan-triangulated)."""
    return [(-w / 2 + c, -h / 2), (w / 2 - c, -h / 2), (w / 2, -h / 2 + c), (w / 2, h / 2 - c),
            (w / 2 - c, h / 2), (-w / 2 + c, h / 2), (-w / 2, h / 2 - c), (-w / 2, -h / 2 + c)]


def sphere(radius, levels):
    """An octahedron subdivided `levels` times, vertices pushed onto the sphere (so inside it)."""
    vertices = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    for _ in range(levels):
        midpoint = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                x = [(vertices[a][k] + vertices[b][k]) / 2 for k in range(3)]
                norm = math.sqrt(sum(c * c for c in x))
                vertices.append(tuple(c / norm for c in x))
                midpoint[key] = len(vertices) - 1
            return midpoint[key]

        refined = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            refined += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        faces = refined
    return [tuple(radius * c for c in v) for v in vertices], faces


def stl_text(name, vertices, faces, unit=1.0):
    lines = ["solid " + name]
    for f in faces:
        a, b, c = (vertices[i] for i in f)
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        norm = math.sqrt(sum(x * x for x in n)) or 1.0
        lines.append("  facet normal %.9g %.9g %.9g" % tuple(x / norm for x in n))
        lines.append("    outer loop")
        for p in (a, b, c):
            lines.append("      vertex %.9g %.9g %.9g" % tuple(x / unit for x in p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid " + name)
    return "\n".join(lines) + "\n"


# ---- the parts ------------------------------------------------------------------------------------

def passive_section(width, depth_box):
    """The I-section inside a width x depth_box rectangle with the paper's two packing efficiencies."""
    ratio = (math.pi / 4) * CYLINDER_EFFICIENCY / CUBOID_EFFICIENCY   # = k / (1 + k^2), k = h / w
    k = (1 / ratio + math.sqrt(1 / ratio ** 2 - 4)) / 2                 # the deeper-than-wide root
    w = width
    h = k * w
    if h > depth_box:
        raise SystemExit("make_meshes.py: the I-section (depth %.4f m) does not fit the %.4f m box" % (h, depth_box))
    area = CUBOID_EFFICIENCY * w * h
    tf = 0.3 * w                                   # flange thickness: 18 mm for the 60 mm flange
    tw = (area - 2 * w * tf) / (h - 2 * tf)        # web thickness from the area
    assert 0 < tw < w
    return w, h, tf, tw


def part_mesh(name, size):
    """(file stem, vertices in m, faces, unit) for collision element `name` with box `size` (x, y, z),
    or None to keep the box. Each part lies inside its box."""
    sx, sy, sz = size
    if name.endswith("_passive_beam"):
        w, h, tf, tw = passive_section(sy, sz)
        p, t = i_section(w, h, tf, tw)
        v, f = prism(p, t, sx, "x")
        return "passive_link_i_section", v, f, 0.001
    if name.endswith("_active_bar"):
        p = chamfered_rectangle(sy, sz, 0.012)
        v, f = prism(p, fan(len(p)), sx, "x")
        return "active_bar", v, f, 1.0
    if name.endswith("_active_hub"):
        p = regular_polygon(0.5 * min(sx, sz), 32)
        v, f = prism(p, fan(len(p)), sy, "y")
        return "active_hub", v, f, 1.0
    if name.endswith("_gearbox") or name.endswith("_motor"):
        p = regular_polygon(0.5 * min(sx, sz), 32)
        v, f = prism(p, fan(len(p)), sy, "y")
        return name.split("_", 1)[1], v, f, 1.0
    if name.endswith("_plate"):
        p = chamfered_rectangle(sx, sy, 0.1)
        v, f = prism(p, fan(len(p)), sz, "z")
        return "base_plate", v, f, 1.0
    if name == "platform_hub":
        p = regular_polygon(0.5 * min(sx, sy), 48)
        v, f = prism(p, fan(len(p)), sz, "z")
        return "platform_hub", v, f, 1.0
    if name.startswith("platform_arm"):
        # Tapered: full width at the hub, 60 % of it at the ball end.
        p = [(-sx / 2, -sy / 2), (sx / 2, -0.3 * sy), (sx / 2, 0.3 * sy), (-sx / 2, sy / 2)]
        v, f = prism(p, fan(4), sz, "z")
        return "platform_arm", v, f, 1.0
    if name.endswith("_housing"):
        v, f = sphere(0.5 * min(size), 2)
        return "socket_housing", v, f, 1.0
    return None  # pedestal, bearing: boxy parts stay boxes


# ---- inertials ----------------------------------------------------------------------------------------

def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rpy_matrix(roll, pitch, yaw):
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def mesh_moments(vertices, faces):
    """Volume, first moment (integral of x) and second moment (integral of x x^T) of a closed, outward
    mesh, from the signed tetrahedra (origin, a, b, c): V = det / 6, its integral of x = V (a + b + c) / 4,
    of x x^T = V / 20 (sum of v v^T over its 4 corners + s s^T, s the sum of the corners)."""
    volume, first, second = 0.0, [0.0] * 3, [[0.0] * 3 for _ in range(3)]
    for f in faces:
        a, b, c = (vertices[k] for k in f)
        det = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]))
        v = det / 6.0
        volume += v
        s = [a[i] + b[i] + c[i] for i in range(3)]
        for i in range(3):
            first[i] += v * s[i] / 4.0
            for j in range(3):
                second[i][j] += v / 20.0 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j])
    return volume, first, second


def box_moments(size):
    x, y, z = size
    volume = x * y * z
    return volume, [0.0] * 3, [[volume * x * x / 12, 0, 0], [0, volume * y * y / 12, 0], [0, 0, volume * z * z / 12]]


def placed(moments, origin):
    """The moments of a solid placed by a URDF <origin> (R, t): about the link frame."""
    volume, m1, m2 = moments
    xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()] if origin is not None else [0.0] * 3
    rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()] if origin is not None else [0.0] * 3
    R = rpy_matrix(*rpy)
    r1 = [sum(R[i][k] * m1[k] for k in range(3)) for i in range(3)]
    r2 = mat_mul(mat_mul(R, m2), transpose(R))
    f1 = [r1[i] + volume * xyz[i] for i in range(3)]
    f2 = [[r2[i][j] + xyz[i] * r1[j] + r1[i] * xyz[j] + volume * xyz[i] * xyz[j] for j in range(3)] for i in range(3)]
    return volume, f1, f2


def set_inertial(link, solids):
    """Replaces the link's <inertial> with DENSITY_KG_M3 times the solids' moments (list of placed
    (volume, first, second)); no inertial when there are none."""
    for old in link.findall("inertial"):
        link.remove(old)
    volume = sum(v for v, _, _ in solids)
    if not solids or volume <= 0:
        return
    first = [sum(m1[i] for _, m1, _ in solids) for i in range(3)]
    second = [[sum(m2[i][j] for _, _, m2 in solids) for j in range(3)] for i in range(3)]
    c = [first[i] / volume for i in range(3)]
    about_c = [[second[i][j] - volume * c[i] * c[j] for j in range(3)] for i in range(3)]
    trace = sum(about_c[i][i] for i in range(3))
    inertia = [[DENSITY_KG_M3 * ((trace if i == j else 0.0) - about_c[i][j]) for j in range(3)] for i in range(3)]
    inertial = ET.Element("inertial")
    ET.SubElement(inertial, "origin", xyz=" ".join("%.9g" % v for v in c), rpy="0 0 0")
    ET.SubElement(inertial, "mass", value="%.9g" % (DENSITY_KG_M3 * volume))
    ET.SubElement(inertial, "inertia", ixx="%.9g" % inertia[0][0], ixy="%.9g" % inertia[0][1],
                  ixz="%.9g" % inertia[0][2], iyy="%.9g" % inertia[1][1], iyz="%.9g" % inertia[1][2],
                  izz="%.9g" % inertia[2][2])
    link.insert(0, inertial)


def root_link(robot):
    children = {j.find("child").get("link") for j in robot.iter("joint")}
    return next(l.get("name") for l in robot.iter("link") if l.get("name") not in children)


def generate():
    """Returns {path: text} of every generated file."""
    files = {}
    tree = ET.parse(BOX_URDF, parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=True)))
    robot = tree.getroot()
    comment = ET.Comment(
        " GENERATED by tools/make_meshes.py from 3rrs_iztech.urdf: edit that file (or the script) and rerun. "
        "The same robot with its parts as closed meshes (meshes/), each inside the box it replaces; "
        "pedestals and bearings stay boxes. ")
    robot.insert(0, comment)
    base = root_link(robot)
    # The box robot itself, with its inertials (the root is fixed: KDL refuses an inertia there), written
    # into its own text after each <link ...> line so that the hand-written file keeps its layout.
    with open(BOX_URDF) as f:
        box_text = re.sub(r"\n *<inertial>.*?</inertial>", "", f.read(), flags=re.S)
    for link in ET.fromstring(box_text).iter("link"):
        solids = [] if link.get("name") == base else [
            placed(box_moments([float(x) for x in c.find("geometry/box").get("size").split()]), c.find("origin"))
            for c in link.findall("collision") if c.find("geometry/box") is not None]
        set_inertial(link, solids)
        inertial = link.find("inertial")
        if inertial is None:
            continue
        ET.indent(inertial, space="  ", level=2)
        block = "\n    " + ET.tostring(inertial, encoding="unicode").rstrip()
        opening = re.search(r'<link name="%s">' % re.escape(link.get("name")), box_text)
        box_text = box_text[:opening.end()] + block + box_text[opening.end():]
    files[BOX_URDF] = box_text
    for link in robot.iter("link"):
        solids = []
        for element in list(link):
            if element.tag not in ("collision", "visual"):
                continue
            geometry = element.find("geometry")
            box = geometry.find("box") if geometry is not None else None
            if box is None:
                continue
            size = [float(x) for x in box.get("size").split()]
            made = part_mesh(element.get("name", ""), size)
            if made is None:
                if element.tag == "collision":
                    solids.append(placed(box_moments(size), element.find("origin")))
                continue
            stem, vertices, faces, unit = made
            if element.tag == "collision":
                solids.append(placed(mesh_moments(vertices, faces), element.find("origin")))  # metres
            path = os.path.join(MESH_DIR, stem + ".stl")
            files[path] = stl_text(stem, vertices, faces, unit)
            geometry.remove(box)
            mesh = ET.SubElement(geometry, "mesh", filename="package://swz/meshes/%s.stl" % stem)
            if unit != 1.0:
                mesh.set("scale", " ".join(["%g" % unit] * 3))
        set_inertial(link, [] if link.get("name") == base else solids)
    ET.indent(tree, space="  ")
    files[MESH_URDF] = '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"
    with open(BOX_SRDF) as f:
        files[MESH_SRDF] = f.read()
    return files


def main(argv):
    check = "--check" in argv
    stale = []
    for path, text in sorted(generate().items()):
        old = open(path).read() if os.path.exists(path) else None
        if old == text:
            continue
        if check:
            stale.append(os.path.relpath(path, ROOT))
        else:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path + ".tmp", "w") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
            print("wrote", os.path.relpath(path, ROOT))
    if stale:
        print("make_meshes.py: out of date (rerun tools/make_meshes.py): " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
