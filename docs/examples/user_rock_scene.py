# The scene of docs/user-rock.png: the user's rock alone, the snow preset at a coverage, with its
# baked maps (cavity "baked") or a flat cavity ("flat"), the generic stone map Scree gives an
# imported mesh.   python3 docs/examples/user_rock_scene.py DIR COVERAGE baked|flat > scene.json
import json, os, sys
d, cov, cav = sys.argv[1], float(sys.argv[2]), sys.argv[3]
root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
scene = json.load(open(os.path.join(root, "content", "scenes", "default.json")))
tex = os.path.join(root, "content", "textures")
scene["assets"] = [{"name": "user_rock", "mesh": os.path.join(d, "user_rock.obj"), "subdivision": 0, "textures": {
    "diffuse": os.path.join(tex, "stone_diffuse.png"), "specular": os.path.join(tex, "stone_specular.png"),
    "normal": os.path.join(d, "baked", "user_rock_normal.png"),
    "cavity": os.path.join(d, "baked", "user_rock_cavity.png") if cav == "baked" else os.path.join(d, "flat_cavity.png"),
    "detail_diffuse": os.path.join(tex, "detail_diffuse.png"), "detail_normal": os.path.join(tex, "detail_normal.png")}}]
for k in ("terrain", "layers", "timeline"):
    scene.pop(k, None)
scene["deposit"] = {"preset": "snow", "coverage": cov}
scene["instances"] = [{"id": 1, "position": [0, 0, 0], "rotation": [0, 20, 0]}]
scene["cameras"] = [{"name": "look", "position": [0.2, 1.7, 2.3], "target": [0, 0.1, 0], "fov": 40}]
scene["render"]["width"], scene["render"]["height"] = 420, 320
print(json.dumps(scene, indent=1))
