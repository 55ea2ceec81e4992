# Textures as Blender writes them: a floor whose base colour is a checker image (8 x 8
# squares, repeated 3 times across it) and an upright panel whose emission is a striped
# image (strength 1: Blender's OBJ exporter writes map_Ke without Ke, its strength), beside the props under a 3 W/m^2 sun. Exported twice: scene.glb
# (baseColorTexture, emissiveTexture, the PNGs embedded) and scene.obj with its MTL
# (map_Kd, map_Ke, the PNGs beside it); obj.json is the OBJ under the same camera and sun.
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402
import bpy  # noqa: E402

folder = b.here(__file__)
b.reset()
checker = b.checker_image(folder, "checker", 64, 8, (0.15, 0.25, 0.6), (0.9, 0.85, 0.7))
stripes = b.checker_image(folder, "stripes", 32, 4, (0.05, 0.05, 0.05), (1.0, 0.6, 0.2))
floor_material = b.textured("floor", base=checker)
bpy.ops.mesh.primitive_plane_add(size=12.0, location=(0, 0, 0))
floor = b.place(bpy.context.object, floor_material)
for loop in floor.data.uv_layers.active.data:  # three repeats across the floor
    loop.uv = (loop.uv[0] * 3.0, loop.uv[1] * 3.0)
b.box((-1.3, 0.2, 0.5), (1.0, 1.0, 1.0), (0.8, 0.2, 0.15), "red")
b.sphere((0.9, -0.3, 0.6), 0.6, b.diffuse("green", (0.2, 0.7, 0.25)))
glow = b.panel((-0.2, 1.9, 1.2), 1.6, (math.pi / 2, 0, 0),
               b.textured("glow", color=(0, 0, 0), emission=stripes, strength=1.0))
b.emitter_seen_only(glow)
camera = b.camera()
sun = b.light("SUN", (0, 0, 5), 3.0, target=(1.0, 1.6, 0.0))

# The OBJ exporter's axes (forward -Z, up Y): Blender's (x, y, z) is the OBJ's (x, z, -y).
def obj_axes(v):
    return [round(v[0], 6), round(v[2], 6), round(-v[1], 6)]

bpy.context.view_layer.update()  # the aimed objects' matrix_world
view = camera.matrix_world.to_3x3()
forward = view @ b.Vector((0, 0, -1))
up = view @ b.Vector((0, 1, 0))
sun_direction = sun.matrix_world.to_3x3() @ b.Vector((0, 0, -1))
aspect = b.WIDTH / b.HEIGHT
fov_x = 2.0 * math.atan(camera.data.sensor_width / 2.0 / camera.data.lens)
fov_y = math.degrees(2.0 * math.atan(math.tan(fov_x / 2.0) / aspect))
scene = {
    "camera": {"eye": obj_axes(camera.location),
               "lookAt": obj_axes(camera.location + forward), "up": obj_axes(up),
               "fovY": round(fov_y, 6), "width": b.WIDTH, "height": b.HEIGHT},
    "ambient": 0.0,
    # docs/scene-format.md, glTF lights: a sun of E W/m^2 is I_i = E / pi.
    "lights": [{"type": "directional", "intensity": round(3.0 / math.pi, 6),
                "direction": obj_axes(sun_direction)}],
    "objects": [{"type": "mesh", "name": "scene", "file": "scene.obj"}],
}
with open(os.path.join(folder, "obj.json"), "w") as out:
    json.dump(scene, out, indent=1)
    out.write("\n")
b.finish(folder, texcoords=True, obj=True)
