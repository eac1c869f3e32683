#!/usr/bin/env python3
"""Writes a UV sphere as a binary little-endian PLY, for timing Shadelab's PLY reader.

usage: make_sphere_ply.py OUT.ply [STACKS SLICES]

The default 501 stacks and 1000 slices give 2 * slices * (stacks - 1) = 1,000,000 triangles and
499,002 vertices: float x, y, z per vertex, and per face a uchar count 3 and three int indices,
the layout most exporters write. Counter-clockwise seen from outside, like Shadelab's sphere.
"""
import math
import struct
import sys


def main():
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    out = sys.argv[1]
    stacks, slices = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) == 4 else (501, 1000)

    # The north pole, stacks - 1 rings of slices vertices, the south pole.
    vertices = [(0.0, 1.0, 0.0)]
    for i in range(1, stacks):
        theta = math.pi * i / stacks
        y, r = math.cos(theta), math.sin(theta)
        for j in range(slices):
            phi = 2.0 * math.pi * j / slices
            vertices.append((r * math.sin(phi), y, r * math.cos(phi)))
    vertices.append((0.0, -1.0, 0.0))
    south = len(vertices) - 1

    def ring(i, j):  # vertex of ring i (0-based) at slice j
        return 1 + i * slices + j % slices

    faces = []
    for j in range(slices):
        faces.append((0, ring(0, j), ring(0, j + 1)))
    for i in range(stacks - 2):
        for j in range(slices):
            a, b = ring(i, j), ring(i, j + 1)
            c, d = ring(i + 1, j), ring(i + 1, j + 1)
            faces.append((a, c, d))
            faces.append((a, d, b))
    for j in range(slices):
        faces.append((south, ring(stacks - 2, j + 1), ring(stacks - 2, j)))

    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment UV sphere, %d stacks x %d slices (bench/make_sphere_ply.py)\n"
        "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
        "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
        % (stacks, slices, len(vertices), len(faces))
    )
    vertex = struct.Struct("<3f")
    face = struct.Struct("<B3i")
    with open(out, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(b"".join(vertex.pack(*v) for v in vertices))
        f.write(b"".join(face.pack(3, *t) for t in faces))
    print("%s: %d vertices, %d triangles" % (out, len(vertices), len(faces)))


if __name__ == "__main__":
    main()
