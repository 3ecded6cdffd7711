#!/usr/bin/env python3
"""Writes the glTF and heightfield test assets under tests/data/gltf/ and tests/data/heightfield/.

    python3 tests/data/make_test_assets.py

Standard library only (json, struct, base64 for glTF; zlib, struct for PNG). The outputs are
committed; rerunning the script rewrites them byte for byte. The numbers below are the ones
tests/test_gltf.cpp and tests/test_heightfield.cpp restate by hand for their expected values.

gltf/nested.gltf + nested.bin   a node tree: translations, rotations (quaternions), scales, a matrix
                                node, repeated and missing names; meshes "cube" (interleaved
                                positions and normals, byteStride 24, UNSIGNED_SHORT indices) and
                                "strips" (a triangle strip without indices, a fan with UNSIGNED_BYTE
                                indices, no normals)
gltf/nested.glb                 the same as one binary glTF (its buffer in the BIN chunk)
gltf/nested-embedded.gltf       the same with its buffer in a data: URI
gltf/materials.gltf + .bin      a BLEND pane, a MASK net with mask.png, opaque boxes behind them, a
                                mesh of two materials
gltf/materials.glb              the same, mask.png inside the BIN chunk (an image from a bufferView)
gltf/mask.png                   8 x 8 RGBA: rows 0-3 (the top) alpha 0, rows 4-7 alpha 255
heightfield/ridge8.png          17 x 9 8-bit greyscale: a ridge along row 4 rising to the right (ridge())
heightfield/ridge16.png         the same samples as 16-bit (v * 257): the same surface
heightfield/tiny16.png          1 x 1 16-bit greyscale (too small for a heightfield)
heightfield/colour.png          2 x 2 RGB (not greyscale)
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
GLTF_DIR = os.path.join(HERE, "gltf")
HEIGHTFIELD_DIR = os.path.join(HERE, "heightfield")

FLOAT, UNSIGNED_BYTE, UNSIGNED_SHORT = 5126, 5121, 5123


# --- PNG ----------------------------------------------------------------------------------------

def png(width, height, rows, colour_type, bit_depth):
    """rows: one bytes object per row (already packed); colour type 0 grey, 2 RGB, 6 RGBA."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + row for row in rows)
    header = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def mask_png():
    rows = []
    for j in range(8):
        alpha = 0 if j < 4 else 255
        rows.append(bytes([230, 230, 230, alpha] * 8))
    return png(8, 8, rows, 6, 8)


def ridge(i, j):
    """The 17 x 9 test heightfield: a ridge along x at row 4 that rises to the right, plus a
    ripple, so that neither rows nor columns are symmetric (row order and column order both show)."""
    crest = max(0.0, 1.0 - abs(j - 4) / 3.0)
    value = 40 + 150 * crest * (0.5 + 0.5 * i / 16.0) + 20 * ((i * 7 + j * 3) % 5) / 4.0
    return int(math.floor(value + 0.5))  # halves round up, as std::floor(x + 0.5) does in the tests


def heightfield_pngs():
    width, height = 17, 9
    rows8 = [bytes(ridge(i, j) for i in range(width)) for j in range(height)]
    rows16 = [b"".join(struct.pack(">H", ridge(i, j) * 257) for i in range(width)) for j in range(height)]
    return {
        "ridge8.png": png(width, height, rows8, 0, 8),
        "ridge16.png": png(width, height, rows16, 0, 16),
        "tiny16.png": png(1, 1, [struct.pack(">H", 40000)], 0, 16),
        "colour.png": png(2, 2, [bytes([10, 20, 30] * 2), bytes([40, 50, 60] * 2)], 2, 8),
    }


# --- glTF ---------------------------------------------------------------------------------------

class Builder:
    """One buffer, one bufferView per accessor (or per interleaved block), 4-byte aligned."""

    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def align(self):
        while len(self.data) % 4:
            self.data.append(0)

    def view(self, payload, stride=None):
        self.align()
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if stride:
            view["byteStride"] = stride
        self.data += payload
        self.views.append(view)
        return len(self.views) - 1

    def accessor(self, view, component, kind, count, offset=0, normalized=False):
        accessor = {"bufferView": view, "componentType": component, "type": kind, "count": count}
        if offset:
            accessor["byteOffset"] = offset
        if normalized:
            accessor["normalized"] = True
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def floats(self, values, kind):
        flat = [x for v in values for x in v]
        return self.accessor(self.view(struct.pack("<%df" % len(flat), *flat)), FLOAT, kind, len(values))


# The unit cube (+-0.5), 4 vertices a face with the face's normal; counter-clockwise from outside.
CUBE_FACES = [
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
]


def cube():
    positions, normals, uvs, indices = [], [], [], []
    for n, u, v in CUBE_FACES:
        first = len(positions)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions.append(tuple(0.5 * (n[k] + su * u[k] + sv * v[k]) for k in range(3)))
            normals.append(n)
            uvs.append(((su + 1) / 2, (1 - sv) / 2))
        indices += [first, first + 1, first + 2, first, first + 2, first + 3]
    return positions, normals, uvs, indices


def add_cube(b, material=None, with_uvs=False, offset=(0, 0, 0)):
    positions, normals, uvs, indices = cube()
    positions = [tuple(p[k] + offset[k] for k in range(3)) for p in positions]
    # Positions and normals interleaved in one view of stride 24: the normal at byte 12 of each element.
    interleaved = b"".join(struct.pack("<6f", *p, *n) for p, n in zip(positions, normals))
    view = b.view(interleaved, stride=24)
    attributes = {"POSITION": b.accessor(view, FLOAT, "VEC3", 24),
                  "NORMAL": b.accessor(view, FLOAT, "VEC3", 24, offset=12)}
    if with_uvs:
        attributes["TEXCOORD_0"] = b.floats(uvs, "VEC2")
    primitive = {"attributes": attributes,
                 "indices": b.accessor(b.view(struct.pack("<36H", *indices)), UNSIGNED_SHORT, "SCALAR", 36)}
    if material is not None:
        primitive["material"] = material
    return primitive


def quad(b, material):
    """A 2 x 2 quad in the z = 0 plane; glTF uvs: (0, 0) at the top left (-1, +1)."""
    positions = [(-1, 1, 0), (1, 1, 0), (1, -1, 0), (-1, -1, 0)]
    uvs = [(0, 0), (1, 0), (1, 1), (0, 1)]
    normals = [(0, 0, 1)] * 4
    return {"attributes": {"POSITION": b.floats(positions, "VEC3"), "NORMAL": b.floats(normals, "VEC3"),
                           "TEXCOORD_0": b.floats(uvs, "VEC2")},
            "indices": b.accessor(b.view(struct.pack("<6H", 0, 2, 1, 0, 3, 2)), UNSIGNED_SHORT, "SCALAR", 6),
            "material": material}


def quat(axis, degrees):
    length = math.sqrt(sum(a * a for a in axis))
    s = math.sin(math.radians(degrees) / 2) / length
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(math.radians(degrees) / 2)]


def nested_document(b):
    strip_positions = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]
    fan_positions = [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1.5, 1), (-1, 1, 1)]
    strips = {"primitives": [
        {"attributes": {"POSITION": b.floats(strip_positions, "VEC3")}, "mode": 5},
        {"attributes": {"POSITION": b.floats(fan_positions, "VEC3")}, "mode": 6,
         "indices": b.accessor(b.view(bytes([0, 1, 2, 3, 4])), UNSIGNED_BYTE, "SCALAR", 5)},
    ]}
    cube_mesh = {"name": "cube", "primitives": [add_cube(b, material=0)]}
    strips["name"] = "strips"
    nodes = [
        {"name": "street", "translation": [10, 0, -5], "rotation": quat((0, 1, 0), 30), "scale": [2, 2, 2],
         "children": [1, 2, 5]},
        {"name": "runner", "mesh": 0, "translation": [1, 0.5, 0], "scale": [1, 2, 0.5]},
        # T(0, 3, 0) * Rx(90 degrees) * S(1, 1, 1.5), column-major.
        {"name": "patrol", "matrix": [1, 0, 0, 0, 0, 0, 1, 0, 0, -1.5, 0, 0, 0, 3, 0, 1], "children": [3, 4]},
        {"name": "post", "mesh": 0, "translation": [-1, 0, 0], "rotation": quat((0, 0, 1), 45)},
        {"mesh": 0, "translation": [1, 0, 0], "rotation": quat((1, 1, 1), 40), "scale": [0.5, 0.5, 0.5]},
        {"name": "post", "mesh": 1, "translation": [0, 0, 2]},
        {"name": "lamp", "mesh": 0, "translation": [-2, 1, 0], "rotation": quat((1, 0, 0), -20)},
        {"name": "empty"},
    ]
    return {
        "asset": {"version": "2.0", "generator": "synvis tests/data/make_test_assets.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 6, 7]}],
        "nodes": nodes,
        "meshes": [cube_mesh, strips],
        "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1]}}],
    }


def materials_document(b, mask_bytes, image_in_buffer):
    box_opaque = {"name": "box", "primitives": [add_cube(b, material=2)]}
    twotone = {"name": "twotone", "primitives": [add_cube(b, material=2), add_cube(b, material=3, offset=(0, 1, 0))]}
    glass_quad = {"name": "glass_quad", "primitives": [quad(b, 0)]}
    net_quad = {"name": "net_quad", "primitives": [quad(b, 1)]}
    image = {"uri": "mask.png"}
    if image_in_buffer:
        image = {"bufferView": b.view(mask_bytes), "mimeType": "image/png"}
    return {
        "asset": {"version": "2.0", "generator": "synvis tests/data/make_test_assets.py"},
        "scenes": [{"nodes": [0, 1, 2, 3, 4, 5]}],
        "nodes": [
            {"name": "window", "mesh": 0, "translation": [-2, 0, -3], "scale": [1.5, 1.5, 1]},
            {"name": "behind_glass", "mesh": 2, "translation": [-2, 0, 0]},
            {"name": "net", "mesh": 1, "translation": [2, 0, -3], "scale": [1.5, 1.5, 1]},
            {"name": "peek_top", "mesh": 2, "translation": [2, 0.75, 0]},
            {"name": "peek_bottom", "mesh": 2, "translation": [2, -0.75, 0]},
            {"name": "signpost", "mesh": 3, "translation": [0, 3, 4]},
        ],
        "meshes": [glass_quad, net_quad, box_opaque, twotone],
        "materials": [
            {"name": "glass", "alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.9, 1.0, 0.4]}},
            {"name": "net", "alphaMode": "MASK", "alphaCutoff": 0.5,
             "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 0}}},
            {"name": "olive", "pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.5, 0.2, 1]}},
            {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1]}},
        ],
        "textures": [{"source": 0}],
        "images": [image],
    }


def finish(document, b, bin_name=None, embedded=False):
    b.align()
    document = dict(document)
    if embedded:
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(b.data)).decode("ascii")
        document["buffers"] = [{"byteLength": len(b.data), "uri": uri}]
    elif bin_name:
        document["buffers"] = [{"byteLength": len(b.data), "uri": bin_name}]
    else:
        document["buffers"] = [{"byteLength": len(b.data)}]
    document["bufferViews"] = b.views
    document["accessors"] = b.accessors
    return document


def glb(document, data):
    text = json.dumps(document, separators=(",", ":")).encode("utf-8")
    while len(text) % 4:
        text += b" "
    data = bytes(data)
    while len(data) % 4:
        data += b"\x00"
    length = 12 + 8 + len(text) + 8 + len(data)
    return (struct.pack("<III", 0x46546C67, 2, length) + struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(data), 0x004E4942) + data)


def gltf_text(document):
    return (json.dumps(document, indent=1) + "\n").encode("utf-8")


def write(folder, name, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main():
    b = Builder()
    nested = nested_document(b)
    write(GLTF_DIR, "nested.bin", bytes(b.data))
    write(GLTF_DIR, "nested.gltf", gltf_text(finish(nested, b, bin_name="nested.bin")))
    write(GLTF_DIR, "nested-embedded.gltf", gltf_text(finish(nested, b, embedded=True)))
    write(GLTF_DIR, "nested.glb", glb(finish(nested, b), b.data))

    mask = mask_png()
    write(GLTF_DIR, "mask.png", mask)
    b = Builder()
    materials = materials_document(b, mask, image_in_buffer=False)
    write(GLTF_DIR, "materials.bin", bytes(b.data))
    write(GLTF_DIR, "materials.gltf", gltf_text(finish(materials, b, bin_name="materials.bin")))
    b = Builder()
    materials = materials_document(b, mask, image_in_buffer=True)
    write(GLTF_DIR, "materials.glb", glb(finish(materials, b), b.data))

    for name, data in heightfield_pngs().items():
        write(HEIGHTFIELD_DIR, name, data)


if __name__ == "__main__":
    main()
