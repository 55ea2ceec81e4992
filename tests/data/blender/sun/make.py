# A 3 W/m^2 sun (angle 0) over the props: glTF writes 3 * 683 lux.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
b.camera()
b.light("SUN", (0, 0, 5), 3.0, target=(1.0, 1.6, 0.0))
b.finish(b.here(__file__))
