# The props lit only by emitting meshes: a 1.6 x 0.8 panel (strength 6) over the scene,
# turned towards the props, and a small emissive sphere (colour (1, 0.55, 0.2), strength
# 4) on the floor. Cycles samples them as lights; illum does with --emissive-lights on,
# each a Lambertian emitter of the radiance its emission gives (I = emission / pi).
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
b.panel((0.2, -0.6, 3.0), 1.0, (math.radians(20), 0.0, 0.0),
        b.diffuse("panel", (0.0, 0.0, 0.0), emission=(1.0, 1.0, 1.0), strength=6.0))
bpy_panel = b.bpy.context.object
bpy_panel.scale = (1.6, 0.8, 1.0)
b.sphere((-0.6, -1.6, 0.3), 0.3,
         b.diffuse("glow", (0.0, 0.0, 0.0), emission=(1.0, 0.55, 0.2), strength=4.0))
b.camera()
b.finish(b.here(__file__))
