#!/usr/bin/python3
"""Generates the mesh robot from the box robot, so the two stay consistent.

Reads robots/3rrs_iztech.urdf and writes:
  meshes/*.stl                  closed, outward-oriented ASCII STL meshes of the parts, each inside the
                                collision box it replaces (same frame, same centre);
  robots/3rrs_iztech_mesh.urdf  the same robot, those boxes replaced by the meshes (collision and visual);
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
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOX_URDF = os.path.join(ROOT, "robots", "3rrs_iztech.urdf")
MESH_URDF = os.path.join(ROOT, "robots", "3rrs_iztech_mesh.urdf")
BOX_SRDF = os.path.join(ROOT, "robots", "3rrs_iztech.srdf")
MESH_SRDF = os.path.join(ROOT, "robots", "3rrs_iztech_mesh.srdf")
MESH_DIR = os.path.join(ROOT, "meshes")

CUBOID_EFFICIENCY = 0.541   # the paper's values for the passive link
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
    for link in robot.iter("link"):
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
                continue
            stem, vertices, faces, unit = made
            path = os.path.join(MESH_DIR, stem + ".stl")
            files[path] = stl_text(stem, vertices, faces, unit)
            geometry.remove(box)
            mesh = ET.SubElement(geometry, "mesh", filename="package://swz/meshes/%s.stl" % stem)
            if unit != 1.0:
                mesh.set("scale", " ".join(["%g" % unit] * 3))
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
