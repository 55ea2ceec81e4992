#!/usr/bin/env python3
"""Writes the small glTF 2.0 files the glTF importer's tests and fuzzer use.

    python3 tests/tools/make_gltf.py [--check] DATA_DIR [CORPUS_DIR]

DATA_DIR (tests/data/gltf) gets one small file per feature the importer maps, each
checkable in closed form by tests/scene/gltf_file_test.cpp: .gltf files with a separate
.bin, .gltf files with base64 data URIs and .glb files; and DATA_DIR/bad/, one defect per
file, named for it, with bad/manifest.json: file -> the glTF JSON path (a substring) the
error must name and the defect. CORPUS_DIR (tests/fuzz/corpus/gltf) gets the same files
as self-contained inputs for tests/fuzz/gltf_fuzzer.cpp: .glb as is, every .gltf with its
buffers as data URIs, and a few that name the fuzzer's fixed model.bin (kModelBin below).

With --check, nothing is written: the script exits 1 if any file it would write differs
from the one there (or is missing), or if a directory holds a file it would not write.
ctest runs that (gltf_data_reproducible), so that the committed files are this script's.

Standard library only. The output is byte for byte the same on every run.
"""

import base64
import json
import math
import os
import struct
import sys

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
POINTS, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 0, 4, 5, 6
GENERATOR = "illum tests/tools/make_gltf.py"


def photometric(intensity):
    """KHR_lights_punctual's candela or lux for the chapter's I_i = intensity: illum reads
    v as I_i = v / (683 pi) (engine/scene/gltf_mapping.h). The files name I_i."""
    return intensity * 683.0 * math.pi


def rotation(axis, degrees):
    """The unit quaternion (x, y, z, w) rotating `degrees` about the unit `axis`."""
    half = math.radians(degrees) / 2.0
    s = math.sin(half)
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(half)]


class Doc:
    """A glTF document being built, with its one binary buffer."""

    def __init__(self):
        self.gltf = {"asset": {"version": "2.0", "generator": GENERATOR}}
        self.bin = bytearray()

    def add(self, key, item):
        self.gltf.setdefault(key, []).append(item)
        return len(self.gltf[key]) - 1

    def view(self, data, target=None, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride is not None:
            view["byteStride"] = stride
        if target is not None:
            view["target"] = target
        self.bin += data
        return self.add("bufferViews", view)

    def vec3s(self, values, with_bounds=True):
        data = b"".join(struct.pack("<3f", *v) for v in values)
        accessor = {"bufferView": self.view(data, ARRAY_BUFFER), "componentType": FLOAT,
                    "count": len(values), "type": "VEC3"}
        if with_bounds:
            # As float32 stores them, so that min/max bound the stored values.
            stored = [struct.unpack("<3f", struct.pack("<3f", *v)) for v in values]
            accessor["min"] = [min(v[i] for v in stored) for i in range(3)]
            accessor["max"] = [max(v[i] for v in stored) for i in range(3)]
        return self.add("accessors", accessor)

    def indices(self, values, component=USHORT):
        code = {UBYTE: "B", USHORT: "H", UINT: "I"}[component]
        data = struct.pack("<%d%s" % (len(values), code), *values)
        return self.add("accessors", {"bufferView": self.view(data, ELEMENT_ARRAY_BUFFER),
                                      "componentType": component, "count": len(values),
                                      "type": "SCALAR"})

    def mesh(self, positions, indices=None, normals=None, mode=None, material=None,
             name=None, component=USHORT):
        attributes = {"POSITION": self.vec3s(positions)}
        if normals is not None:
            attributes["NORMAL"] = self.vec3s(normals, with_bounds=False)
        primitive = {"attributes": attributes}
        if indices is not None:
            primitive["indices"] = self.indices(indices, component)
        if material is not None:
            primitive["material"] = material
        if mode is not None:
            primitive["mode"] = mode
        mesh = {"primitives": [primitive]}
        if name:
            mesh["name"] = name
        return self.add("meshes", mesh)

    def node(self, **fields):
        return self.add("nodes", fields)

    def scene(self, roots):
        self.gltf["scene"] = self.add("scenes", {"nodes": roots})

    def extension(self, name, required=False):
        used = self.gltf.setdefault("extensionsUsed", [])
        if name not in used:
            used.append(name)
        if required:
            self.gltf.setdefault("extensionsRequired", []).append(name)

    def light(self, light):
        self.extension("KHR_lights_punctual")
        lights = self.gltf.setdefault("extensions", {}).setdefault(
            "KHR_lights_punctual", {"lights": []})["lights"]
        lights.append(light)
        return len(lights) - 1


# Geometry, in object space.
QUAD = [(-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.5, 0.0)]
QUAD_INDICES = [0, 1, 2, 0, 2, 3]  # counter-clockwise seen from +z: normal +z
QUAD_NORMALS = [(0.0, 0.0, 1.0)] * 4


def cube_with_normals():
    """A unit cube (-0.5..0.5), 4 vertices per face with the face's normal, outward."""
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u = [0.0, 0.0, 0.0]
            u[(axis + 1) % 3] = 1.0
            v = [0.0, 0.0, 0.0]
            v[(axis + 2) % 3] = 1.0
            if sign < 0:
                u, v = v, u  # keeps u x v = n: counter-clockwise seen from outside
            base = len(positions)
            for a, b in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
                positions.append(tuple(0.5 * n[i] + a * u[i] + b * v[i] for i in range(3)))
                normals.append(tuple(n))
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


CUBE_CORNERS = [(x, y, z) for z in (-0.5, 0.5) for y in (-0.5, 0.5) for x in (-0.5, 0.5)]
# Corner i has x = bit 0, y = bit 1, z = bit 2; two triangles per face, outward.
CUBE_CORNER_INDICES = [
    0, 2, 3, 0, 3, 1,  # -z
    4, 5, 7, 4, 7, 6,  # +z
    0, 1, 5, 0, 5, 4,  # -y
    2, 6, 7, 2, 7, 3,  # +y
    0, 4, 6, 0, 6, 2,  # -x
    1, 3, 7, 1, 7, 5,  # +x
]


def material(name, base=(0.8, 0.8, 0.8, 1.0), metallic=0.0, roughness=0.5, **fields):
    out = {"name": name, "pbrMetallicRoughness": {
        "baseColorFactor": list(base), "metallicFactor": metallic,
        "roughnessFactor": roughness}}
    out.update(fields)
    return out


def quad_doc(material_fields=None, extensions=()):
    """A doc with the unit quad at the origin facing +z, under one node."""
    doc = Doc()
    mat = None
    if material_fields is not None:
        mat = doc.add("materials", material_fields)
    for name in extensions:
        doc.extension(name)
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, material=mat, name="quad")
    doc.scene([doc.node(name="quad", mesh=0)])
    return doc


# The good files ---------------------------------------------------------------------
# Each returns (doc, form) with form "bin" (a separate NAME.bin), "embedded" (a base64
# data URI) or "glb".


def quad_camera_doc():
    # The unit quad facing a camera 2 units away on +z (yfov 0.8 rad, aspect 1.6: 640 x
    # 400), lit by a white point light of I_i 3 (photometric) beside the camera.
    doc = quad_doc(material("red", base=(0.8, 0.1, 0.1, 1.0), roughness=0.6))
    doc.gltf["cameras"] = [{"name": "front", "type": "perspective", "perspective": {
        "yfov": 0.8, "aspectRatio": 1.6, "znear": 0.1, "zfar": 100.0}}]
    light = doc.light({"type": "point", "color": [1.0, 1.0, 1.0],
                       "intensity": photometric(3.0)})
    doc.gltf["scenes"][0]["nodes"] += [
        doc.node(name="camera", camera=0, translation=[0.0, 0.0, 2.0]),
        doc.node(name="light", translation=[0.5, 0.5, 2.0],
                 extensions={"KHR_lights_punctual": {"light": light}})]
    return doc


def quad():
    return quad_camera_doc(), "bin"


def quad_embedded():
    return quad_camera_doc(), "embedded"


def quad_glb():
    return quad_camera_doc(), "glb"


def cube_normals():
    doc = Doc()
    positions, normals, indices = cube_with_normals()
    doc.mesh(positions, indices, normals, name="cube")
    doc.scene([doc.node(mesh=0)])
    return doc, "bin"


def cube_no_normals():
    # 8 shared corners, no NORMAL: the normals are computed, each corner's along its
    # diagonal.
    doc = Doc()
    doc.mesh(CUBE_CORNERS, CUBE_CORNER_INDICES, name="cube")
    doc.scene([doc.node(mesh=0)])
    return doc, "embedded"


# The triangle (1,0,0), (0,1,0), (0,0,1) three nodes deep: nodes[0] translates by
# (1, 2, 3), its child nodes[1] turns 90 degrees about z, its child nodes[2] translates
# by (0.5, 0, 0) and scales by (2, 3, 4) (T R S within a node). World corners: (1, 4.5,
# 3), (-2, 2.5, 3), (1, 2.5, 7).
TRIANGLE = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]


def hierarchy(matrices):
    doc = Doc()
    doc.mesh(TRIANGLE, [0, 1, 2], name="triangle")
    if matrices:
        # Column-major, as glTF stores them.
        leaf = [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0.5, 0, 0, 1]
        turn = [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
        move = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]
        doc.node(name="root", matrix=[float(x) for x in move], children=[1])
        doc.node(name="middle", matrix=[float(x) for x in turn], children=[2])
        doc.node(name="leaf", matrix=[float(x) for x in leaf], mesh=0)
    else:
        doc.node(name="root", translation=[1.0, 2.0, 3.0], children=[1])
        doc.node(name="middle", rotation=rotation((0.0, 0.0, 1.0), 90.0), children=[2])
        doc.node(name="leaf", translation=[0.5, 0.0, 0.0], scale=[2.0, 3.0, 4.0], mesh=0)
    doc.scene([0])
    return doc


def hierarchy_trs():
    return hierarchy(False), "bin"


def hierarchy_matrix():
    return hierarchy(True), "bin"


def instancing():
    # One quad mesh, used by nodes at x = -2 and x = +2: two instances.
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, name="quad")
    doc.scene([doc.node(name="left", mesh=0, translation=[-2.0, 0.0, 0.0]),
               doc.node(name="right", mesh=0, translation=[2.0, 0.0, 0.0])])
    return doc, "bin"


def cameras():
    # cameras[0] "ortho" (orthographic: skipped); cameras[1] "wide" at (0, 1, 5) looking
    # down -z, yfov 1.2, aspect 2 (640 x 320); cameras[2] "close" at (3, 0, 0) turned 90
    # degrees about y, looking down -x, yfov 0.4, no aspectRatio (640 x 480).
    doc = quad_doc()
    doc.gltf["cameras"] = [
        {"name": "ortho", "type": "orthographic",
         "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 10.0}},
        {"name": "wide", "type": "perspective",
         "perspective": {"yfov": 1.2, "aspectRatio": 2.0, "znear": 0.1}},
        {"name": "close", "type": "perspective", "perspective": {"yfov": 0.4, "znear": 0.1}},
    ]
    doc.gltf["scenes"][0]["nodes"] += [
        doc.node(name="ortho", camera=0, translation=[0.0, 0.0, 3.0]),
        doc.node(name="wide", camera=1, translation=[0.0, 1.0, 5.0]),
        doc.node(name="close", camera=2, translation=[3.0, 0.0, 0.0],
                 rotation=rotation((0.0, 1.0, 0.0), 90.0))]
    return doc, "bin"


def camera_orthographic_only():
    # Its one camera is orthographic: no camera (contents.camera false), a warning.
    doc = quad_doc()
    doc.gltf["cameras"] = [{"type": "orthographic", "orthographic": {
        "xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 10.0}}]
    doc.gltf["scenes"][0]["nodes"].append(doc.node(camera=0, translation=[0.0, 0.0, 3.0]))
    return doc, "embedded"


def lights_point():
    # Two point lights: colour (1, 0.5, 0.25) x intensity 4 at (1, 2, 3), range 10; white
    # x 2 at (-1, 0, 0), no range.
    doc = quad_doc()
    ranged = doc.light({"type": "point", "name": "ranged", "color": [1.0, 0.5, 0.25],
                        "intensity": photometric(4.0), "range": 10.0})
    unranged = doc.light({"type": "point", "name": "unranged",
                          "intensity": photometric(2.0)})
    doc.gltf["scenes"][0]["nodes"] += [
        doc.node(translation=[1.0, 2.0, 3.0],
                 extensions={"KHR_lights_punctual": {"light": ranged}}),
        doc.node(translation=[-1.0, 0.0, 0.0],
                 extensions={"KHR_lights_punctual": {"light": unranged}})]
    return doc, "bin"


def light_spot():
    # A spot, colour (0.5, 1, 0.5) x 10, inner 0.2, outer 0.6 rad, range 20, at (0, 4, 0)
    # turned -90 degrees about x: its -z axis points down (0, -1, 0).
    doc = quad_doc()
    spot = doc.light({"type": "spot", "color": [0.5, 1.0, 0.5],
                      "intensity": photometric(10.0), "range": 20.0,
                      "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}})
    doc.gltf["scenes"][0]["nodes"].append(
        doc.node(translation=[0.0, 4.0, 0.0], rotation=rotation((1.0, 0.0, 0.0), -90.0),
                 extensions={"KHR_lights_punctual": {"light": spot}}))
    return doc, "bin"


def light_directional():
    # A directional light, colour (1, 1, 0.8) x 3, on a node turned -45 degrees about x
    # (-z becomes (0, -1, -1)/sqrt 2) under a parent turned 90 degrees about y: it
    # travels along (-1, -1, 0)/sqrt 2.
    doc = quad_doc()
    sun = doc.light({"type": "directional", "color": [1.0, 1.0, 0.8],
                     "intensity": photometric(3.0)})
    child = doc.node(rotation=rotation((1.0, 0.0, 0.0), -45.0),
                     extensions={"KHR_lights_punctual": {"light": sun}})
    doc.gltf["scenes"][0]["nodes"].append(
        doc.node(rotation=rotation((0.0, 1.0, 0.0), 90.0), children=[child]))
    return doc, "bin"


def material_metallic():
    return quad_doc(material("metallic", base=(0.9, 0.6, 0.2, 1.0), metallic=1.0,
                             roughness=0.3)), "bin"


def material_rough():
    return quad_doc(material("rough", base=(0.2, 0.5, 0.8, 1.0), metallic=0.0,
                             roughness=1.0)), "bin"


def material_smooth():
    return quad_doc(material("smooth", base=(0.5, 0.5, 0.5, 1.0), metallic=0.0,
                             roughness=0.05)), "bin"


def material_emissive():
    # emissiveFactor (1, 0.5, 0.2) x KHR_materials_emissive_strength 5.
    return quad_doc(material(
        "emissive", base=(0.1, 0.1, 0.1, 1.0), emissiveFactor=[1.0, 0.5, 0.2],
        extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 5.0}}),
        ["KHR_materials_emissive_strength"]), "bin"


def material_specular():
    # KHR_materials_specular: specularFactor 0.5, specularColorFactor (1, 0.5, 0.25).
    return quad_doc(material(
        "specular", base=(0.6, 0.6, 0.6, 1.0), roughness=0.4,
        extensions={"KHR_materials_specular": {"specularFactor": 0.5,
                                               "specularColorFactor": [1.0, 0.5, 0.25]}}),
        ["KHR_materials_specular"]), "bin"


def material_glass():
    # A cube of glass: ior 1.5, transmission 1, volume with thickness 1, attenuation
    # colour (0.9, 0.8, 0.7) at distance 2.
    doc = Doc()
    doc.add("materials", material(
        "glass", base=(1.0, 1.0, 1.0, 1.0), roughness=0.0, extensions={
            "KHR_materials_ior": {"ior": 1.5},
            "KHR_materials_transmission": {"transmissionFactor": 1.0},
            "KHR_materials_volume": {"thicknessFactor": 1.0,
                                     "attenuationColor": [0.9, 0.8, 0.7],
                                     "attenuationDistance": 2.0}}))
    for name in ("KHR_materials_ior", "KHR_materials_transmission", "KHR_materials_volume"):
        doc.extension(name)
    positions, normals, indices = cube_with_normals()
    doc.mesh(positions, indices, normals, material=0, name="glass cube")
    doc.scene([doc.node(mesh=0)])
    return doc, "bin"


def material_thin():
    # Transmission 0.8 without KHR_materials_volume: a thin sheet; ior 1.4.
    return quad_doc(material(
        "thin", base=(0.9, 0.9, 1.0, 1.0), roughness=0.1, extensions={
            "KHR_materials_ior": {"ior": 1.4},
            "KHR_materials_transmission": {"transmissionFactor": 0.8}}),
        ["KHR_materials_ior", "KHR_materials_transmission"]), "bin"


def uv_sphere_with_seams(segments, rings, radius):
    """A UV sphere as Blender's glTF exporter writes one: a vertex per (ring, segment)
    corner, the seam (segment 0 and `segments`) and each pole repeated for their texture
    coordinates, at the same positions, so that only welding by position closes it.
    Counter-clockwise seen from outside."""
    positions, normals = [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2.0 * math.pi * (j % segments) / segments  # the seam repeats j = 0
            if i in (0, rings):
                n = (0.0, 1.0 if i == 0 else -1.0, 0.0)  # the poles exactly
            else:
                n = (math.sin(theta) * math.sin(phi), math.cos(theta),
                     math.sin(theta) * math.cos(phi))
            positions.append(tuple(radius * c for c in n))
            normals.append(n)
    indices = []
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            if i > 0:
                indices += [a, b, a + 1]
            if i < rings - 1:
                indices += [a + 1, b, b + 1]
    return positions, normals, indices


def glass_ball():
    # Blender's glass as its exporter writes it: a UV sphere (16 segments, 8 rings,
    # radius 1, seams repeated) of transmission 1 and ior 1.45, no KHR_materials_volume.
    doc = Doc()
    doc.add("materials", material(
        "glass", base=(1.0, 1.0, 1.0, 1.0), roughness=0.0, extensions={
            "KHR_materials_ior": {"ior": 1.45},
            "KHR_materials_transmission": {"transmissionFactor": 1.0}}))
    for name in ("KHR_materials_ior", "KHR_materials_transmission"):
        doc.extension(name)
    positions, normals, indices = uv_sphere_with_seams(16, 8, 1.0)
    doc.mesh(positions, indices, normals, material=0, name="ball")
    doc.scene([doc.node(name="ball", mesh=0)])
    return doc, "bin"


def material_byte_colors():
    # Colours written 0-255: a baseColorFactor (178, 25, 25), and illum's own diffuse
    # (178, 25, 25) and specular (255, 255, 255) in a material's extras.illum; one quad
    # each.
    doc = Doc()
    doc.add("materials", material("bytes", base=(178.0, 25.0, 25.0, 1.0)))
    doc.add("materials", {"name": "illum bytes", "extras": {"illum": {
        "diffuse": [178, 25, 25], "specular": [255, 255, 255], "ambient": 0.1}}})
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, material=0, name="bytes")
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, material=1, name="illum bytes")
    doc.scene([doc.node(name="bytes", mesh=0),
               doc.node(name="illum bytes", mesh=1, translation=[0.0, 1.0, 0.0])])
    return doc, "embedded"


def tiny_png():
    """A 1x1 RGB PNG."""
    import zlib

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(b"\0\xff\x80\x00", 9)) + chunk(b"IEND", b""))


def texture_doc(name, image):
    """The quad with a baseColorTexture whose image is `image`: "missing" (a uri that
    does not exist), "data_uri" (a PNG in a data URI) or "buffer_view" (a PNG in the
    buffer, as .glb files keep them)."""
    doc = quad_doc(material(name, base=(0.7, 0.7, 0.7, 1.0), roughness=0.5))
    doc.gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    doc.gltf["textures"] = [{"source": 0}]
    if image == "missing":
        doc.gltf["images"] = [{"uri": "no_such_texture.png"}]
    elif image == "data_uri":
        doc.gltf["images"] = [{"uri": "data:image/png;base64," +
                               base64.b64encode(tiny_png()).decode()}]
    else:
        doc.gltf["images"] = [{"bufferView": doc.view(tiny_png()), "mimeType": "image/png"}]
    return doc


def png_2x2():
    """A 2x2 RGBA PNG: texel (i, j), column i from the left, row j from the top, is
    (255 i, 255 j, 0, 255 if i == j else 0)."""
    import zlib

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    rows = b"".join(b"\0" + bytes(c for i in range(2)
                                   for c in (255 * i, 255 * j, 0, 255 if i == j else 0))
                    for j in range(2))
    header = struct.pack(">IIBBBBB", 2, 2, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


TEXTURE_FILE = "texture_2x2.png"  # written beside the files, as png_2x2()


def material_textures_all():
    # Every texture a material may have, on the quad with two TEXCOORD sets (set 1 is set
    # 0 mirrored in u): images in a file (TEXTURE_FILE), in a data URI and in the buffer;
    # samplers clamp / mirror; KHR_texture_transform with a texCoord override; alpha
    # MASK at 0.3.
    doc = quad_doc(material("all", base=(0.5, 0.6, 0.7, 0.8), metallic=0.25,
                            roughness=0.75),
                   extensions=("KHR_texture_transform", "KHR_materials_transmission"))
    uv0 = [(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]  # glTF v down the image
    uv1 = [(1.0 - u, v) for u, v in uv0]
    attributes = doc.gltf["meshes"][0]["primitives"][0]["attributes"]
    for k, uvs in enumerate((uv0, uv1)):
        data = b"".join(struct.pack("<2f", *uv) for uv in uvs)
        attributes["TEXCOORD_%d" % k] = doc.add("accessors", {
            "bufferView": doc.view(data, ARRAY_BUFFER), "componentType": FLOAT,
            "count": 4, "type": "VEC2"})
    doc.gltf["images"] = [
        {"uri": TEXTURE_FILE},
        {"uri": "data:image/png;base64," + base64.b64encode(png_2x2()).decode()},
        {"bufferView": doc.view(png_2x2()), "mimeType": "image/png"}]
    doc.gltf["samplers"] = [{"wrapS": 33071, "wrapT": 33648}, {}]
    doc.gltf["textures"] = [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 1},
                            {"source": 2}]
    m = doc.gltf["materials"][0]
    m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {"index": 1, "texCoord": 1}
    m["normalTexture"] = {"index": 2, "scale": 0.5}
    m["occlusionTexture"] = {"index": 2}
    m["emissiveTexture"] = {"index": 0, "extensions": {"KHR_texture_transform": {
        "offset": [0.25, 0.5], "rotation": math.pi / 2, "scale": [2.0, 3.0],
        "texCoord": 1}}}
    m["emissiveFactor"] = [1.0, 0.5, 0.25]
    m["extensions"] = {"KHR_materials_transmission": {
        "transmissionFactor": 0.4, "transmissionTexture": {"index": 1}}}
    m["alphaMode"] = "MASK"
    m["alphaCutoff"] = 0.3
    return doc, "bin"


def material_texture_data_uri():
    return texture_doc("textured", "data_uri"), "embedded"


def material_texture_glb():
    return texture_doc("textured", "buffer_view"), "glb"


def strip():
    # Mode 5 over 5 vertices: 3 triangles, every one counter-clockwise seen from +z
    # (the strip's second, fourth... triangles are taken with their first two swapped).
    doc = Doc()
    points = [(0.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0),
              (2.0, 0.0, 0.0)]
    # (0,1,2) is clockwise seen from +z: start the other way round.
    points = [points[1], points[0], points[3], points[2], points[4]]
    doc.mesh(points, [0, 1, 2, 3, 4], mode=TRIANGLE_STRIP, name="strip")
    doc.scene([doc.node(mesh=0)])
    return doc, "bin"


def fan():
    # Mode 6, non-indexed: a centre and 5 rim points: 4 triangles, counter-clockwise
    # seen from +z.
    doc = Doc()
    points = [(0.0, 0.0, 0.0)] + [
        (math.cos(math.radians(a)), math.sin(math.radians(a)), 0.0)
        for a in (0.0, 45.0, 90.0, 135.0, 180.0)]
    doc.mesh(points, mode=TRIANGLE_FAN, name="fan")
    doc.scene([doc.node(mesh=0)])
    return doc, "bin"


def triangles_unindexed():
    # Mode 4 without indices: the quad's two triangles as 6 vertices.
    doc = Doc()
    doc.mesh([QUAD[i] for i in QUAD_INDICES], name="unindexed")
    doc.scene([doc.node(mesh=0)])
    return doc, "embedded"


def indices_of(component):
    def make():
        doc = Doc()
        doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, name="quad", component=component)
        doc.scene([doc.node(mesh=0)])
        return doc, "bin"
    return make


def interleaved():
    # Positions and normals interleaved in one bufferView (byteStride 24), the quad's
    # normals -z this time (its indices turned round to face -z).
    doc = Doc()
    data = b"".join(struct.pack("<6f", *(p + (0.0, 0.0, -1.0))) for p in QUAD)
    view = doc.view(data, ARRAY_BUFFER, stride=24)
    stored = [struct.unpack("<3f", struct.pack("<3f", *p)) for p in QUAD]
    position = doc.add("accessors", {
        "bufferView": view, "componentType": FLOAT, "count": 4, "type": "VEC3",
        "min": [min(p[i] for p in stored) for i in range(3)],
        "max": [max(p[i] for p in stored) for i in range(3)]})
    normal = doc.add("accessors", {"bufferView": view, "byteOffset": 12,
                                   "componentType": FLOAT, "count": 4, "type": "VEC3"})
    indices = doc.indices([0, 2, 1, 0, 3, 2])
    doc.add("meshes", {"primitives": [{"attributes": {"POSITION": position,
                                                      "NORMAL": normal},
                                       "indices": indices}]})
    doc.scene([doc.node(mesh=0)])
    return doc, "bin"


def no_scenes():
    # No "scenes": every node that is no other node's child is drawn. nodes[1] (a child
    # of nodes[0], moved by (0, 0, 1) more) and nodes[0] at x = 3 each hold the quad.
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS, name="quad")
    doc.node(mesh=0, translation=[3.0, 0.0, 0.0], children=[1])
    doc.node(mesh=0, translation=[0.0, 0.0, 1.0])
    return doc, "embedded"


def points_only():
    # The quad's one primitive as points (mode 0): not drawn, with a warning.
    doc = quad_doc()
    doc.gltf["meshes"][0]["primitives"][0]["mode"] = POINTS
    return doc, "embedded"


GOOD = {
    "quad": quad,
    "quad_embedded": quad_embedded,
    "quad_glb": quad_glb,
    "cube_normals": cube_normals,
    "cube_no_normals": cube_no_normals,
    "hierarchy_trs": hierarchy_trs,
    "hierarchy_matrix": hierarchy_matrix,
    "instancing": instancing,
    "cameras": cameras,
    "camera_orthographic_only": camera_orthographic_only,
    "lights_point": lights_point,
    "light_spot": light_spot,
    "light_directional": light_directional,
    "material_metallic": material_metallic,
    "material_rough": material_rough,
    "material_smooth": material_smooth,
    "material_emissive": material_emissive,
    "material_specular": material_specular,
    "material_glass": material_glass,
    "material_thin": material_thin,
    "material_byte_colors": material_byte_colors,
    "glass_ball": glass_ball,
    "material_textures_all": material_textures_all,
    "material_texture_data_uri": material_texture_data_uri,
    "material_texture_glb": material_texture_glb,
    "strip": strip,
    "fan": fan,
    "triangles_unindexed": triangles_unindexed,
    "indices_u8": indices_of(UBYTE),
    "indices_u16": indices_of(USHORT),
    "indices_u32": indices_of(UINT),
    "no_scenes": no_scenes,
    "interleaved": interleaved,
    "points_only": points_only,
}


# The bad files ----------------------------------------------------------------------
# Each returns (doc or bytes, form, expected path substring, defect[, known bug: what the
# importer does instead, for the manifest's "known_bug"]). The quad_doc's
# accessors: 0 POSITION, 1 NORMAL, 2 indices; bufferViews likewise.


def plain_quad():
    return quad_doc()


def bad_accessor_past_view():
    doc = plain_quad()
    doc.gltf["accessors"][0]["byteOffset"] = 12  # 4 positions from byte 12 of 48
    return doc, "embedded", "accessors[0]", "POSITION accessor ends past its bufferView"


def bad_view_past_buffer():
    doc = plain_quad()
    doc.gltf["bufferViews"][1]["byteLength"] += 200
    return doc, "embedded", "bufferViews[1]", "bufferView ends past its buffer"


def glb_bytes(doc):
    return to_glb(doc)


def bad_truncated_glb():
    data = glb_bytes(plain_quad())
    return data[: len(data) // 2], "raw", "", "a .glb cut in half"


def bad_glb_magic():
    data = bytearray(glb_bytes(plain_quad()))
    data[0:4] = b"glTx"
    return bytes(data), "raw", "", "a .glb whose magic is not 'glTF'"


def bad_glb_length():
    data = bytearray(glb_bytes(plain_quad()))
    struct.pack_into("<I", data, 8, len(data) + 64)
    return bytes(data), "raw", "", "a .glb whose header length is 64 past its size"


def bad_glb_chunk_length():
    data = bytearray(glb_bytes(plain_quad()))
    json_length = struct.unpack_from("<I", data, 12)[0]
    struct.pack_into("<I", data, 20 + json_length, 1 << 20)  # the BIN chunk's length
    return bytes(data), "raw", "", "a .glb whose BIN chunk claims 1 MiB"


def bad_missing_bin():
    doc = plain_quad()
    return doc, "missing_bin", "buffers[0].uri", "its .bin does not exist"


def bad_index_out_of_range():
    doc = plain_quad()
    view = doc.gltf["bufferViews"][2]
    struct.pack_into("<H", doc.bin, view["byteOffset"] + 2, 4)  # vertex 4 of 0..3
    return doc, "embedded", "accessors[2]", "index 4 of 4 vertices"


def bad_node_cycle():
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS)
    doc.node(mesh=0, children=[1])
    doc.node(children=[0])
    doc.scene([0])
    return doc, "embedded", "nodes[0].children", "nodes[0] and nodes[1] each other's child"


def bad_node_self_child():
    doc = plain_quad()
    doc.gltf["nodes"][0]["children"] = [0]
    return doc, "embedded", "nodes[0].children", "nodes[0] lists itself as its child"


def bad_mesh_index():
    doc = plain_quad()
    doc.gltf["nodes"][0]["mesh"] = 5
    return doc, "embedded", "nodes[0].mesh", "mesh 5 of 1"


def bad_nan_position():
    doc = Doc()
    points = list(QUAD)
    points[2] = (float("nan"), 0.5, 0.0)
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS)
    view = doc.gltf["bufferViews"][0]
    struct.pack_into("<3f", doc.bin, view["byteOffset"] + 24, *points[2])
    del doc.gltf["accessors"][0]["min"], doc.gltf["accessors"][0]["max"]
    doc.scene([doc.node(mesh=0)])
    return doc, "embedded", "accessors[0]", "a NaN vertex position"


def bad_infinite_position():
    doc = plain_quad()
    view = doc.gltf["bufferViews"][0]
    struct.pack_into("<f", doc.bin, view["byteOffset"] + 4, float("inf"))
    del doc.gltf["accessors"][0]["min"], doc.gltf["accessors"][0]["max"]
    return doc, "embedded", "accessors[0]", "an infinite vertex position"


def bad_required_extension():
    doc = plain_quad()
    doc.extension("KHR_draco_mesh_compression", required=True)
    return (doc, "embedded", "extensionsRequired",
            "KHR_draco_mesh_compression in extensionsRequired")


def bad_huge_count():
    doc = plain_quad()
    doc.gltf["accessors"][0]["count"] = 1 << 31
    return doc, "embedded", "accessors[0]", "a POSITION accessor of 2^31 vertices"


def bad_huge_count_no_view():
    # An accessor without a bufferView is all zeros: its count must still be bounded.
    doc = plain_quad()
    del doc.gltf["accessors"][0]["bufferView"], doc.gltf["accessors"][0]["min"]
    del doc.gltf["accessors"][0]["max"]
    doc.gltf["accessors"][0]["count"] = 1 << 40
    return doc, "embedded", "accessors[0].count", "2^40 zero positions without a bufferView"


def bad_huge_index_count():
    doc = plain_quad()
    doc.gltf["accessors"][2]["count"] = (1 << 32) - 1
    return doc, "embedded", "accessors[2]", "an indices accessor of 2^32 - 1 indices"


def bad_child_index():
    doc = plain_quad()
    doc.gltf["nodes"][0]["children"] = [7]
    return doc, "embedded", "nodes[0].children", "child 7 of 1 node"


def bad_scene_node_index():
    doc = plain_quad()
    doc.gltf["scenes"][0]["nodes"] = [3]
    return doc, "embedded", "scenes[0].nodes", "root node 3 of 1"


def bad_camera_index():
    doc = plain_quad()
    doc.gltf["nodes"][0]["camera"] = 2
    return doc, "embedded", "nodes[0].camera", "camera 2 of none"


def bad_light_index():
    doc = plain_quad()
    doc.light({"type": "point"})
    doc.gltf["nodes"][0]["extensions"] = {"KHR_lights_punctual": {"light": 3}}
    return doc, "embedded", "nodes[0].extensions.KHR_lights_punctual.light", "light 3 of 1"


def bad_material_index():
    doc = plain_quad()
    doc.gltf["meshes"][0]["primitives"][0]["material"] = 4
    return doc, "embedded", "meshes[0].primitives[0].material", "material 4 of none"


def bad_position_type():
    doc = plain_quad()
    doc.gltf["accessors"][0]["type"] = "VEC2"
    return doc, "embedded", "accessors[0]", "POSITION accessor of VEC2"


def bad_index_float():
    doc = plain_quad()
    doc.gltf["accessors"][2]["componentType"] = FLOAT
    doc.gltf["accessors"][2]["count"] = 3
    return doc, "embedded", "accessors[2]", "an indices accessor of floats"


def bad_stride_too_small():
    doc = plain_quad()
    doc.gltf["bufferViews"][0]["byteStride"] = 4
    return doc, "embedded", "bufferViews[0]", "a VEC3 float bufferView with byteStride 4"


def bad_json_syntax():
    text = json.dumps(plain_quad().gltf, indent=1).encode()
    return text[: len(text) - 10], "raw", "", "its JSON cut short"


def bad_scene_index():
    doc = plain_quad()
    doc.gltf["scene"] = 2
    return doc, "embedded", "scene", "scene 2 of 1"


def bad_shared_child():
    # nodes[0] and nodes[1], both roots, each list nodes[2] as their child.
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS)
    doc.node(children=[2])
    doc.node(children=[2])
    doc.node(mesh=0)
    doc.scene([0, 1])
    return doc, "embedded", "nodes[1].children", "nodes[2] has two parents"


def bad_dag_explosion():
    # 40 nodes, each listing the next twice: 2^40 paths to the quad if it were a tree.
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS)
    depth = 40
    for i in range(depth):
        doc.node(children=[i + 1, i + 1])
    doc.node(mesh=0)
    doc.scene([0])
    return doc, "embedded", "nodes[0].children", "nodes[1] listed twice, and so on 40 deep"


def bad_missing_texture():
    # A baseColorTexture's image by a uri that does not exist.
    return (texture_doc("textured", "missing"), "bin", "images[0].uri",
            "an image file that does not exist")


BAD = {
    "missing_texture.gltf": bad_missing_texture,
    "accessor_past_bufferview.gltf": bad_accessor_past_view,
    "bufferview_past_buffer.gltf": bad_view_past_buffer,
    "truncated.glb": bad_truncated_glb,
    "wrong_magic.glb": bad_glb_magic,
    "wrong_length.glb": bad_glb_length,
    "wrong_chunk_length.glb": bad_glb_chunk_length,
    "missing_bin.gltf": bad_missing_bin,
    "index_out_of_range.gltf": bad_index_out_of_range,
    "node_cycle.gltf": bad_node_cycle,
    "node_self_child.gltf": bad_node_self_child,
    "mesh_index_out_of_range.gltf": bad_mesh_index,
    "nan_position.gltf": bad_nan_position,
    "infinite_position.gltf": bad_infinite_position,
    "required_extension.gltf": bad_required_extension,
    "huge_count.gltf": bad_huge_count,
    "huge_index_count.gltf": bad_huge_index_count,
    "huge_count_no_bufferview.gltf": bad_huge_count_no_view,
    "child_index_out_of_range.gltf": bad_child_index,
    "scene_node_out_of_range.gltf": bad_scene_node_index,
    "scene_out_of_range.gltf": bad_scene_index,
    "camera_index_out_of_range.gltf": bad_camera_index,
    "light_index_out_of_range.gltf": bad_light_index,
    "material_index_out_of_range.gltf": bad_material_index,
    "position_vec2.gltf": bad_position_type,
    "float_indices.gltf": bad_index_float,
    "stride_too_small.gltf": bad_stride_too_small,
    "json_syntax.gltf": bad_json_syntax,
    "node_shared_child.gltf": bad_shared_child,
    "node_dag_explosion.gltf": bad_dag_explosion,
}


# Seeds for the fuzzer alone: input the importer may accept or refuse, but must survive.


def seed_sparse():
    # A sparse POSITION accessor: vertex 2 moved to (0.5, 0.75, 0).
    doc = plain_quad()
    indices = doc.view(struct.pack("<H", 2) + b"\0\0")
    values = doc.view(struct.pack("<3f", 0.5, 0.75, 0.0))
    doc.gltf["accessors"][0]["sparse"] = {
        "count": 1, "indices": {"bufferView": indices, "componentType": USHORT},
        "values": {"bufferView": values}}
    doc.gltf["accessors"][0]["max"][1] = 0.75
    return doc


def seed_no_buffer_view():
    # An accessor without a bufferView: all zeros, by the spec.
    doc = plain_quad()
    del doc.gltf["accessors"][1]["bufferView"]
    return doc


def seed_png_texture():
    # A baseColorTexture whose image is a 1x1 PNG in a data URI, with a sampler.
    doc = texture_doc("png", "data_uri")
    doc.gltf["textures"][0]["sampler"] = 0
    doc.gltf["samplers"] = [{"magFilter": 9729}]
    return doc


def seed_negative_indices():
    doc = plain_quad()
    doc.gltf["nodes"][0]["mesh"] = -2
    doc.gltf["nodes"].append({"camera": -3, "children": [-1]})
    doc.gltf["scenes"][0]["nodes"].append(1)
    return doc


def seed_offset_overflow():
    doc = plain_quad()
    doc.gltf["accessors"][0]["byteOffset"] = (1 << 64) - 4
    doc.gltf["bufferViews"][1]["byteOffset"] = (1 << 63)
    doc.gltf["accessors"][2]["count"] = (1 << 62) + 1
    return doc


def seed_deep_chain():
    # 100 nodes, each the next one's parent, the quad at the end.
    doc = Doc()
    doc.mesh(QUAD, QUAD_INDICES, QUAD_NORMALS)
    for i in range(100):
        doc.node(children=[i + 1], translation=[0.001, 0.0, 0.0])
    doc.node(mesh=0)
    doc.scene([0])
    return doc


def seed_deep_extras():
    # "extras" nested 400 arrays deep (tinygltf copies extras recursively).
    doc = plain_quad()
    value = []
    for _ in range(400):
        value = [value]
    doc.gltf["nodes"][0]["extras"] = value
    return doc


SEEDS = {
    "seed_sparse.gltf": seed_sparse,
    "seed_no_buffer_view.gltf": seed_no_buffer_view,
    "seed_png_texture.gltf": seed_png_texture,
    "seed_negative_indices.gltf": seed_negative_indices,
    "seed_offset_overflow.gltf": seed_offset_overflow,
    "seed_deep_chain.gltf": seed_deep_chain,
    "seed_deep_extras.gltf": seed_deep_extras,
}


# Output -----------------------------------------------------------------------------

# The fuzzer's fixed model.bin (tests/fuzz/gltf_fuzzer.cpp builds the same bytes): the
# quad's 4 positions, then its 4 normals (float32 VEC3), then its 6 uint16 indices.
MODEL_BIN = (b"".join(struct.pack("<3f", *p) for p in QUAD) +
             b"".join(struct.pack("<3f", *n) for n in QUAD_NORMALS) +
             struct.pack("<6H", *QUAD_INDICES))


def json_text(gltf, compact=False):
    layout = {"separators": (",", ":")} if compact else {"indent": 1}
    return (json.dumps(gltf, allow_nan=False, **layout) + "\n").encode()


def with_buffer(doc, uri):
    gltf = json.loads(json.dumps(doc.gltf))
    buffer = {"byteLength": len(doc.bin)}
    if uri is not None:
        buffer["uri"] = uri
    gltf["buffers"] = [buffer]
    return gltf


def data_uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()


def to_glb(doc):
    text = json.dumps(with_buffer(doc, None), separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    data = bytes(doc.bin) + b"\0" * (-len(doc.bin) % 4)
    body = (struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(data), 0x004E4942) + data)
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def outputs(name, doc, form, compact=False):
    """The files (name -> bytes) for the data directory and for the corpus."""
    if form == "raw":
        return {name: doc}, {name: doc}
    stem = name.rsplit(".", 1)[0]
    if form == "glb":
        data = to_glb(doc)
        return {stem + ".glb": data}, {stem + ".glb": data}
    embedded = json_text(with_buffer(doc, data_uri(doc.bin)), compact)
    corpus = {stem + ".gltf": embedded}
    if form == "embedded":
        return {stem + ".gltf": embedded}, corpus
    if form == "missing_bin":
        text = json_text(with_buffer(doc, stem + ".bin"))
        return {stem + ".gltf": text}, {stem + ".gltf": text}
    text = json_text(with_buffer(doc, stem + ".bin"))
    return {stem + ".gltf": text, stem + ".bin": bytes(doc.bin)}, corpus


def all_files():
    data, corpus = {}, {}
    for name, make in GOOD.items():
        doc, form = make()
        files, seeds = outputs(name, doc, form)
        data.update(files)
        corpus.update(seeds)
    manifest = {}
    for name, make in BAD.items():
        doc, form, path, defect, *known_bug = make()
        files, seeds = outputs(name, doc, form)
        data.update({"bad/" + k: v for k, v in files.items()})
        corpus.update({"bad_" + k: v for k, v in seeds.items()})
        manifest[name] = {"path": path, "defect": defect}
        if known_bug:
            # What the importer does instead; gltf_file_test.cpp runs these apart.
            manifest[name]["known_bug"] = known_bug[0]
    data["bad/manifest.json"] = (json.dumps(manifest, indent=1) + "\n").encode()
    data[TEXTURE_FILE] = png_2x2()
    for name, make in SEEDS.items():
        corpus.update(outputs(name, make(), "embedded", compact=True)[1])
    # Seeds that name the fuzzer's fixed model.bin.
    doc = plain_quad()
    doc.bin = bytearray(MODEL_BIN)
    corpus["model_bin_quad.gltf"] = json_text(with_buffer(doc, "model.bin"))
    return data, corpus


def sync(directory, files, check):
    """Writes `files` into `directory`, or with `check` compares; True if all agree."""
    agree = True
    present = set()
    if os.path.isdir(directory):
        for root, _, names in os.walk(directory):
            for n in names:
                present.add(os.path.relpath(os.path.join(root, n), directory))
    for name, data in sorted(files.items()):
        path = os.path.join(directory, name)
        old = None
        if os.path.isfile(path):
            with open(path, "rb") as f:
                old = f.read()
        if old == data:
            continue
        agree = False
        if check:
            print("make_gltf: %s %s" % (path, "differs" if old is not None else "is missing"))
            continue
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
    for name in sorted(present - set(files)):
        agree = False
        print("make_gltf: %s is not one of the script's files" % os.path.join(directory, name))
    return agree


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    if len(args) not in (1, 2):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    data, corpus = all_files()
    ok = sync(args[0], data, check)
    if len(args) == 2:
        ok = sync(args[1], corpus, check) and ok
    if check and not ok:
        print("make_gltf: run python3 tests/tools/make_gltf.py tests/data/gltf "
              "tests/fuzz/corpus/gltf", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
