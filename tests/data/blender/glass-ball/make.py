# Blender's glass: a glass ball (transmission 1, IOR 1.45, roughness 0) on a diffuse
# floor under a 3 W/m^2 sun. The exporter writes KHR_materials_transmission and the ior
# with no KHR_materials_volume: a thin wall to glTF, a solid to Cycles (illum:
# --gltf-volume closed). Cycles renders direct light through up to 4 glass surfaces. The
# ball is invisible to Cycles' shadow rays, as illum's shadow rays pass a transparent
# surface filtered by K_t Tf (1 here): neither draws its caustic.
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.floor(size=10.0)
ball = b.sphere((0.0, 0.0, 1.0), 1.0, b.glass("glass", 1.45))
ball.visible_shadow = False
sun = b.light("SUN", (0.0, 0.0, 5.0), 3.0)
sun.rotation_euler = (math.radians(35.0), 0.0, math.radians(30.0))
b.camera(location=(0.0, -7.5, 3.2), target=(0.0, 0.0, 0.8), lens=35.0)
b.finish(b.here(__file__), transmission_bounces=4)
