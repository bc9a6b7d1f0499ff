"""Writes the drum of examples/drum.in as an ASCII STL: a closed cylinder (the
mantle and the two end caps) of radius R and length L, its axis along y through
(0, y, R) (so its lowest line is z = 0), the circle as a regular polygon of N
sides whose vertices are on the radius R (the facets' centres lie at R cos(pi/N)).
The mantle is N rectangles y = 0..L, two triangles each; a cap is N triangles
from its centre. Every triangle is written with its normal pointing into the
drum (LIGGGHTS' mesh walls are two-sided; the normal is only for viewers).

    /usr/bin/python3 model/liggghts/examples/make_drum_mesh.py [--radius 0.03] [--length 0.02] [--sides 48] > drum.stl

The committed model/liggghts/examples/drum.stl is the default output.
"""
import argparse
import math
import sys


def triangles(radius, length, sides):
    def rim(k, y):
        a = 2.0 * math.pi * k / sides
        return (radius * math.sin(a), y, radius - radius * math.cos(a))

    out = []
    for k in range(sides):
        a0, a1 = rim(k, 0.0), rim(k + 1, 0.0)
        b0, b1 = rim(k, length), rim(k + 1, length)
        out.append((a0, a1, b1))
        out.append((a0, b1, b0))
    for y in (0.0, length):
        centre = (0.0, y, radius)
        for k in range(sides):
            out.append((centre, rim(k, y), rim(k + 1, y)))
    return out


def inward_normal(tri, radius, length):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = tri
    u = (bx - ax, by - ay, bz - az)
    v = (cx - ax, cy - ay, cz - az)
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    size = math.sqrt(sum(c * c for c in n))
    n = tuple(c / size for c in n)
    # towards the drum's centre point (0, L/2, R)
    m = ((ax + bx + cx) / 3.0, (ay + by + cy) / 3.0, (az + bz + cz) / 3.0)
    to_centre = (0.0 - m[0], 0.5 * length - m[1], radius - m[2])
    if sum(a * b for a, b in zip(n, to_centre)) < 0.0:
        return tuple(-c for c in n), (tri[0], tri[2], tri[1])
    return n, tri


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radius", type=float, default=0.03)
    ap.add_argument("--length", type=float, default=0.02)
    ap.add_argument("--sides", type=int, default=48)
    args = ap.parse_args()
    w = sys.stdout.write
    w("solid drum\n")
    for tri in triangles(args.radius, args.length, args.sides):
        n, tri = inward_normal(tri, args.radius, args.length)
        w(f"  facet normal {n[0]:.9e} {n[1]:.9e} {n[2]:.9e}\n    outer loop\n")
        for p in tri:
            w(f"      vertex {p[0]:.9e} {p[1]:.9e} {p[2]:.9e}\n")
        w("    endloop\n  endfacet\n")
    w("endsolid drum\n")


if __name__ == "__main__":
    main()
