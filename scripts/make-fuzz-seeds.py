#!/usr/bin/env python3
"""Writes the small seed inputs of the libFuzzer harnesses to tests/fuzz/corpus/<harness>/.

One valid file per encoding a reader supports (a tetrahedron and a few points),
a tiny but complete model (docs/model-file.md), studio projects and fit
shards (docs/scale.md, written here from the format's description alone), so
the fuzzer starts from inputs that reach the deep parsing code. The unit tests
parse the model, project and shard seeds, so a format change that breaks them fails.
"""
import json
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


# fuzz_model reads one input as sidecar JSON, this line, then the PLY (tests/fuzz/FuzzModel.cpp).
MODEL_SEPARATOR = b"\n--- model.ply ---\n"
MODEL_SIZES = ["bust", "hip"]
MODEL_LANDMARKS = ["left_armpit", "right_armpit", "crotch", "neck"]  # shapefactor::kLandmarkNames
MODEL_LEVELS = ["bust", "underbust", "waist", "hip"]  # shapefactor::kLevelNames
MODEL_RAYS, MODEL_PARTS = 3, 6  # one ring of 3 rays per part: 6 * (3 + 2) = 30 vertices


def model_vertices():
    """Per part: a ring of MODEL_RAYS points plus the two caps, stacked in z."""
    rows = []
    for part in range(MODEL_PARTS):
        ring = [(10.0 * r, 5.0 * (r % 2), 200.0 * part + 50.0) for r in range(MODEL_RAYS)]
        for x, y, z in ring + [(0.0, 0.0, 200.0 * part), (0.0, 0.0, 200.0 * part + 100.0)]:
            rows.append((x, y, z, part))
    return rows


def model_faces():
    per_part = MODEL_RAYS + 2
    faces = []
    for part in range(MODEL_PARTS):
        o = part * per_part
        faces += [(o, o + 1, o + 2), (o, o + 1, o + 3), (o + 1, o + 2, o + 4)]
    return faces


def model_columns():
    names = ["r_%s_%s" % (size, axis) for size in MODEL_SIZES for axis in "xyz"]
    return names + ["r2_" + size for size in MODEL_SIZES] + ["r2", "resid_rms"]


def model_ply(fmt):
    vertices, faces, columns = model_vertices(), model_faces(), model_columns()
    header = "ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n" \
             "property uchar part\n" % (fmt, len(vertices))
    header += "".join("property float %s\n" % c for c in columns)
    header += "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces)
    values = [[0.01 * (i + k) for k in range(len(columns))] for i in range(len(vertices))]
    if fmt == "ascii":
        body = "".join("%g %g %g %d " % v + " ".join("%g" % x for x in row) + "\n"
                       for v, row in zip(vertices, values))
        body += "".join("3 %d %d %d\n" % f for f in faces)
        return (header + body).encode()
    body = b"".join(struct.pack("<3fB", *v) + struct.pack("<%df" % len(row), *row)
                    for v, row in zip(vertices, values))
    body += b"".join(struct.pack("<B3i", 3, *f) for f in faces)
    return header.encode() + body


def model_sidecar(mode, calibrated):
    m = len(MODEL_SIZES)
    point = {"reference": [1.0, 2.0, 3.0], "factors": {s: [0.1, 0.2, 0.3] for s in MODEL_SIZES},
             "r2_per_size": [0.5] * m, "r2": 0.9, "resid_rms": 1.5}
    sidecar = {
        "format": "shapefactor-model", "format_version": 2, "ply": "model.ply", "mode": mode,
        "sizes": MODEL_SIZES, "g_ref": [900.0, 1000.0], "reference": "mean", "ridge": 0.0,
        "population": {"n": 3, "members": ["a", "b", "c"], "mean": [900.0, 1000.0],
                       "min": [850.0, 950.0], "max": [950.0, 1050.0],
                       "covariance": [400.0, 100.0, 100.0, 300.0]},
        "mesh": {"vertices": len(model_vertices()), "faces": len(model_faces()), "rays": MODEL_RAYS,
                 "rings_per_part": [1] * MODEL_PARTS},
        "landmarks": {name: point for name in MODEL_LANDMARKS},
        "girth_levels": {name: point for name in MODEL_LEVELS}}
    if calibrated:
        sidecar["size_jacobian"] = [1.0, 0.1, 0.05, 1.0]
        sidecar["size_calibration"] = {"offset": [0.5, -0.5], "inverse_jacobian": [1.0, -0.1, -0.05, 1.0],
                                       "quadratic": [0.001 * i for i in range(m * m * m)]}
    return json.dumps(sidecar, indent=1).encode()


def model_seeds():
    write("model", "joint-binary.model",
          model_sidecar("joint", True) + MODEL_SEPARATOR + model_ply("binary_little_endian"))
    write("model", "paper-ascii.model", model_sidecar("paper", False) + MODEL_SEPARATOR + model_ply("ascii"))


def project_seeds():
    # Checked against tests/unit/project/ProjectTestSteps.h: one "<kind>.test" step per kind.
    full = {
        "format": "shapefactor-studio-project", "version": 1, "current": 1,
        "scans": [{"path": "scans/f001.ply", "manual_landmarks": {"neck": [1.5, -2, 1500],
                                                                  "crotch": [0, 0, 800]}},
                  {"path": "../other dir/f002.xyz"}],
        "steps": {"slice": "slice.test", "mesh": "mesh.test"},
        "parameters": {"slice.test": {"smooth": False, "rays": 128, "spacing": 0.7, "method": "exact",
                                      "label": "a \"quoted\" label"},
                       "mesh.test": {"rays": 3}}}
    write("project", "full.sfproj", json.dumps(full, indent=2))
    write("project", "minimal.sfproj", json.dumps({"format": "shapefactor-studio-project", "version": 1,
                                                   "scans": []}))


# fuzz_shard: fit shards (docs/scale.md) of a 6 parts x 1 ring x 3 rays layout.
SHARD_RAYS, SHARD_RINGS = 3, [1] * 6
FNV_OFFSET, FNV_PRIME = 14695981039346656037, 1099511628211


def fnv1a(data, h=FNV_OFFSET):
    for byte in data:
        h = ((h ^ byte) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def shard_layout():
    vertices = sum(r * SHARD_RAYS + 2 for r in SHARD_RINGS)
    faces, parts, offset = [], [], 0
    for part, rings in enumerate(SHARD_RINGS):
        count = rings * SHARD_RAYS
        for k in range(SHARD_RAYS):  # the two caps of each part's single ring
            faces.append((offset + count, offset + (k + 1) % SHARD_RAYS, offset + k))
            faces.append((offset + count + 1, offset + k, offset + (k + 1) % SHARD_RAYS))
        parts += [part] * (count + 2)
        offset += count + 2
    return vertices, faces, parts


def topology_hash(vertices, faces, parts):
    values = [SHARD_RAYS] + SHARD_RINGS + [vertices] + [i for f in faces for i in f] + parts
    return fnv1a(b"".join(struct.pack("<q", v) for v in values))


def text(s):
    return struct.pack("<I", len(s)) + s.encode()


def shard_bytes(sizes, bodies, reference="mean", mode=0, flags=3, ridge=0.0, density=1.04):
    """bodies: (name, points[P][3], g[m]); sums shifted by the first body."""
    vertices, faces, parts = shard_layout()
    m, n, points = len(sizes), len(bodies), vertices + 8
    sg = bodies[0][2] if bodies else [0.0] * m
    sv = bodies[0][1] if bodies else [[0.0] * 3] * points
    sum_g, sum_gg = [0.0] * m, [0.0] * (m * m)
    sum_v, sum_vg, sum_vv = [0.0] * (3 * points), [0.0] * (3 * m * points), [0.0] * points
    for _, pts, g in bodies:
        dg = [g[k] - sg[k] for k in range(m)]
        for a in range(m):
            sum_g[a] += dg[a]
            for b in range(m):
                sum_gg[a * m + b] += dg[a] * dg[b]
        for p in range(points):
            dv = [pts[p][axis] - sv[p][axis] for axis in range(3)]
            for axis in range(3):
                sum_v[3 * p + axis] += dv[axis]
                for k in range(m):
                    sum_vg[p * 3 * m + axis * m + k] += dv[axis] * dg[k]
            sum_vv[p] += sum(d * d for d in dv)
    lo = [min(b[2][k] for b in bodies) for k in range(m)] if bodies else [0.0] * m
    hi = [max(b[2][k] for b in bodies) for k in range(m)] if bodies else [0.0] * m
    ref = [b for b in bodies if b[0] == reference]
    flags |= 4 if ref else 0
    f64 = lambda values: struct.pack("<%dd" % len(values), *values)
    out = b"SFSHARD\n" + struct.pack("<II", 2, m) + struct.pack("<7I", SHARD_RAYS, *SHARD_RINGS)
    out += struct.pack("<QQQQ", vertices, len(faces), topology_hash(vertices, faces, parts), n)
    out += struct.pack("<IIdd", mode, flags, ridge, density) + text(reference) + b"".join(text(s) for s in sizes)
    out += b"".join(struct.pack("<3I", *f) for f in faces) + bytes(parts)
    out += f64(sg) + f64([c for p in sv for c in p])
    out += f64(sum_g) + f64(sum_gg) + f64(sum_v) + f64(sum_vg) + f64(sum_vv) + f64(lo) + f64(hi)
    if ref:
        out += f64([c for p in ref[0][1] for c in p]) + f64(ref[0][2])
    out += b"".join(text(b[0]) for b in bodies)
    return out + struct.pack("<Q", fnv1a(out))


def shard_bodies(count):
    """Bodies whose points move with their sizes (quarter-mm values: exact floats)."""
    points = shard_layout()[0] + 8
    bodies = []
    for b in range(count):
        g = [850.0 + 10 * b + 5 * (b % 3), 700.0 + 7 * ((b * 5) % 11)]
        pts = [[p * 10.0 + 0.25 * b, p * 5.0 - 0.5 * (b % 3), 1000.0 + p + 0.75 * b] for p in range(points)]
        bodies.append(("body%d" % b, pts, g))
    return bodies


def shard_seeds():
    write("shard", "joint-mean.acc", shard_bytes(["bust", "waist"], shard_bodies(6)))
    write("shard", "paper-member.acc",
          shard_bytes(["bust", "waist"], shard_bodies(5), reference="body2", mode=1, flags=0, ridge=2.5,
                      density=1.1))
    write("shard", "empty.acc", shard_bytes(["stature"], []))


if __name__ == "__main__":
    for make in (ply_seeds, obj_seeds, stl_seeds, xyz_seeds, pcd_seeds, model_seeds, project_seeds, shard_seeds):
        make()
    sys.exit(0)
