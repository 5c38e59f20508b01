#!/usr/bin/env python3
"""Writes tests/data/gltf/draco_sphere.gltf: a small UV sphere (radius 1, 12 x 8 segments) with
NORMAL, TEXCOORD_0 and COLOR_0 (linear in position) in one embedded buffer, glint's own test
model. Its Draco form is made from it with Debian's draco tools (libdraco 1.5.5, Apache-2.0):

    tools/make_draco_test_data.py tests/data/gltf/draco_sphere.gltf
    draco_transcoder -i tests/data/gltf/draco_sphere.gltf -o tests/data/gltf/draco_sphere.glb

(the transcoder's default quantization: 11 bits position, 8 normal, 10 texcoord, 8 colour).
"""
import base64
import json
import math
import struct
import sys

SEG_U, SEG_V = 12, 8


def main(path):
    pos, nrm, uv, col, idx = [], [], [], [], []
    for j in range(SEG_V + 1):
        theta = math.pi * j / SEG_V
        for i in range(SEG_U + 1):
            phi = 2 * math.pi * i / SEG_U
            p = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            pos += p
            nrm += p
            uv += (i / SEG_U, j / SEG_V)
            col += (0.5 + 0.5 * p[0], 0.5 + 0.5 * p[1], 0.5 + 0.5 * p[2])
    row = SEG_U + 1
    for j in range(SEG_V):
        for i in range(SEG_U):
            a, b, c, d = j * row + i, j * row + i + 1, (j + 1) * row + i + 1, (j + 1) * row + i
            if j != 0:
                idx += (a, d, b)
            if j != SEG_V - 1:
                idx += (b, d, c)
    # Only the vertices a triangle uses (a pole row has one unused), so that the Draco form,
    # which drops unused vertices, has the same count.
    used = sorted(set(idx))
    new_index = {old: k for k, old in enumerate(used)}
    idx = [new_index[i] for i in idx]
    pos, nrm, col = ([a[3 * i + k] for i in used for k in range(3)] for a in (pos, nrm, col))
    uv = [uv[2 * i + k] for i in used for k in range(2)]
    n = len(pos) // 3
    blobs = [struct.pack("<%df" % len(pos), *pos), struct.pack("<%df" % len(nrm), *nrm),
             struct.pack("<%df" % len(uv), *uv), struct.pack("<%df" % len(col), *col),
             struct.pack("<%dH" % len(idx), *idx)]
    data, views = b"", []
    for blob in blobs:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)})
        data += blob + b"\0" * (-len(blob) % 4)
    lo = [min(pos[k::3]) for k in range(3)]
    hi = [max(pos[k::3]) for k in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "glint tools/make_draco_test_data.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "materials": [{"name": "White", "pbrMetallicRoughness": {
            "baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0, "roughnessFactor": 1}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2,
                                                   "COLOR_0": 3}, "indices": 4, "material": 0}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 4, "componentType": 5123, "count": len(idx), "type": "SCALAR"}],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(data).decode()}],
    }
    with open(path, "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
