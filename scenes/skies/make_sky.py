#!/usr/bin/env python3
"""Writes sky.hdr, the equirectangular sky of scenes/sun-and-sky.json: a Radiance RGBE
image of 256 x 128, linear radiance. Blue above, lighter towards the horizon, a brown
ground below, and a sun of radiance 1000 and 2 degrees' radius at 35 degrees' elevation,
seen along +x turned 220 degrees towards +z (in the -x, -z quarter) (illum's equirectangular mapping, Cycles':
docs/scene-format.md). Made by this script, so that the file is its output:
python3 make_sky.py."""

import math
import struct

WIDTH, HEIGHT = 256, 128
SUN_ELEVATION, SUN_AZIMUTH, SUN_RADIUS = math.radians(35), math.radians(220), math.radians(2)


def direction(s, t):
    """illum's equirectangularDirection: t up from -y to +y, s around from +x at 1/2."""
    y = -math.cos(math.pi * t)
    r = math.sqrt(max(0.0, 1.0 - y * y))
    phi = 2.0 * math.pi * (s - 0.5)
    return (r * math.cos(phi), y, r * math.sin(phi))


SUN = (math.cos(SUN_ELEVATION) * math.cos(SUN_AZIMUTH), math.sin(SUN_ELEVATION),
       math.cos(SUN_ELEVATION) * math.sin(SUN_AZIMUTH))


def radiance(d):
    cos_sun = sum(a * b for a, b in zip(d, SUN))
    if cos_sun > math.cos(SUN_RADIUS):
        return (1000.0, 960.0, 880.0)
    y = d[1]
    if y < 0.0:
        return (0.22, 0.18, 0.14)
    zenith, horizon = (0.18, 0.32, 0.75), (0.75, 0.8, 0.9)
    k = (1.0 - y) ** 4
    glow = 0.25 * max(0.0, cos_sun) ** 16  # a halo about the sun
    return tuple(z + (h - z) * k + glow for z, h in zip(zenith, horizon))


def rgbe(color):
    largest = max(color)
    if largest < 1e-32:
        return bytes(4)
    mantissa, exponent = math.frexp(largest)
    scale = mantissa * 256.0 / largest
    return bytes([int(c * scale) for c in color] + [exponent + 128])


def main():
    rows = []
    for y in range(HEIGHT):  # top row first: t = 1 at the top
        row = bytearray()
        for x in range(WIDTH):
            # Each pixel averages 4 x 4 points, so that the sun's edge is smooth.
            total = [0.0, 0.0, 0.0]
            for a in range(4):
                for b in range(4):
                    s = (x + (a + 0.5) / 4) / WIDTH
                    t = 1.0 - (y + (b + 0.5) / 4) / HEIGHT
                    c = radiance(direction(s, t))
                    total = [u + v / 16 for u, v in zip(total, c)]
            row += rgbe(total)
        rows.append(bytes(row))
    header = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (HEIGHT, WIDTH)
    with open("sky.hdr", "wb") as out:
        out.write(header + b"".join(rows))


if __name__ == "__main__":
    main()
