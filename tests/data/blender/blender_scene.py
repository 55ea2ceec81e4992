# What every make.py in tests/data/blender/ shares: a diffuse-only scene in Blender,
# exported to scene.glb with Blender's own glTF exporter and rendered by Cycles, direct
# light only, to cycles.exr (scene-linear). Run through Blender:
#   blender -b --factory-startup --python tests/data/blender/<scene>/make.py
# README.md says what the files are for.

import math
import os

import bpy
from mathutils import Vector

WIDTH, HEIGHT = 160, 120
SAMPLES = 256


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world
    return scene


def diffuse(name, color, emission=(0, 0, 0), strength=0.0):
    """A Principled BSDF that reflects as a diffuse surface: roughness 1, specular 0."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1)
    bsdf.inputs["Metallic"].default_value = 0.0
    bsdf.inputs["Specular"].default_value = 0.0
    bsdf.inputs["Roughness"].default_value = 1.0
    bsdf.inputs["Emission"].default_value = (*emission, 1)
    bsdf.inputs["Emission Strength"].default_value = strength
    return material


def checker_image(folder, name, size, cells, dark, light):
    """A size x size PNG of cells x cells squares of two sRGB colours, saved in `folder`
    (the OBJ exporter's map paths and the glTF exporter's embedded copy are this file)."""
    image = bpy.data.images.new(name, size, size, alpha=False)
    pixels = []
    for y in range(size):
        for x in range(size):
            colour = light if (x * cells // size + y * cells // size) % 2 == 0 else dark
            pixels.extend((*colour, 1.0))
    image.pixels = pixels
    image.filepath_raw = os.path.join(folder, name + ".png")
    image.file_format = "PNG"
    image.save()
    return image


def textured(name, base=None, color=(0.8, 0.8, 0.8), emission=None, strength=0.0):
    """diffuse() with an image on its base colour and/or emission (Image Texture nodes,
    linear interpolation, the mesh's UVs)."""
    material = diffuse(name, color, (1, 1, 1) if emission else (0, 0, 0), strength)
    nodes, links = material.node_tree.nodes, material.node_tree.links
    bsdf = nodes["Principled BSDF"]
    for image, socket in ((base, "Base Color"), (emission, "Emission")):
        if image is None:
            continue
        node = nodes.new("ShaderNodeTexImage")
        node.image = image
        node.interpolation = "Linear"
        links.new(node.outputs["Color"], bsdf.inputs[socket])
    return material


def panel(location, size, rotation, material):
    """A size x size plane (its UVs 0..1), turned by `rotation` (Euler, radians)."""
    bpy.ops.mesh.primitive_plane_add(size=size, location=location, rotation=rotation)
    return place(bpy.context.object, material)


def place(obj, material):
    obj.data.materials.append(material)
    return obj


def floor(color=(0.8, 0.8, 0.8), size=12.0):
    bpy.ops.mesh.primitive_plane_add(size=size, location=(0, 0, 0))
    return place(bpy.context.object, diffuse("floor", color))


def box(location, size, color, name="box"):
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=location)
    obj = bpy.context.object
    obj.scale = size
    bpy.ops.object.transform_apply(scale=True)
    return place(obj, diffuse(name, color))


def sphere(location, radius, material):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=40, ring_count=20, radius=radius,
                                         location=location)
    obj = bpy.context.object
    bpy.ops.object.shade_smooth()
    return place(obj, material)


def props():
    """The floor, a red box, a green sphere and a tall blue box."""
    floor()
    box((-1.3, 0.2, 0.5), (1.0, 1.0, 1.0), (0.8, 0.2, 0.15), "red")
    sphere((0.9, -0.3, 0.6), 0.6, diffuse("green", (0.2, 0.7, 0.25)))
    box((0.4, 1.6, 0.9), (0.6, 0.6, 1.8), (0.15, 0.3, 0.8), "blue")


def aim(obj, target):
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def camera(location=(0.0, -6.5, 3.6), target=(0.0, 0.2, 0.5), lens=32.0):
    data = bpy.data.cameras.new("camera")
    data.lens = lens
    obj = bpy.data.objects.new("camera", data)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    aim(obj, target)
    bpy.context.scene.camera = obj
    return obj


def light(kind, location, energy, color=(1, 1, 1), target=None, **settings):
    """A point light (radius 0), a sun (angle 0) or a spot (radius 0)."""
    data = bpy.data.lights.new(kind.lower(), kind)
    data.energy = energy
    data.color = color
    if kind == "SUN":
        data.angle = 0.0
    else:
        data.shadow_soft_size = 0.0
    for key, value in settings.items():
        setattr(data, key, value)
    obj = bpy.data.objects.new(kind.lower(), data)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    if target is not None:
        aim(obj, target)
    return obj


def glass(name, ior):
    """A Principled BSDF of clear glass: transmission 1, roughness 0. The exporter writes
    KHR_materials_transmission and the ior, and no KHR_materials_volume."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (1, 1, 1, 1)
    bsdf.inputs["Transmission"].default_value = 1.0
    bsdf.inputs["IOR"].default_value = ior
    bsdf.inputs["Roughness"].default_value = 0.0
    return material


def finish(folder, transmission_bounces=0, texcoords=False, obj=False):
    """Exports folder/scene.glb (after the render size, which sets the camera's aspect
    ratio; with UVs when `texcoords`), with `obj` folder/scene.obj and its MTL too (Blender's
    OBJ exporter, its maps' paths relative), and renders folder/cycles.exr: direct light
    only, through up to `transmission_bounces` glass surfaces."""
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = SAMPLES
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.seed = 1
    scene.cycles.pixel_filter_type = "BOX"  # as illum's samples: each pixel's own area
    scene.cycles.filter_width = 1.0
    scene.cycles.max_bounces = max(1, transmission_bounces)
    scene.cycles.diffuse_bounces = 0
    scene.cycles.glossy_bounces = 0
    scene.cycles.transmission_bounces = transmission_bounces
    scene.cycles.volume_bounces = 0
    scene.cycles.transparent_max_bounces = transmission_bounces
    scene.cycles.caustics_reflective = False
    scene.cycles.caustics_refractive = False
    scene.render.resolution_x = WIDTH
    scene.render.resolution_y = HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_mode = "RGB"
    settings.color_depth = "16"
    settings.exr_codec = "ZIP"
    scene.render.filepath = os.path.join(folder, "cycles.exr")
    bpy.ops.export_scene.gltf(filepath=os.path.join(folder, "scene.glb"),
                              export_format="GLB", export_lights=True,
                              export_cameras=True, export_texcoords=texcoords,
                              export_normals=True, export_apply=True)
    if obj:
        bpy.ops.wm.obj_export(filepath=os.path.join(folder, "scene.obj"),
                              export_materials=True, export_uv=True,
                              export_normals=True, apply_modifiers=True,
                              path_mode="RELATIVE")
    lambert_for_cycles()
    bpy.ops.render.render(write_still=True)


def lambert_for_cycles():
    """After the export: each Principled BSDF's diffuse lobe as a Lambert surface (a
    Diffuse BSDF, roughness 0) of its base colour, plus its emission, for Cycles. glTF's
    BRDF is Lambertian, as the chapter's diffuse term; the Principled BSDF's is Disney's,
    which at roughness 1 is retro-reflective: up to 25% brighter than Lambert on the far
    floor, seen at grazing angles."""
    for material in bpy.data.materials:
        if not material.use_nodes:
            continue
        nodes, links = material.node_tree.nodes, material.node_tree.links
        bsdf = nodes.get("Principled BSDF")
        if bsdf is None or bsdf.inputs["Transmission"].default_value > 0.0:
            continue  # glass stays Cycles' own
        lambert = nodes.new("ShaderNodeBsdfDiffuse")
        lambert.inputs["Color"].default_value = bsdf.inputs["Base Color"].default_value
        lambert.inputs["Roughness"].default_value = 0.0
        # A textured input keeps its image.
        for link in list(bsdf.inputs["Base Color"].links):
            links.new(link.from_socket, lambert.inputs["Color"])
        surface = lambert.outputs["BSDF"]
        strength = bsdf.inputs["Emission Strength"].default_value
        if strength > 0.0:
            emission = nodes.new("ShaderNodeEmission")
            emission.inputs["Color"].default_value = bsdf.inputs["Emission"].default_value
            emission.inputs["Strength"].default_value = strength
            for link in list(bsdf.inputs["Emission"].links):
                links.new(link.from_socket, emission.inputs["Color"])
            add = nodes.new("ShaderNodeAddShader")
            links.new(surface, add.inputs[0])
            links.new(emission.outputs["Emission"], add.inputs[1])
            surface = add.outputs["Shader"]
        links.new(surface, nodes["Material Output"].inputs["Surface"])


def here(file):
    return os.path.dirname(os.path.abspath(file))


def emitter_seen_only(obj):
    """Cycles: the emitter is seen and casts shadows but lights nothing, as illum's
    emission (the chapter's I_emiss is added to the surface's own intensity only)."""
    obj.visible_diffuse = False
    obj.visible_glossy = False
    obj.visible_transmission = False
    obj.visible_volume_scatter = False
    for material in obj.data.materials:
        material.cycles.sample_as_light = False
