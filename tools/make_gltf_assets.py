#!/usr/bin/env python3
"""Writes scenes/assets/gltf_showcase.glb, the glTF model of scenes/showcase_gltf.yaml, with the
Python standard library only (json, struct, zlib for the embedded PNG).

Contents: a smooth gold sphere (normals), a textured crate (embedded PNG, KHR_texture_transform),
a tinted glass slab (KHR_materials_transmission, _ior, _volume), a ground quad, a camera and two
KHR_lights_punctual lights (a point "Lamp" and a directional "Sun").

Usage: tools/make_gltf_assets.py [OUTPUT_DIR]   (default: scenes/assets next to this script)
"""
import json
import math
import os
import struct
import sys
import zlib


def png(width, height, rgb_rows):
    """An 8-bit RGB PNG (ISO/IEC 15948) from rows of (r, g, b) tuples."""
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))
    raw = b"".join(b"\x00" + bytes(v for px in row for v in px) for row in rgb_rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


class Glb:
    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "glint tools/make_gltf_assets.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                    "materials": [], "accessors": [], "bufferViews": [], "buffers": [],
                    "extensionsUsed": []}

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            v["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(v)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, kind, components):
        data = struct.pack("<%df" % len(values), *values)
        acc = {"bufferView": self.view(data, 34962), "componentType": 5126,
               "count": len(values) // components, "type": kind}
        if kind == "VEC3":
            acc["min"] = [min(values[i::3]) for i in range(3)]
            acc["max"] = [max(values[i::3]) for i in range(3)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def indices(self, idx):
        data = struct.pack("<%dH" % len(idx), *idx)
        self.doc["accessors"].append({"bufferView": self.view(data, 34963), "componentType": 5123,
                                      "count": len(idx), "type": "SCALAR"})
        return len(self.doc["accessors"]) - 1

    def mesh(self, name, pos, nrm, uv, idx, material):
        attrs = {"POSITION": self.accessor(pos, "VEC3", 3), "NORMAL": self.accessor(nrm, "VEC3", 3)}
        if uv:
            attrs["TEXCOORD_0"] = self.accessor(uv, "VEC2", 2)
        self.doc["meshes"].append({"name": name, "primitives": [
            {"attributes": attrs, "indices": self.indices(idx), "material": material}]})
        return len(self.doc["meshes"]) - 1

    def node(self, **fields):
        self.doc["nodes"].append(fields)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def material(self, m):
        self.doc["materials"].append(m)
        for e in m.get("extensions", {}):
            if e not in self.doc["extensionsUsed"]:
                self.doc["extensionsUsed"].append(e)
        return len(self.doc["materials"]) - 1

    def write(self, path):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["buffers"] = [{"byteLength": len(self.bin)}]
        text = json.dumps(self.doc, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        # GLB container (glTF 2.0 §4.4): 12-byte header, JSON chunk, BIN chunk.
        body = (struct.pack("<II", len(text), 0x4E4F534A) + text
                + struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin))
        with open(path, "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


def sphere(radius, segments, rings):
    pos, nrm, uv, idx = [], [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            pos += [radius * c for c in n]
            nrm += n
            uv += [s / segments, r / rings]
    for r in range(rings):
        for s in range(segments):
            a, b = r * (segments + 1) + s, (r + 1) * (segments + 1) + s
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return pos, nrm, uv, idx


def box(hx, hy, hz):
    pos, nrm, uv, idx = [], [], [], []
    faces = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    h = (hx, hy, hz)
    for n, u, v in faces:
        base = len(pos) // 3
        for su, sv, tu, tv in ((-1, -1, 0, 1), (1, -1, 1, 1), (1, 1, 1, 0), (-1, 1, 0, 0)):
            pos += [h[k] * (n[k] + su * u[k] + sv * v[k]) for k in range(3)]
            nrm += n
            uv += [tu, tv]
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, uv, idx


def look_rotation(eye, target):
    """The unit quaternion (x, y, z, w) turning −Z towards target − eye, +Y staying up."""
    dx, dy, dz = (target[i] - eye[i] for i in range(3))
    yaw = math.atan2(-dx, -dz)
    pitch = math.atan2(dy, math.hypot(dx, dz))
    cy, sy, cp, sp = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    # q = yaw about +Y, then pitch about the turned +X: q_yaw · q_pitch
    return [cy * sp, sy * cp, -sy * sp, cy * cp]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "assets")
    os.makedirs(out, exist_ok=True)
    g = Glb()
    gold = g.material({"name": "Gold", "pbrMetallicRoughness": {
        "baseColorFactor": [1.0, 0.77, 0.34, 1], "metallicFactor": 1.0, "roughnessFactor": 0.15}})
    checker = [[(230, 200, 120) if (x // 2 + y // 2) % 2 == 0 else (60, 35, 20) for x in range(8)]
               for y in range(8)]
    g.doc["images"] = [{"name": "checker", "mimeType": "image/png",
                        "bufferView": g.view(png(8, 8, checker))}]
    g.doc["samplers"] = [{"magFilter": 9728, "minFilter": 9728}]
    g.doc["textures"] = [{"source": 0, "sampler": 0}]
    crate = g.material({"name": "Crate", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0, "roughnessFactor": 0.6,
        "baseColorTexture": {"index": 0, "extensions": {
            "KHR_texture_transform": {"scale": [2, 2], "rotation": 0.0, "offset": [0, 0]}}}}})
    if "KHR_texture_transform" not in g.doc["extensionsUsed"]:
        g.doc["extensionsUsed"].append("KHR_texture_transform")
    glass = g.material({"name": "TintedGlass", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0, "roughnessFactor": 0.0},
        "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                       "KHR_materials_ior": {"ior": 1.5},
                       "KHR_materials_volume": {"attenuationColor": [0.3, 0.6, 0.9],
                                                "attenuationDistance": 0.3,
                                                "thicknessFactor": 0.3}}})
    ground = g.material({"name": "Ground", "pbrMetallicRoughness": {
        "baseColorFactor": [0.6, 0.6, 0.62, 1], "metallicFactor": 0.0, "roughnessFactor": 0.9}})

    g.node(name="Orb", mesh=g.mesh("Orb", *sphere(0.75, 48, 24), gold), translation=[1.7, 0.75, 0])
    g.node(name="Crate", mesh=g.mesh("Crate", *box(0.6, 0.6, 0.6), crate),
           translation=[-1.8, 0.605, 0.3], rotation=[0, math.sin(0.3), 0, math.cos(0.3)])
    g.node(name="Slab", mesh=g.mesh("Slab", *box(0.7, 0.6, 0.15), glass),
           translation=[0, 0.605, 1.2], rotation=[0, math.sin(-0.2), 0, math.cos(-0.2)])
    g.node(name="Ground", mesh=g.mesh(
        "Ground", [-6, 0, 6, 6, 0, 6, 6, 0, -6, -6, 0, -6], [0, 1, 0] * 4, [0, 1, 1, 1, 1, 0, 0, 0],
        [0, 1, 2, 0, 2, 3], ground))
    eye, target = [0.0, 2.3, 7.0], [0.0, 0.6, 0.0]
    g.doc["cameras"] = [{"name": "Camera", "type": "perspective", "perspective": {
        "yfov": 0.62, "aspectRatio": 16 / 9, "znear": 0.1}}]
    g.node(name="Camera", camera=0, translation=eye, rotation=look_rotation(eye, target))
    # Lamp: 110 cd → glint intensity 110/π ≈ 35, about 0.8 at the objects 6.6 m away (÷ d²).
    # Sun: 1.2 lux → glint 0.38.
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "Lamp", "type": "point", "color": [1.0, 0.95, 0.88], "intensity": 110.0},
        {"name": "Sun", "type": "directional", "color": [0.9, 0.95, 1.0], "intensity": 1.2}]}}
    g.doc["extensionsUsed"].append("KHR_lights_punctual")
    g.node(name="Lamp", translation=[-3.0, 5.0, 4.0],
           extensions={"KHR_lights_punctual": {"light": 0}})
    g.node(name="Sun", rotation=look_rotation([0, 0, 0], [-0.5, -1.0, -0.6]),
           extensions={"KHR_lights_punctual": {"light": 1}})
    path = os.path.join(out, "gltf_showcase.glb")
    g.write(path)
    print("wrote", path)


if __name__ == "__main__":
    main()
