#!/usr/bin/env python3
"""A level of N rocks for measuring (scree-export's and scree-render's scale figures):
the default level's terrain stretched so that one layer of N small boulders fits at the bundled
level's density, every other layer dropped, no timeline. Paths are made absolute so the file can
live anywhere.

    python3 tools/big-level.py 1000000 /tmp/million.json
    build/tools/scree-export /tmp/million.json -o /tmp/million.glb
"""
import json
import math
import os
import sys

if len(sys.argv) != 3:
    sys.exit("usage: tools/big-level.py N OUT.json")
n, out = int(sys.argv[1]), sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from level_paths import load_absolute  # noqa: E402

scene = load_absolute(os.path.join(here, "..", "content", "scenes", "default.json"))
spacing = 0.5
# Room for N rocks: the Poisson candidates of a square of side s at this spacing are about
# 0.7 (s / spacing)^2; ask for 1.5 N of them.
size = max(128.0, math.sqrt(1.5 * n / 0.7) * spacing)
scene["terrain"]["size"] = round(size, 1)
scene["terrain"]["height"] = scene["terrain"]["height"] * size / 128.0
boulder = next(a["name"] for a in scene["assets"] if "rock" in a["mesh"] or a["name"] == "boulder")
scene["layers"] = [{"id": 1, "name": "rocks", "asset": boulder, "seed": 8, "count": n, "spacing": spacing,
                    "scale": [0.12, 0.3], "rotation": "random", "align": 1.0, "sink": 0.2, "avoid_overlap": False,
                    "poisson": "tiles"}]
scene["instances"] = []
scene["timeline"] = {"duration": 10.0, "fps": 24.0, "time": 0.0, "tracks": []}
for cam in scene.get("cameras", []):
    k = size / 128.0
    cam["position"] = [c * k for c in cam["position"]]
    cam["target"] = [c * k for c in cam["target"]]
    cam["far"] = max(cam.get("far", 500.0), 4 * size)
with open(out, "w") as f:
    json.dump(scene, f, indent=1)
print(f"{out}: {n} rocks on a {size:.0f} m terrain")
