#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Large meshes (issue 16): what a part of N triangles costs to load and check. Writes a closed mesh of
# about N triangles as binary STL (float32, as CAD exports are): `sphere` (convex: GJK on its hull),
# `ellipsoid` (convex to within float32 rounding), `torus` (not convex: FCL's BVH and the triangle
# sets), puts it in place of the gearbox of robots/3rrs_iztech_mesh.urdf (three legs, visual and
# collision: one file, read once), and times `swz run` of one slice (load, checks, one slice of S1-S3)
# with /usr/bin/time: wall seconds and peak memory. Results: docs/meshes.md, "Large meshes".
# Usage: tools/bench_large_mesh.sh PATH/TO/swz SHAPE N [N...]    (run from the repository root)
set -euo pipefail
swz=$(realpath "$1")
shape=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
repo=$(pwd)
for n in "$@"; do
  python3 - "$shape" "$n" "$work/part.stl" << 'EOF_PY'
import math, struct, sys
shape, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
hx, hy, hz = (0.0775, 0.0775, 0.08) if shape == "sphere" else (0.08, 0.075, 0.08)
nu = max(8, int(math.sqrt(n))); nv = max(4, nu // 2)
def surface(i, j):
    i %= nu
    if shape == "torus":  # tube radius 0.025 around a 0.05 circle, (i, j) both periodic
        j %= nv; u = 2 * math.pi * i / nu; v = 2 * math.pi * j / nv
        return ((0.05 + 0.025 * math.cos(v)) * math.cos(u), (0.05 + 0.025 * math.cos(v)) * math.sin(u), 0.025 * math.sin(v))
    if j in (0, nv):
        return (0.0, 0.0, hz if j == 0 else -hz)
    th, ph = math.pi * j / nv, 2 * math.pi * i / nu
    return (hx * math.sin(th) * math.cos(ph), hy * math.sin(th) * math.sin(ph), hz * math.cos(th))
tris = []
for j in range(nv):
    for i in range(nu):
        a, b, c, d = surface(i, j), surface(i + 1, j), surface(i + 1, j + 1), surface(i, j + 1)
        if shape == "torus" or j > 0: tris.append((a, c, b))
        if shape == "torus" or j < nv - 1: tris.append((a, d, c))
with open(out, "wb") as f:
    f.write(bytes(80) + struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")

EOF_PY
  triangles=$(python3 -c "import struct; print(struct.unpack('<I', open('$work/part.stl','rb').read()[80:84])[0])")
  sed -e "s|package://swz/meshes/gearbox\.stl|$work/part.stl|" -e "s|package://swz/meshes/|$repo/meshes/|" robots/3rrs_iztech_mesh.urdf > "$work/robot.urdf"
  cp robots/3rrs_iztech_mesh.srdf "$work/robot.srdf"
  /usr/bin/time -f "%e %M" -o "$work/time" "$swz" run "$work/robot.urdf" --z-min 0.9 --z-max 0.9 --threads 2 \
    --out "$work/out" > "$work/stdout" 2> "$work/stderr" || { echo "swz run failed: $(cat "$work/stderr")"; exit 1; }
  read -r seconds kib < "$work/time"
  awk -v s="$shape" -v t="$triangles" -v w="$seconds" -v k="$kib" 'BEGIN {
    printf "%s %d triangles: %.2f s, %.0f MB peak (%.1f us and %.0f bytes per triangle)\n", s, t, w, k / 1024, 1e6 * w / t, 1024 * k / t }'
  rm -rf "$work/out"
done
