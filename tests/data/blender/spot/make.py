# An 800 W spot (radius 0, a 70 degree cone, blend 0.01) over the props: glTF writes
# 800 / 4pi * 683 cd, as for a point light, and inner and outer cone angles.
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
b.camera()
b.light("SPOT", (0.6, -2.2, 4.2), 800.0, target=(0.0, 0.4, 0.0),
        spot_size=math.radians(70.0), spot_blend=0.01)
b.finish(b.here(__file__))
