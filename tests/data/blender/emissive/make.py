# An emissive sphere (colour (1, 0.55, 0.2), strength 4: glTF's emissiveFactor and
# KHR_materials_emissive_strength) beside the props under a 1 W/m^2 sun. It is seen and
# casts a shadow but lights nothing, in Cycles as in illum.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
glow = b.sphere((-0.6, -1.6, 0.5), 0.5,
                b.diffuse("glow", (0.0, 0.0, 0.0), emission=(1.0, 0.55, 0.2), strength=4.0))
b.emitter_seen_only(glow)
b.camera()
b.light("SUN", (0, 0, 5), 1.0, target=(-1.0, 1.2, -0.2))
b.finish(b.here(__file__))
