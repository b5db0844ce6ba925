#!/usr/bin/env python3
"""Writes the small seed inputs of the libFuzzer harnesses to tests/fuzz/corpus/<reader>/.

One valid file per encoding a reader supports (a tetrahedron and a few points),
so the fuzzer starts from inputs that reach the deep parsing code.
"""
import os
import struct
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fuzz", "corpus")
POINTS = [(0.0, 0.0, 0.0), (100.0, 0.0, 0.0), (0.0, 100.0, 0.0), (0.0, 0.0, 1700.0)]
FACES = [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)]


def write(reader, name, data):
    folder = os.path.join(ROOT, reader)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())


def ply_header(fmt, extra=""):
    return ("ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\n%selement face %d\nproperty list uchar int vertex_indices\nend_header\n"
            % (fmt, len(POINTS), extra, len(FACES)))


def ply_seeds():
    text = ply_header("ascii", "property uchar part\n")
    text += "".join("%g %g %g %d\n" % (p + (i % 6,)) for i, p in enumerate(POINTS))
    text += "".join("3 %d %d %d\n" % f for f in FACES)
    write("ply", "ascii.ply", text)
    for fmt, order in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        body = b"".join(struct.pack(order + "3f", *p) for p in POINTS)
        body += b"".join(struct.pack(order + "B3i", 3, *f) for f in FACES)
        write("ply", fmt + ".ply", ply_header(fmt).encode() + body)


def obj_seeds():
    text = "# seed\no body\n" + "".join("v %g %g %g\n" % p for p in POINTS)
    text += "vn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\nf 1//1 2//1 4//1\nf -3 -2 -1\nf 1 3 4 2\n"
    write("obj", "mesh.obj", text)


def stl_seeds():
    text = "solid seed\n"
    for f in FACES:
        text += " facet normal 0 0 1\n  outer loop\n"
        text += "".join("   vertex %g %g %g\n" % POINTS[i] for i in f)
        text += "  endloop\n endfacet\n"
    write("stl", "ascii.stl", text + "endsolid seed\n")
    body = b"".join(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *POINTS[i]) for i in f)
                    + b"\0\0" for f in FACES)
    write("stl", "binary.stl", b"solid binary seed".ljust(80, b" ") + struct.pack("<I", len(FACES)) + body)


def xyz_seeds():
    write("xyz", "spaces.xyz", "# seed\n" + "".join("%g %g %g\n" % p for p in POINTS))
    write("xyz", "header.csv", "x,y,z,intensity\n" + "".join("%g,%g,%g,1\n" % p for p in POINTS))


def pcd_header(data, types="F F F", sizes="4 4 4"):
    return ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE %s\nTYPE %s\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (sizes, types, len(POINTS), len(POINTS), data))


def pcd_seeds():
    write("pcd", "ascii.pcd", pcd_header("ascii") + "".join("%g %g %g\n" % p for p in POINTS))
    body = b"".join(struct.pack("<3f", *p) for p in POINTS)
    write("pcd", "binary.pcd", pcd_header("binary").encode() + body)
    body = b"".join(struct.pack("<3d", *p) for p in POINTS)
    write("pcd", "binary-f8.pcd", pcd_header("binary", "F F F", "8 8 8").encode() + body)


if __name__ == "__main__":
    for make in (ply_seeds, obj_seeds, stl_seeds, xyz_seeds, pcd_seeds):
        make()
    sys.exit(0)
