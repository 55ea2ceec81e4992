#!/usr/bin/env python3
"""Compare illum with POV-Ray 3.7 on matched scenes: convert, check the images, time both.

Usage (from the repository root, after building illum):

    python3 bench/povray_compare.py                      # the four scenes of bench/povray/
    python3 bench/povray_compare.py --illum /tmp/illum-d1ea07c --runs 5 --keep /tmp/cmp
    python3 bench/povray_compare.py --size 32x18 --runs 0 scenes/fog-density-0.05.json
    python3 bench/povray_compare.py --convert-only bench/povray/fog-floor.json > fog.pov

For each scene it
  1. converts the illum JSON scene to POV-Ray SDL (refusing, with the JSON key, anything
     it cannot map exactly; see the table below),
  2. renders both at --size with 2 threads to linear EXR (illum float, POV-Ray half) and
     compares them with OpenImageIO's idiff: RMSE and max difference of linear RGB values
     over all pixels and channels. Above --threshold (RMSE, default 2e-3) it fails loudly
     and times nothing,
  3. times both as whole processes (time.perf_counter around subprocess.run, each writing
     an 8-bit PNG), alternating POV-Ray and illum over --runs runs, and prints the median
     seconds of each and their ratio.
Exit status: 0 if every scene matched, 1 if one did not, 2 if one could not be converted.

What is mapped, and how (illum, docs/scene-format.md -> POV-Ray 3.7 SDL, `#version 3.7`):

  illum                           POV-Ray
  camera eye/lookAt/up/fovY       camera { perspective location eye  direction F
                                  right 2 tan(fovY/2) (W/H) R  up 2 tan(fovY/2) U } with
                                  F, R, U illum's unit forward, right and up. Both shoot
                                  through pixel centres, x0 = (x + 0.5)/W - 0.5 (3.7's
                                  tracepixel.cpp), so every primary ray is the same.
  ambient I_a                     global_settings { ambient_light I_a }
  background                      background { rgb background }
  material k_d                    pigment rgb C = k_d / D, finish diffuse D = max(k_d)
                                  (C = 1, D = 0 for a black k_d)
  material k_a, I_emiss           finish ambient k_a / C, emission I_emiss / C (POV-Ray
                                  multiplies both by the pigment); refused where C has a
                                  0 channel that k_a or I_emiss has not
  k_s, n_s, "phong"               finish phong k_s (1 - K_t) phong_size n_s
  k_s, n_s, "halfway"             finish specular k_s (1 - K_t) roughness 1/n_s
                                  (POV-Ray does not scale highlights by the opacity, illum
                                  blends them with the rest of I_refl; k_s must be grey)
  K_t, refractiveIndex n          pigment rgbt <C, K_t> (transmit: POV-Ray scales the
                                  ambient, emission and diffuse terms by 1 - K_t and adds
                                  K_t I_trans), interior { ior n } on spheres; "blend"
                                  leaves ior at 1 (straight rays)
  point light, attenuation        light_source { position rgb I }; 1/(a0 + a2 d^2) as
                                  fade_power 2 fade_distance sqrt(a0/a2), 1/(a0 + a1 d) as
                                  fade_power 1 fade_distance a0/a1, colour I/(2 a0): POV-Ray
                                  gives 2/(1 + (d/fd)^p); a0 alone: colour I/a0
  spot light                      spotlight point_at position + axis, radius = falloff =
                                  cutoff theta_e, tightness a_e (cos^a_e inside the cone)
  directional light               light_source { far away  parallel point_at ... }
  shadows off                     no_shadow on every object (POV-Ray's `shadowless`
                                  lights would drop the highlights)
  sphere                          sphere { centre, radius }
  quad (plane)                    polygon of its 4 corners, placed by `matrix`
  checkerboard                    the same polygon with texture { checker A B } scaled to
                                  the cells (cell (0, 0) at the -x, -z corner is A)
  box                             box { -size/2, size/2 } placed by `matrix`
  fog                             fog { fog_type 1 distance 1/rho rgb colour }: f =
                                  exp(-d/distance); rays in non-hollow objects get none, as
                                  illum fogs air segments only; missed rays see the colour
  render.maxDepth                 max_trace_level maxDepth + 1 (POV-Ray counts the camera
                                  ray as level 1)
  render.adcBailout               adc_bailout (0 by default on both sides)
  spp 1                           no antialiasing (-A); assumed_gamma 1.0, no radiosity

Refused (the message names the field): spp other than 1, shadows, strip lights, meshes,
tessellated spheres, mirror reflectance, Fresnel, thin sheets, a transmissionFilter other
than 1 (POV-Ray's filter would also tint by the pigment), coloured k_s, transparency on
anything but a sphere (illum weights a totally reflected ray by K_t, POV-Ray by 1; a ray
from outside a lone sphere is never totally reflected), radial attenuation with both a1
and a2 (POV-Ray has one power), a0 = 0, spot cutoffs of 90 degrees or more, fog with
background false, shading methods other than phong, and any key the converter does not know.
Ignored, as they do not change the image: render.bvh, camera.width/height (--size wins),
names and comments.

What is left of the difference (bench/povray/ at 1920x1080: RMSE 1.4e-4 to 4.8e-4):
- POV-Ray writes EXR as half floats: rounding alone gives an RMSE of 1.2e-4 to 1.4e-4
  on these scenes (illum's own image rounded to half, against itself);
- a pixel whose ray passes within float rounding of an edge (a spot's cone, a checker
  cell, also through glass) can fall on either side: illum shades in float, POV-Ray in
  double. One such pixel in each of three scenes, up to 0.7 in one channel; the 2e-3
  threshold allows about 30.
Not exercised by these scenes, and so not refused: at render.maxDepth illum blends what
a ray leaving the scene sees where POV-Ray returns black, and a transmitted ray with
ior 1 counts a level in illum but not in POV-Ray; paths that deep differ.

Every illum process first loads Debian's OpenImageIO with its ~250 dependent libraries
(GDAL, OpenCV, gdcm, ...): about 0.4 s of CPU before main(), the same for `illum --help`.
The script times `illum --help` too, so that this fixed cost can be read off the ratio.
"""

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCENES = ["four-lights", "fog-floor", "glass-sphere", "glass-spheres-fog"]


class Unmappable(Exception):
    """A scene field the converter cannot map exactly; `key` is its JSON path."""

    def __init__(self, key, message):
        super().__init__(f"{key}: {message}")
        self.key = key


# ---- reading the illum scene ---------------------------------------------------------

def check_keys(obj, allowed, key):
    for name in obj:
        if name != "comment" and name not in allowed:
            raise Unmappable(f"{key}.{name}" if key else name, "not mapped to POV-Ray")


def colour(value, key):
    if isinstance(value, (int, float)):
        return [float(value)] * 3
    if isinstance(value, list) and len(value) == 3:
        return [float(v) for v in value]
    raise Unmappable(key, f"expected a colour, got {value!r}")


def vec3(value, key):
    if isinstance(value, list) and len(value) == 3:
        return [float(v) for v in value]
    raise Unmappable(key, f"expected [x, y, z], got {value!r}")


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def scale(a, s):
    return [v * s for v in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    length = math.sqrt(sum(v * v for v in a))
    return [v / length for v in a]


def is_grey(c):
    return c[0] == c[1] == c[2]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def world_from_object(transform, key):
    """illum's worldFromObject = T Rz Ry Rx S as (3x3 linear part, translation)."""
    transform = transform or {}
    check_keys(transform, {"translate", "rotate", "scale"}, key)
    t = vec3(transform.get("translate", [0, 0, 0]), key + ".translate")
    r = [math.radians(v) for v in vec3(transform.get("rotate", [0, 0, 0]), key + ".rotate")]
    s = transform.get("scale", 1)
    s = [float(s)] * 3 if isinstance(s, (int, float)) else vec3(s, key + ".scale")
    cx, sx, cy, sy, cz, sz = (math.cos(r[0]), math.sin(r[0]), math.cos(r[1]),
                              math.sin(r[1]), math.cos(r[2]), math.sin(r[2]))
    rx = [[1, 0, 0], [0, cx, -sx], [0, sx, cx]]
    ry = [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]]
    rz = [[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]]
    linear = matmul(rz, matmul(ry, matmul(rx, [[s[0], 0, 0], [0, s[1], 0], [0, 0, s[2]]])))
    return linear, t, s


# ---- writing SDL ---------------------------------------------------------------------

def num(x):
    return f"{x:.9g}"


def sdl_vec(v):
    return "<" + ", ".join(num(x) for x in v) + ">"


def sdl_matrix(linear, t):
    # POV-Ray's matrix takes row vectors: rows are the images of x, y, z, then t.
    rows = [[linear[j][i] for j in range(3)] for i in range(3)] + [t]
    return "matrix <" + ", ".join(num(x) for row in rows for x in row) + ">"


MATERIAL_KEYS = {"ambient", "diffuse", "specular", "shininess", "emission", "specularForm",
                 "transparency", "refractiveIndex", "transmissionFilter", "thin",
                 "reflectance", "fresnel"}


def material_texture(m, key, render):
    """A material's POV-Ray texture body (pigment and finish) and its K_t and n."""
    check_keys(m, MATERIAL_KEYS, key)
    ka = colour(m.get("ambient", 0.1), key + ".ambient")
    kd = colour(m.get("diffuse", 0.8), key + ".diffuse")
    ks = colour(m.get("specular", 0), key + ".specular")
    ns = float(m.get("shininess", 1))
    emission = colour(m.get("emission", 0), key + ".emission")
    form = render.get("specular") or m.get("specularForm", "phong")
    kt = float(m.get("transparency", 0))
    ior = float(m.get("refractiveIndex", 1))
    if colour(m.get("transmissionFilter", 1), key) != [1.0] * 3:
        raise Unmappable(key + ".transmissionFilter",
                         "only 1 is mapped (POV-Ray's filter tints by the pigment, "
                         "which is k_d here)")
    if m.get("thin", False):
        raise Unmappable(key + ".thin", "thin sheets are not mapped")
    if colour(m.get("reflectance", 0), key) != [0.0] * 3:
        raise Unmappable(key + ".reflectance", "mirror reflection is not mapped")
    if (render.get("fresnel") or m.get("fresnel", "off")) != "off":
        raise Unmappable(key + ".fresnel", "only \"off\" is mapped")
    if not is_grey(ks):
        raise Unmappable(key + ".specular", "POV-Ray's phong and specular are grey; "
                         f"got {ks}")
    d = max(kd)
    pigment = [c / d for c in kd] if d > 0 else [1.0] * 3

    def over_pigment(c, field):
        out = []
        for i in range(3):
            if pigment[i] == 0 and c[i] != 0:
                raise Unmappable(f"{key}.{field}",
                                 "POV-Ray multiplies it by the pigment (k_d), which has "
                                 f"a 0 channel where this has {c[i]}")
            out.append(c[i] / pigment[i] if pigment[i] else 0.0)
        return out

    finish = [f"ambient rgb {sdl_vec(over_pigment(ka, 'ambient'))}",
              f"emission rgb {sdl_vec(over_pigment(emission, 'emission'))}",
              f"diffuse {num(d)}"]
    highlight = ks[0] * (1.0 - kt)
    if highlight > 0:
        if form == "halfway":
            finish.append(f"specular {num(highlight)} roughness {num(1.0 / ns)}")
        elif form == "phong":
            finish.append(f"phong {num(highlight)} phong_size {num(ns)}")
        else:
            raise Unmappable(key + ".specularForm", f"unknown form {form!r}")
    body = (f"pigment {{ rgbt <{', '.join(num(c) for c in pigment)}, {num(kt)}> }}\n"
            f"    finish {{ {' '.join(finish)} }}")
    return body, kt, ior


def attenuation_sdl(light, key):
    """POV-Ray's fade for illum's 1 / (a0 + a1 d + a2 d^2): (colour scale, SDL text)."""
    a0, a1, a2 = vec3(light.get("attenuation", [1, 0, 0]), key + ".attenuation")
    if a0 <= 0:
        raise Unmappable(key + ".attenuation", "a0 = 0 is not mapped (POV-Ray's fade is "
                         "2 / (1 + (d/fd)^p), finite at d = 0)")
    if a1 > 0 and a2 > 0:
        raise Unmappable(key + ".attenuation", "both a1 and a2: POV-Ray's fade has one power")
    if a2 > 0:
        return 1.0 / (2 * a0), f"fade_distance {num(math.sqrt(a0 / a2))} fade_power 2"
    if a1 > 0:
        return 1.0 / (2 * a0), f"fade_distance {num(a0 / a1)} fade_power 1"
    return 1.0 / a0, ""


def light_sdl(light, key, far):
    kind = light.get("type")
    common = {"type", "intensity", "castShadows"}
    if light.get("castShadows", False):
        raise Unmappable(key + ".castShadows", "shadows are not mapped")
    intensity = colour(light.get("intensity", 1), key + ".intensity")
    if kind == "directional":
        check_keys(light, common | {"direction"}, key)
        direction = normalize(vec3(light["direction"], key + ".direction"))
        position = scale(direction, -far)
        return (f"light_source {{ {sdl_vec(position)} rgb {sdl_vec(intensity)}\n"
                f"  parallel point_at {sdl_vec(add(position, direction))} }}")
    if kind == "point":
        check_keys(light, common | {"position", "attenuation"}, key)
        factor, fade = attenuation_sdl(light, key)
        position = vec3(light["position"], key + ".position")
        return (f"light_source {{ {sdl_vec(position)} rgb {sdl_vec(scale(intensity, factor))}"
                f"\n  {fade} }}")
    if kind == "spot":
        check_keys(light, common | {"position", "axis", "cutoff", "exponent", "attenuation"},
                   key)
        factor, fade = attenuation_sdl(light, key)
        position = vec3(light["position"], key + ".position")
        axis = normalize(vec3(light["axis"], key + ".axis"))
        cutoff = float(light["cutoff"])
        if cutoff >= 90:
            raise Unmappable(key + ".cutoff", "POV-Ray lights no point at 90 degrees or more "
                             "from a spot's axis")
        return (f"light_source {{ {sdl_vec(position)} rgb {sdl_vec(scale(intensity, factor))}"
                f"\n  spotlight point_at {sdl_vec(add(position, axis))} radius {num(cutoff)}"
                f" falloff {num(cutoff)} tightness {num(float(light.get('exponent', 0)))}"
                f"\n  {fade} }}")
    raise Unmappable(key + ".type", f"light type {kind!r} is not mapped")


def convert(scene, width, height):
    """illum scene (parsed JSON) -> POV-Ray SDL text. Raises Unmappable."""
    check_keys(scene, {"camera", "ambient", "background", "render", "lights", "materials",
                       "objects", "fog"}, "")
    camera = scene["camera"]
    check_keys(camera, {"eye", "lookAt", "up", "fovY", "width", "height"}, "camera")
    render = scene.get("render", {})
    check_keys(render, {"spp", "shading", "specular", "transparency", "maxDepth", "shadows",
                        "fresnel", "adcBailout", "bvh"}, "render")
    if render.get("spp", 1) != 1:
        raise Unmappable("render.spp", "only 1 is mapped (POV-Ray's antialiasing samples "
                         "differently)")
    if render.get("shadows", False):
        raise Unmappable("render.shadows", "shadows are not mapped")
    if render.get("shading", "phong") != "phong":
        raise Unmappable("render.shading", "only \"phong\" is mapped (POV-Ray evaluates "
                         "the model at every hit)")
    refract = render.get("transparency", "refract") == "refract"
    max_depth = int(render.get("maxDepth", 8))
    bailout = float(render.get("adcBailout", 0))

    eye = vec3(camera["eye"], "camera.eye")
    look_at = vec3(camera["lookAt"], "camera.lookAt")
    up_hint = vec3(camera.get("up", [0, 1, 0]), "camera.up")
    fov = float(camera.get("fovY", 45))
    forward = normalize(sub(look_at, eye))
    right = normalize(cross(forward, up_hint))
    up = cross(right, forward)
    half_height = math.tan(math.radians(fov) / 2)
    half_width = half_height * width / height

    out = ["// Converted from an illum scene by bench/povray_compare.py.", "#version 3.7;",
           "global_settings {",
           "  assumed_gamma 1.0",
           f"  ambient_light rgb {sdl_vec(colour(scene.get('ambient', 0), 'ambient'))}",
           f"  max_trace_level {max_depth + 1}",
           f"  adc_bailout {num(bailout)}",
           "}",
           "camera { perspective",
           f"  location {sdl_vec(eye)}",
           f"  direction {sdl_vec(forward)}",
           f"  right {sdl_vec(scale(right, 2 * half_width))}",
           f"  up {sdl_vec(scale(up, 2 * half_height))}",
           "}",
           f"background {{ rgb {sdl_vec(colour(scene.get('background', 0), 'background'))} }}"]

    fog = scene.get("fog")
    if fog:
        check_keys(fog, {"density", "color", "background"}, "fog")
        if not fog.get("background", True):
            raise Unmappable("fog.background", "only true is mapped (POV-Ray fogs the sky)")
        density = float(fog.get("density", 0))
        if density > 0:
            out.append(f"fog {{ fog_type 1 distance {num(1.0 / density)} "
                       f"rgb {sdl_vec(colour(fog.get('color', 0.5), 'fog.color'))} }}")

    # Directional lights are put this far away, beyond everything (no shadows anyway).
    far = 1e6
    for i, light in enumerate(scene.get("lights", [])):
        out.append(light_sdl(light, f"lights[{i}]", far))

    materials = {"default": {}}
    materials.update({k: v for k, v in scene.get("materials", {}).items() if k != "comment"})
    textures = {}
    for name, m in materials.items():
        textures[name] = material_texture(m, f"materials.{name}", render)

    def texture_of(obj, key):
        name = obj.get("material", "default")
        if name not in textures:
            raise Unmappable(key + ".material", f"unknown material {name!r}")
        return textures[name]

    for i, obj in enumerate(scene.get("objects", [])):
        key = f"objects[{i}]"
        kind = obj.get("type")
        common = {"type", "name", "transform", "thin"}
        if obj.get("thin", False):
            raise Unmappable(key + ".thin", "thin sheets are not mapped")
        linear, t, s = world_from_object(obj.get("transform"), key + ".transform")
        if kind == "sphere":
            check_keys(obj, common | {"material", "center", "radius"}, key)
            if not (abs(s[0]) == abs(s[1]) == abs(s[2])):
                raise Unmappable(key + ".transform.scale", "a sphere scales uniformly")
            centre = vec3(obj.get("center", [0, 0, 0]), key + ".center")
            centre = add([sum(linear[r][c] * centre[c] for c in range(3)) for r in range(3)], t)
            radius = float(obj.get("radius", 1)) * abs(s[0])
            body, kt, ior = texture_of(obj, key)
            interior = (f"\n  interior {{ ior {num(ior)} }}" if kt > 0 and refract and ior != 1
                        else "")
            out.append(f"sphere {{ {sdl_vec(centre)}, {num(radius)}\n  texture {{ {body} }}"
                       f"{interior}\n  no_shadow }}")
            continue
        if kind in ("quad", "plane", "checkerboard"):
            allowed = common | ({"materials", "size", "divisions"} if kind == "checkerboard"
                                else {"material", "size"})
            check_keys(obj, allowed, key)
            sx, sz = [float(v) for v in obj.get("size", [1, 1])]
            corners = [[-sx / 2, 0, -sz / 2], [sx / 2, 0, -sz / 2], [sx / 2, 0, sz / 2],
                       [-sx / 2, 0, sz / 2]]
            shape = "polygon { 4, " + ", ".join(sdl_vec(c) for c in corners)
            if kind == "checkerboard":
                nx, nz = obj.get("divisions", [8, 8])
                names = obj["materials"]
                pair = [texture_of({"material": n}, key + f".materials[{j}]")
                        for j, n in enumerate(names)]
                if any(kt > 0 for _, kt, _ in pair):
                    raise Unmappable(key + ".materials", "transparency is mapped on spheres "
                                     "only")
                # Texture space: cell (i, k) is [i, i+1) x [k, k+1); y + 0.5 keeps the
                # floor's y = 0 away from the pattern's cell boundary.
                texture = (f"texture {{ checker texture {{ {pair[0][0]} }} "
                           f"texture {{ {pair[1][0]} }}\n"
                           f"    scale <{num(sx / nx)}, 1, {num(sz / nz)}> "
                           f"translate {sdl_vec([-sx / 2, -0.5, -sz / 2])} }}")
            else:
                body, kt, _ = texture_of(obj, key)
                if kt > 0:
                    raise Unmappable(key + ".material", "transparency is mapped on spheres "
                                     "only")
                texture = f"texture {{ {body} }}"
            out.append(f"{shape}\n  {texture}\n  {sdl_matrix(linear, t)}\n  no_shadow }}")
            continue
        if kind == "box":
            check_keys(obj, common | {"material", "size"}, key)
            size = vec3(obj.get("size", [1, 1, 1]), key + ".size")
            body, kt, _ = texture_of(obj, key)
            if kt > 0:
                raise Unmappable(key + ".material", "transparency is mapped on spheres only")
            out.append(f"box {{ {sdl_vec(scale(size, -0.5))}, {sdl_vec(scale(size, 0.5))}\n"
                       f"  texture {{ {body} }}\n  {sdl_matrix(linear, t)}\n  no_shadow }}")
            continue
        raise Unmappable(key + ".type", f"object type {kind!r} is not mapped")
    return "\n".join(out) + "\n"


# ---- rendering, comparing, timing ----------------------------------------------------

def povray_command(povray, pov_name, image_name, width, height):
    kind = "+FE" if image_name.endswith(".exr") else "+FN8"
    return [povray, f"+I{pov_name}", f"+O{image_name}", kind, f"+W{width}", f"+H{height}",
            "-D", "-A", "-GA", "+WT2", "-V"]


def illum_command(illum, scene_path, image_path, width, height):
    return [illum, "render", scene_path, "-o", image_path, "--width", str(width),
            "--height", str(height), "--threads", "2", "--quiet"]


def run(command, cwd=None):
    """Runs a whole process: (wall-clock seconds, CPU seconds user + system, of it and
    its threads, from os.wait4). Raises if it fails."""
    with tempfile.TemporaryFile() as errors:
        start = time.perf_counter()
        process = subprocess.Popen(command, cwd=cwd, stdout=subprocess.DEVNULL,
                                   stderr=errors)
        _, status, usage = os.wait4(process.pid, 0)
        seconds = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        if process.returncode != 0:
            errors.seek(0)
            raise RuntimeError(f"{' '.join(command)} failed ({process.returncode}):\n"
                               + errors.read().decode(errors="replace")[-2000:])
    return seconds, usage.ru_utime + usage.ru_stime


def compare_images(a, b):
    """RMSE and max |a - b| over every pixel and channel, by OpenImageIO's idiff."""
    done = subprocess.run(["idiff", "-abs", a, b], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    text = done.stdout
    rmse = re.search(r"RMS error = ([0-9.eE+-]+|nan|inf)", text)
    peak = re.search(r"Max error\s*=\s*([0-9.eE+-]+|nan|inf)(.*)", text)
    if rmse is None:
        if "PASS" in text:  # idiff prints no figures for identical images
            return 0.0, 0.0, ""
        raise RuntimeError("idiff failed:\n" + text)
    return float(rmse.group(1)), float(peak.group(1)), peak.group(2).strip()


def median_times(samples):
    """Medians of the wall-clock and of the CPU seconds of (wall, cpu) samples."""
    return (statistics.median(w for w, _ in samples), statistics.median(c for _, c in samples))


def warn_if_busy():
    load = os.getloadavg()[0]
    if load >= 0.5:
        print(f"  warning: load average {load:.2f}: other processes compete for the CPUs, "
              "the times below are inflated", flush=True)


def compare_scene(args, scene_path, workdir):
    """Converts, renders and compares one scene, then times it: a dict, or None when the
    images do not match."""
    name = os.path.splitext(os.path.basename(scene_path))[0]
    with open(scene_path) as f:
        scene = json.load(f)
    sdl = convert(scene, args.width, args.height)
    pov_name = name + ".pov"
    with open(os.path.join(workdir, pov_name), "w") as f:
        f.write(sdl)
    # POV-Ray's Debian configuration writes only under /tmp, $HOME and the current
    # folder: it runs in `workdir` with relative names.
    run(povray_command(args.povray, pov_name, name + ".pov.exr", args.width, args.height),
        cwd=workdir)
    illum_image = os.path.join(workdir, name + ".illum.exr")
    run(illum_command(args.illum, scene_path, illum_image, args.width, args.height))
    rmse, peak, where = compare_images(os.path.join(workdir, name + ".pov.exr"), illum_image)
    print(f"{name}: linear RGB RMSE {rmse:.2e}, max {peak:.3g} {where}", flush=True)
    result = {"scene": name, "rmse": rmse, "max": peak}
    if not rmse <= args.threshold:
        print(f"{name}: MISMATCH: RMSE {rmse:.2e} is above {args.threshold:g}; not timed",
              file=sys.stderr)
        return None
    if args.runs == 0:
        return result
    warn_if_busy()
    pov_samples, illum_samples = [], []
    for _ in range(args.runs):  # alternating, so that a slow spell hits both
        pov_samples.append(run(povray_command(args.povray, pov_name, name + ".pov.png",
                                              args.width, args.height), cwd=workdir))
        illum_samples.append(run(illum_command(args.illum, scene_path,
                                               os.path.join(workdir, name + ".illum.png"),
                                               args.width, args.height)))
    result["pov"], result["pov_cpu"] = median_times(pov_samples)
    result["illum"], result["illum_cpu"] = median_times(illum_samples)
    print(f"{name}: POV-Ray {result['pov']:.3f} s, illum {result['illum']:.3f} s "
          f"(wall-clock medians of {args.runs}), ratio {result['pov'] / result['illum']:.1f}x;"
          f" CPU {result['pov_cpu']:.3f} s and {result['illum_cpu']:.3f} s", flush=True)
    return result


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n")[0],
        epilog="Exit status: 0 all matched, 1 a mismatch, 2 a scene or tool error, "
               "77 POV-Ray or idiff not installed (CTest's skip).")
    parser.add_argument("scenes", nargs="*", help="illum scene files (default: the four "
                        "in bench/povray/)")
    parser.add_argument("--illum", default=os.path.join(REPO, "build", "bin", "illum"))
    parser.add_argument("--povray", default="povray")
    parser.add_argument("--size", default="1920x1080", help="WxH (default 1920x1080)")
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each (default "
                        "5; 0 compares only)")
    parser.add_argument("--threshold", type=float, default=2e-3,
                        help="largest linear RGB RMSE accepted (default 2e-3)")
    parser.add_argument("--keep", metavar="DIR", help="keep the .pov files and images here")
    parser.add_argument("--convert-only", action="store_true",
                        help="print the SDL of one scene and exit")
    args = parser.parse_args()
    match = re.fullmatch(r"(\d+)x(\d+)", args.size)
    if not match:
        parser.error("--size expects WxH, such as 1920x1080")
    args.width, args.height = int(match.group(1)), int(match.group(2))
    scenes = args.scenes or [os.path.join(REPO, "bench", "povray", n + ".json")
                             for n in DEFAULT_SCENES]

    if args.convert_only:
        if len(scenes) != 1:
            parser.error("--convert-only takes one scene")
        with open(scenes[0]) as f:
            try:
                sys.stdout.write(convert(json.load(f), args.width, args.height))
            except Unmappable as e:
                print(f"{scenes[0]}: cannot convert: {e}", file=sys.stderr)
                return 2
        return 0

    for tool in (args.povray, "idiff"):
        if shutil.which(tool) is None:
            print(f"{tool} not found: POV-Ray comparison skipped", file=sys.stderr)
            return 77
    if shutil.which(args.illum) is None:
        print(f"illum not found at {args.illum} (build it, or pass --illum)", file=sys.stderr)
        return 2
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        workdir = os.path.abspath(args.keep)
    else:
        workdir = tempfile.mkdtemp(prefix="povray-compare-")
    print(f"illum {args.illum}, POV-Ray {shutil.which(args.povray)}, "
          f"{args.width}x{args.height}, 2 threads, {args.runs} runs", flush=True)
    status, rows = 0, []
    try:
        if args.runs:
            # What any illum process costs before it reads a scene: loading its shared
            # libraries (OpenImageIO's dependencies) and exiting.
            floor = median_times([run([args.illum, "--help"]) for _ in range(args.runs)])
            print(f"illum --help as a whole process: {floor[0]:.3f} s wall, {floor[1]:.3f} "
                  "s CPU (median): the fixed cost of every illum run", flush=True)
        for path in scenes:
            try:
                result = compare_scene(args, os.path.abspath(path), workdir)
            except Unmappable as e:
                print(f"{path}: cannot convert: {e}", file=sys.stderr)
                status = 2
                continue
            if result is None:
                status = max(status, 1)
                continue
            rows.append(result)
    finally:
        if not args.keep:
            shutil.rmtree(workdir, ignore_errors=True)
    if rows and args.runs:
        print("\n| scene | RMSE (linear) | max | POV-Ray s | illum s | ratio "
              "| POV-Ray CPU s | illum CPU s |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for r in rows:
            print(f"| {r['scene']} | {r['rmse']:.2e} | {r['max']:.3g} | {r['pov']:.3f} | "
                  f"{r['illum']:.3f} | {r['pov'] / r['illum']:.1f} | {r['pov_cpu']:.3f} | "
                  f"{r['illum_cpu']:.3f} |")
    return status


if __name__ == "__main__":
    sys.exit(main())
