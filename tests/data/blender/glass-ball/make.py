"""Blender's glass: a glass ball on a diffuse floor under a sun, exported with Blender's
own glTF exporter and rendered with Cycles as the reference.

    blender -b --factory-startup --python tests/data/blender/glass-ball/make.py

Writes scene.glb and cycles.exr beside this file. The ball is a UV sphere of a
Principled BSDF with transmission 1, IOR 1.45 and roughness 0, which the exporter
writes as KHR_materials_transmission (and the ior) with no KHR_materials_volume: a thin
wall to glTF, a solid to Cycles (illum: --gltf-volume closed). Cycles renders direct
light only (diffuse and glossy bounces 0) and enough transmission bounces (4) to pass
through the ball. The ball is invisible to Cycles' shadow rays, as illum's shadow rays
pass a transparent surface filtered by K_t Tf (1 here): neither draws its caustic.
"""

import math
import os

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH, HEIGHT = 160, 120


def clear():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    bpy.context.scene.world = world


def principled(name, base, **inputs):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*base, 1.0)
    for key, value in inputs.items():
        bsdf.inputs[key].default_value = value
    return material


def lambert(material, base):
    """The material's surface as Cycles' Diffuse BSDF (roughness 0: Lambert), after the
    export: glTF's and the chapter's diffuse term are Lambertian, the Principled BSDF's
    is not."""
    nodes, links = material.node_tree.nodes, material.node_tree.links
    for node in list(nodes):
        if node.type == "BSDF_PRINCIPLED":
            nodes.remove(node)
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*base, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    links.new(diffuse.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])


def build():
    clear()
    scene = bpy.context.scene
    floor_base = (0.8, 0.8, 0.8)
    floor_material = principled("floor", floor_base, Roughness=1.0, Specular=0.0)
    bpy.ops.mesh.primitive_plane_add(size=10.0, location=(0.0, 0.0, 0.0))
    floor = bpy.context.object
    floor.name = "floor"
    floor.data.materials.append(floor_material)

    glass = principled("glass", (1.0, 1.0, 1.0), Transmission=1.0, IOR=1.45,
                       Roughness=0.0)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=32, ring_count=16, radius=1.0,
                                         location=(0.0, 0.0, 1.0))
    ball = bpy.context.object
    ball.name = "ball"
    bpy.ops.object.shade_smooth()
    ball.data.materials.append(glass)
    ball.visible_shadow = False

    sun_data = bpy.data.lights.new("sun", type="SUN")
    sun_data.energy = 3.0  # W/m^2
    sun_data.angle = 0.0   # a point-like sun: sharp shadows, as illum's
    sun = bpy.data.objects.new("sun", sun_data)
    sun.rotation_euler = (math.radians(35.0), 0.0, math.radians(30.0))
    scene.collection.objects.link(sun)

    camera_data = bpy.data.cameras.new("camera")
    camera_data.lens = 35.0
    camera = bpy.data.objects.new("camera", camera_data)
    camera.location = (0.0, -7.5, 3.2)
    camera.rotation_euler = (math.radians(72.0), 0.0, 0.0)
    scene.collection.objects.link(camera)
    scene.camera = camera

    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    return floor_material, floor_base


def export():
    bpy.ops.export_scene.gltf(filepath=os.path.join(HERE, "scene.glb"),
                              export_format="GLB", export_cameras=True,
                              export_lights=True, convert_lighting_mode="SPEC")


def render(floor_material, floor_base):
    lambert(floor_material, floor_base)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = 256
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.max_bounces = 4
    cycles.diffuse_bounces = 0
    cycles.glossy_bounces = 0
    cycles.transmission_bounces = 4
    cycles.transparent_max_bounces = 4
    cycles.volume_bounces = 0
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    cycles.seed = 0
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "16"
    settings.exr_codec = "ZIP"
    scene.render.filepath = os.path.join(HERE, "cycles.exr")
    bpy.ops.render.render(write_still=True)


floor_material, floor_base = build()
export()
render(floor_material, floor_base)
