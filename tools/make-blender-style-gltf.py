#!/usr/bin/env python3
"""Writes examples/models/blender-style.gltf, .bin and checker.png: a small model in the shape
Blender's glTF exporter (Khronos glTF Blender I/O, 3.x) writes a scene, for trying the materials,
textures and cameras glance reads (docs/MATERIALS.md).

  tools/make-blender-style-gltf.py [OUT_DIR]     (default: examples/models beside this script)

The scene: Blender's default camera (50 mm lens on a 36 mm sensor at 16:9, so yfov 0.3996 rad and
aspectRatio 1.7778; its node placed and rotated as Blender exports it, Y up), a blue UV sphere
(material "Blue": metallic 0, roughness 0.5, KHR_materials_ior 1.45 as Blender 3.x writes the
Principled BSDF's default IOR) and a cube with a checker base colour texture (material
"Checker"). The output is the same bytes on every run (no time stamps; zlib level 9).

Python 3 standard library only.
"""
import json
import math
import os
import struct
import sys
import zlib

NAME = "blender-style"


def checker_png(size=64, square=8):
    """An 8-bit RGB PNG: a white and dark grey checker, row 0 at the top."""
    rows = []
    for y in range(size):
        row = bytearray([0])  # filter: none
        for x in range(size):
            light = ((x // square) + (y // square)) % 2 == 0
            row += bytes((235, 235, 235) if light else (40, 40, 48))
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) +
            chunk(b"IEND", b""))


def uv_sphere(radius=0.8, segments=32, rings=16):
    """Blender's UV sphere: a seam column of duplicated vertices so that u runs 0..1."""
    pos, nrm, uv, idx = [], [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings  # from the north pole
        for s in range(segments + 1):
            phi = 2.0 * math.pi * s / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            pos.append(tuple(radius * c for c in n))
            nrm.append(n)
            uv.append((s / segments, r / rings))  # glTF: v down from the top
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            if r > 0:
                idx += [a, b, a + 1]
            if r < rings - 1:
                idx += [a + 1, b, b + 1]
    return pos, nrm, uv, idx


def cube(half=0.7):
    """Six faces of four vertices each, every face mapped to the whole texture."""
    pos, nrm, uv, idx = [], [], [], []
    faces = [((1, 0, 0), (0, 0, -1)), ((-1, 0, 0), (0, 0, 1)), ((0, 1, 0), (1, 0, 0)),
             ((0, -1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (-1, 0, 0))]
    for n, t in faces:
        b = (n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0])  # n x t
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append(tuple(half * (n[i] + su * t[i] + sv * b[i]) for i in range(3)))
            nrm.append(n)
            uv.append(((su + 1) / 2, 1 - (sv + 1) / 2))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, uv, idx


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def blender_default_camera():
    """Blender's default camera, at (7.3589, -6.9258, 4.9583) with XYZ Euler rotation (63.559,
    0, 46.692) degrees in Blender's Z-up world, as the exporter writes it in glTF's Y-up world:
    positions (x, y, z) -> (x, z, -y), rotations premultiplied by -90 degrees about X. Returns
    the node's rotation [x, y, z, w] and translation."""
    ex, ez = math.radians(63.559), math.radians(46.692)
    q_blender = qmul((math.cos(ez / 2), 0, 0, math.sin(ez / 2)), (math.cos(ex / 2), math.sin(ex / 2), 0, 0))
    h = math.sqrt(0.5)
    w, x, y, z = qmul((h, -h, 0, 0), q_blender)
    return [x, y, z, w], [7.358891487121582, 4.958309173583984, 6.925790786743164]


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, fmt, values, count, kind, component, target, minmax=False):
        while len(self.data) % 4:
            self.data += b"\0"
        offset = len(self.data)
        for v in values:
            self.data += struct.pack("<" + fmt, *(v if isinstance(v, tuple) else (v,)))
        self.views.append({"buffer": 0, "byteLength": len(self.data) - offset, "byteOffset": offset, "target": target})
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count, "type": kind}
        if minmax:
            acc["max"] = [max(v[i] for v in values) for i in range(3)]
            acc["min"] = [min(v[i] for v in values) for i in range(3)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def mesh(self, name, geometry, material):
        pos, nrm, uv, idx = geometry
        f32 = lambda vs: [tuple(struct.unpack("<f", struct.pack("<f", c))[0] for c in v) for v in vs]
        pos = f32(pos)
        attributes = {
            "POSITION": self.add("3f", pos, len(pos), "VEC3", 5126, 34962, minmax=True),
            "NORMAL": self.add("3f", nrm, len(nrm), "VEC3", 5126, 34962),
            "TEXCOORD_0": self.add("2f", uv, len(uv), "VEC2", 5126, 34962),
        }
        indices = self.add("H", idx, len(idx), "SCALAR", 5123, 34963)
        return {"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": material}]}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples",
                                                                "models")
    os.makedirs(out, exist_ok=True)
    buf = Buffer()
    meshes = [buf.mesh("Sphere", uv_sphere(), 0), buf.mesh("Cube", cube(), 1)]
    camera_rotation, camera_translation = blender_default_camera()
    gltf = {
        "asset": {"generator": "glance tools/make-blender-style-gltf.py, in the shape of Khronos glTF Blender I/O 3.x",
                  "version": "2.0"},
        "extensionsUsed": ["KHR_materials_ior"],
        "scene": 0,
        "scenes": [{"name": "Scene", "nodes": [0, 1, 2]}],
        "nodes": [
            {"camera": 0, "name": "Camera", "rotation": camera_rotation, "translation": camera_translation},
            {"mesh": 0, "name": "Sphere", "translation": [-0.9, 0.0, 0.95]},
            {"mesh": 1, "name": "Cube", "translation": [0.9, 0.0, -0.95]},
        ],
        "cameras": [{"name": "Camera", "type": "perspective",
                     "perspective": {"aspectRatio": 1.7777777777777777, "yfov": 0.39959652046304894, "zfar": 100,
                                     "znear": 0.10000000149011612}}],
        "materials": [
            {"doubleSided": True, "extensions": {"KHR_materials_ior": {"ior": 1.45}}, "name": "Blue",
             "pbrMetallicRoughness": {"baseColorFactor": [0.03, 0.12, 0.8, 1.0], "metallicFactor": 0,
                                      "roughnessFactor": 0.5}},
            {"doubleSided": True, "name": "Checker",
             "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0, "roughnessFactor": 0.5}},
        ],
        "meshes": meshes,
        "textures": [{"sampler": 0, "source": 0}],
        "images": [{"mimeType": "image/png", "name": "checker", "uri": "checker.png"}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987}],
        "accessors": buf.accessors,
        "bufferViews": buf.views,
        "buffers": [{"byteLength": len(buf.data), "uri": NAME + ".bin"}],
    }
    with open(os.path.join(out, NAME + ".bin"), "wb") as f:
        f.write(buf.data)
    with open(os.path.join(out, "checker.png"), "wb") as f:
        f.write(checker_png())
    with open(os.path.join(out, NAME + ".gltf"), "w") as f:
        json.dump(gltf, f, indent=4)
        f.write("\n")


if __name__ == "__main__":
    main()
