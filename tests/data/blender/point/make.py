# A 300 W point light (radius 0) over the props: glTF writes 300 / 4pi * 683 cd.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import blender_scene as b  # noqa: E402

b.reset()
b.props()
b.camera()
b.light("POINT", (1.8, -1.6, 3.2), 300.0)
b.finish(b.here(__file__))
