#!/usr/bin/env python3
"""Writes assets/meshes/bunny.obj: the viewer's built-in mesh, made here (no outside model).

A bunny-like figure of ellipsoids (body, head, two thin ears, a tail) on a plinth with a
square tunnel through it: curved parts, thin parts (the ears), sharp edges and a hole (the
plinth). The parts overlap rather than join; sampling does not need a closed surface.
Run: python3 scripts/make_bunny.py
"""
import math
import pathlib

verts = []
faces = []


def ellipsoid(c, r, rings=18, segs=36):
    base = len(verts)
    for i in range(rings + 1):
        t = math.pi * i / rings
        for j in range(segs):
            p = 2 * math.pi * j / segs
            verts.append((c[0] + r[0] * math.sin(t) * math.cos(p),
                          c[1] + r[1] * math.sin(t) * math.sin(p),
                          c[2] + r[2] * math.cos(t)))
    for i in range(rings):
        for j in range(segs):
            a = base + i * segs + j
            b = base + i * segs + (j + 1) % segs
            c_ = a + segs
            d = b + segs
            if i > 0:
                faces.append((a, c_, b))
            if i < rings - 1:
                faces.append((b, c_, d))


def quad(a, b, c, d):
    base = len(verts)
    verts.extend([a, b, c, d])
    faces.append((base, base + 1, base + 2))
    faces.append((base, base + 2, base + 3))


def rect_y(y, x0, x1, z0, z1, flip):
    pts = [(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)]
    quad(*(pts[::-1] if flip else pts))


def plinth():
    x0, x1, y0, y1, z0, z1 = -1.2, 1.2, -0.8, 0.8, -0.5, 0.0
    hx0, hx1, hz0, hz1 = -0.4, 0.4, -0.4, -0.15
    for y, flip in ((y0, False), (y1, True)):
        rect_y(y, x0, x1, z0, hz0, flip)
        rect_y(y, x0, x1, hz1, z1, flip)
        rect_y(y, x0, hx0, hz0, hz1, flip)
        rect_y(y, hx1, x1, hz0, hz1, flip)
    quad((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1))  # top
    quad((x0, y1, z0), (x1, y1, z0), (x1, y0, z0), (x0, y0, z0))  # bottom
    quad((x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0))  # left
    quad((x1, y1, z0), (x1, y1, z1), (x1, y0, z1), (x1, y0, z0))  # right
    # The tunnel's four inner walls.
    quad((hx0, y0, hz0), (hx0, y1, hz0), (hx1, y1, hz0), (hx1, y0, hz0))
    quad((hx1, y0, hz1), (hx1, y1, hz1), (hx0, y1, hz1), (hx0, y0, hz1))
    quad((hx0, y1, hz0), (hx0, y0, hz0), (hx0, y0, hz1), (hx0, y1, hz1))
    quad((hx1, y0, hz0), (hx1, y1, hz0), (hx1, y1, hz1), (hx1, y0, hz1))


plinth()
ellipsoid((0.0, 0.0, 0.55), (0.75, 0.5, 0.55))  # body
ellipsoid((0.7, 0.0, 1.15), (0.35, 0.3, 0.3))  # head
ellipsoid((0.62, -0.12, 1.75), (0.07, 0.03, 0.38), 12, 24)  # ears: thin
ellipsoid((0.78, 0.12, 1.72), (0.07, 0.03, 0.38), 12, 24)
ellipsoid((-0.78, 0.0, 0.6), (0.13, 0.13, 0.13), 10, 20)  # tail

out = pathlib.Path(__file__).resolve().parent.parent / "assets" / "meshes" / "bunny.obj"
with open(out, "w") as f:
    f.write("# poisson-lab's built-in mesh, written by scripts/make_bunny.py\n")
    for v in verts:
        f.write("v %.6f %.6f %.6f\n" % v)
    for a, b, c in faces:
        f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))
print(f"{out}: {len(verts)} vertices, {len(faces)} triangles")
