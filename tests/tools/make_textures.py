#!/usr/bin/env python3
"""Writes the small textured test assets under tests/data/textures.

    python3 tests/tools/make_textures.py [--check] DATA_DIR

checker_8x8.png: 8 x 8 RGB texels, 8 bits, no gamma chunk. Texel (i, j), column i from
the left and row j from the top of the image, is

    (32 i + 16, 32 j + 16, 255 if i + j is odd else 0)

so every texel is known by its red and green, and blue draws a checker. With t up the
image (engine/scene/texture.h), (s, t) in texel (i, j) has i = floor(8 s), j = 7 -
floor(8 t).

checker_quad.obj and .mtl: a unit quad in the xy-plane facing +z, its corners' vt the
unit square's ((0, 0) at (-0.5, -0.5)), its material reading checker_8x8.png by map_Kd.

With --check, nothing is written: the script exits 1 if a file it would write differs
from the one there or is missing. ctest runs that (texture_data_reproducible).

Standard library only. The output is byte for byte the same on every run.
"""

import os
import struct
import sys
import zlib


def checker_texel(i, j):
    return (32 * i + 16, 32 * j + 16, 255 if (i + j) % 2 else 0)


def png(width, height, texel):
    """An 8-bit RGB PNG of texel(i, j), rows from the top."""

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    rows = b"".join(b"\0" + bytes(c for i in range(width) for c in texel(i, j))
                    for j in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


QUAD_OBJ = """# A unit quad facing +z, textured by checker_quad.mtl (tests/tools/make_textures.py).
mtllib checker_quad.mtl
v -0.5 -0.5 0
v 0.5 -0.5 0
v 0.5 0.5 0
v -0.5 0.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl checker
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
"""

QUAD_MTL = """# checker_8x8.png on the diffuse term (tests/tools/make_textures.py).
newmtl checker
Ka 0 0 0
Kd 1 1 1
Ks 0 0 0
illum 1
map_Kd checker_8x8.png
"""


def files():
    return {"checker_8x8.png": png(8, 8, checker_texel),
            "checker_quad.obj": QUAD_OBJ.encode(),
            "checker_quad.mtl": QUAD_MTL.encode()}


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    if len(args) != 1:
        sys.exit(__doc__)
    directory = args[0]
    different = []
    for name, data in files().items():
        path = os.path.join(directory, name)
        if check:
            try:
                with open(path, "rb") as f:
                    if f.read() != data:
                        different.append(name)
            except OSError:
                different.append(name + " (missing)")
        else:
            os.makedirs(directory, exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
    if different:
        print("differs from tests/tools/make_textures.py: " + ", ".join(different))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
