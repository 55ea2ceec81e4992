# A warm 200 W point light, a cool 1.5 W/m^2 sun and a 400 W spot over the props.
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
b.camera()
b.light("POINT", (-2.2, -1.0, 2.4), 200.0, color=(1.0, 0.8, 0.6))
b.light("SUN", (0, 0, 5), 1.5, color=(0.6, 0.75, 1.0), target=(-0.8, 0.9, -1.0))
b.light("SPOT", (1.8, -1.2, 3.5), 400.0, target=(0.9, 0.3, 0.0),
        spot_size=math.radians(50.0), spot_blend=0.3)
b.finish(b.here(__file__))
