"""Where Cycles looks up an equirectangular world image: a 64 x 32 image of four
coloured quarters around (s in [0, 1/4) red, [1/4, 1/2) green, [1/2, 3/4) blue, [3/4, 1)
white), the lower half a quarter as bright, as the world's Environment Texture (closest
texel); a 5-degree camera looks along each direction below and the colour of its first
pixel (the lower left: slightly to the left of the direction) goes into cycles.json.
tests/shading/environment_map_test.cpp checks that illum's mapping finds the same
quarters. Run: blender -b --factory-startup --python make.py (Blender 3.4)."""

import json
import math
import os

import bpy
import mathutils

HERE = os.path.dirname(os.path.abspath(__file__))
W, H = 64, 32
QUARTERS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
# Blender's axes, z up.
DIRECTIONS = {"+x": (1, 0, 0.3), "-x": (-1, 0, 0.3), "+y": (0, 1, 0.3), "-y": (0, -1, 0.3),
              "+x below": (1, 0, -0.3), "-y below": (0, -1, -0.3)}


def main():
    image = bpy.data.images.new("quarters", W, H, float_buffer=True, alpha=False)
    pixels = []
    for y in range(H):  # Blender's rows from the bottom
        for x in range(W):
            c = QUARTERS[x * 4 // W]
            k = 1.0 if y >= H // 2 else 0.25
            pixels += [c[0] * k, c[1] * k, c[2] * k, 1.0]
    image.pixels = pixels
    path = os.path.join(bpy.app.tempdir or "/tmp", "quarters.exr")
    image.filepath_raw = path
    image.file_format = "OPEN_EXR"
    image.save()

    scene = bpy.context.scene
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    world = bpy.data.worlds.new("world")
    scene.world = world
    world.use_nodes = True
    nodes = world.node_tree.nodes
    environment = nodes.new("ShaderNodeTexEnvironment")
    environment.image = bpy.data.images.load(path)
    environment.interpolation = "Closest"
    world.node_tree.links.new(environment.outputs["Color"],
                              nodes["Background"].inputs["Color"])
    camera = bpy.data.cameras.new("camera")
    camera.angle = math.radians(5)
    camera_object = bpy.data.objects.new("camera", camera)
    scene.collection.objects.link(camera_object)
    scene.camera = camera_object
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 4
    scene.cycles.use_denoising = False
    scene.view_settings.view_transform = "Standard"
    scene.render.resolution_x = scene.render.resolution_y = 4
    scene.render.image_settings.file_format = "OPEN_EXR"
    seen = {}
    for name, d in DIRECTIONS.items():
        v = mathutils.Vector(d).normalized()
        camera_object.rotation_euler = v.to_track_quat("-Z", "Y").to_euler()
        scene.render.filepath = os.path.join(bpy.app.tempdir or "/tmp", "probe.exr")
        bpy.ops.render.render(write_still=True)
        probe = bpy.data.images.load(scene.render.filepath, check_existing=False)
        first = probe.pixels[:3]
        quarter = max(range(4), key=lambda q: -sum(
            (first[c] / max(first) - QUARTERS[q][c]) ** 2 for c in range(3)))
        seen[name] = {"direction": d, "quarter": quarter,
                      "above": bool(max(first) > 0.75)}
    with open(os.path.join(HERE, "cycles.json"), "w") as out:
        json.dump({"comment": "written by make.py: Cycles' quarter of the image, and "
                   "whether the bright upper half, along each direction (Blender's "
                   "axes, z up), seen slightly to its left",
                   "seen": seen}, out, indent=2)


main()
