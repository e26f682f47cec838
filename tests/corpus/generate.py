#!/usr/bin/env python3
"""Generates the bad-input corpus into OUT: scenes that are each wrong in one way, plus the broken
assets (OBJ, PNG, EXR) they point at. Deterministic. Writes OUT/manifest.json: for every scene,
the file the error must name ("culprit") and a phrase the message must contain ("expect").

Usage: generate.py OUT CONTENT_DIR
"""
import json, os, random, struct, sys, zlib

out, content = sys.argv[1], os.path.abspath(sys.argv[2])
os.makedirs(out, exist_ok=True)
rng = random.Random(1234)
default_path = os.path.join(content, "scenes", "default.json")
default_text = open(default_path).read()
base = json.loads(default_text)
manifest = []

def absolutise(doc):
    """Rewrites the default scene's relative paths to absolute ones so the copy works from OUT."""
    d = json.loads(json.dumps(doc))
    scenes = os.path.join(content, "scenes")
    fix = lambda p: os.path.normpath(os.path.join(scenes, p))
    for a in d["assets"]:
        a["mesh"] = fix(a["mesh"])
        for k in a["textures"]: a["textures"][k] = fix(a["textures"][k])
    for k in d["terrain"]["textures"]: d["terrain"]["textures"][k] = fix(d["terrain"]["textures"][k])
    for k in d.get("deposit_textures", {}): d["deposit_textures"][k] = fix(d["deposit_textures"][k])
    for layer in d.get("layers", []):
        if "density_mask" in layer: layer["density_mask"] = fix(layer["density_mask"])
    return d

good = absolutise(base)
# Keep each case quick: little erosion. Hand-placed instances give the instance cases a target.
good["terrain"].setdefault("erosion", {})["droplets"] = 2000
good["instances"] = [{"id": i + 1, "position": [i * 3.0, 0, 0], "rotation": [0, 0, 0], "scale": 1, "anchor": "terrain",
                      "deposit": {"coverage": 0.5}} for i in range(4)]

def write(name, data):
    path = os.path.join(out, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path

def case(name, text, expect, culprit=None):
    write(name, text)
    manifest.append({"scene": name, "culprit": culprit or name, "expect": expect})

def variant(name, expect, edit, culprit=None):
    d = json.loads(json.dumps(good))
    edit(d)
    case(name, json.dumps(d, indent=1), expect, culprit)

good_text = json.dumps(good, indent=1)

# Truncated scenes.
for i, frac in enumerate([0.0, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99]):
    case(f"truncated_{i}.json", good_text[: int(len(good_text) * frac)], "invalid JSON" if frac > 0 else "invalid JSON")
# Byte-flipped scenes: a control character anywhere is invalid JSON, in or out of strings.
for i in range(12):
    b = bytearray(good_text.encode())
    pos = rng.randrange(len(b))
    b[pos] = rng.choice([0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x0B, 0x0C, 0x1F])
    case(f"flipped_{i}.json", bytes(b), "invalid JSON")
case("empty.json", "", "invalid JSON")
case("binary.json", bytes(rng.randrange(256) for _ in range(4096)), "invalid JSON")
case("top_level_array.json", "[1, 2, 3]", "$: expected an object, got an array")
case("not_scree.json", '{"format": "gltf", "version": 1}', "$.format: expected \"scree-scene\", got \"gltf\"")
case("newer_version.json", '{"format": "scree-scene", "version": 8}', "newer than this program")
case("version_string.json", '{"format": "scree-scene", "version": "1"}', "$.version: expected an integer")

# Wrong types.
variant("type_asset.json", "$.assets: expected an array", lambda d: d.update(assets=5))
variant("assets_empty.json", "$.assets: needs at least one asset", lambda d: d.update(assets=[]))
variant("asset_duplicate.json", "$.assets[1].name: duplicate asset name", lambda d: d["assets"][1].update(name=d["assets"][0]["name"]))
variant("type_instances.json", "$.instances: expected an array", lambda d: d.update(instances={}))
variant("type_scale.json", "$.instances[0].scale: expected an array of 3 numbers, got a string", lambda d: d["instances"][0].update(scale="big"))
variant("type_position.json", "$.instances[0].position[1]: expected a number, got a string", lambda d: d["instances"][0].update(position=[1, "a", 3]))
variant("type_fov.json", "$.cameras[0].fov: expected a number, got a boolean", lambda d: d["cameras"][0].update(fov=True))
variant("type_coverage.json", "$.instances[2].deposit.coverage: expected a number, got an array", lambda d: d["instances"][2]["deposit"].update(coverage=[0.5]))
variant("type_mesh.json", "$.assets[0].mesh: expected a string, got null", lambda d: d["assets"][0].update(mesh=None))
variant("unknown_field.json", "$.sun.colour: unknown field", lambda d: d["sun"].update(colour=[1, 1, 1]))
variant("duplicate_id.json", "duplicate id", lambda d: d["instances"][1].update(id=d["instances"][0]["id"]))

# NaN / Inf (JSON has no NaN; literals and overflowing numbers must both be refused).
def replaced(text, old, new):
    """text with its first `old` replaced; a pattern the scene no longer holds is an error here,
    not a case that silently tests nothing."""
    assert old in text, "generate.py: %r is not in the default scene any more" % old
    return text.replace(old, new, 1)

case("nan_literal.json", replaced(good_text, '"exposure": 1.0', '"exposure": NaN'), "invalid JSON")
case("inf_literal.json", replaced(good_text, '"exposure": 1.0', '"exposure": -Infinity'), "invalid JSON")
case("inf_number.json", replaced(good_text, '"exposure": 1.0', '"exposure": 1e999'), "number overflow")
case("inf_position.json", replaced(good_text, '"position": [\n    0.0,', '"position": [\n    1e400,'), "number overflow")

# Absurd values.
variant("huge_heightfield.json", "$.terrain.resolution: value 1000000 is outside the allowed range", lambda d: d["terrain"].update(resolution=1000000))
variant("negative_size.json", "$.terrain.size: value -5 is outside the allowed range", lambda d: d["terrain"].update(size=-5))
variant("zero_scale.json", "$.instances[0].scale: value 0 is outside the allowed range", lambda d: d["instances"][0].update(scale=0))
variant("subdivision_20.json", "$.assets[0].subdivision: value 20 is outside the allowed range [0, 6]", lambda d: d["assets"][0].update(subdivision=20))
variant("huge_render.json", "$.render.width: value 1000000000 is outside the allowed range", lambda d: d["render"].update(width=1000000000))
variant("samples_1000.json", "$.render.samples: value 1000 is outside the allowed range [1, 16]", lambda d: d["render"].update(samples=1000))
variant("zero_direction.json", "zero vector", lambda d: d["deposit"].update(direction=[0, 0, 0]))
variant("near_far.json", "far must be greater", lambda d: d["cameras"][0].update(near=10, far=1))
def many(d):
    d["instances"] = [{"id": i, "position": [0, 0, 0]} for i in range(100001)]
variant("too_many_instances.json", "over the limit", many)
variant("huge_id.json", "$.instances[0].id: expected an integer in [0, 4294967295]", lambda d: d["instances"][0].update(id=10**12))

# Scatter layers, erosion and heightmaps.
variant("layer_count_and_density.json", "$.layers[0].count: give either", lambda d: d["layers"][0].update(count=10))
variant("layer_slope_inverted.json", "$.layers[1].slope: minimum is above maximum", lambda d: d["layers"][1].update(slope=[60, 10]))
variant("layer_unknown_asset.json", "no asset named", lambda d: d["layers"][0].update(asset="tree"))
variant("layer_tiny_spacing.json", "raise the spacing", lambda d: d["layers"][0].update(spacing=0.002))
variant("layer_duplicate_name.json", "duplicate layer name", lambda d: d["layers"][1].update(name=d["layers"][0]["name"]))
variant("layer_rotation.json", "$.layers[0].rotation: expected \"yaw\" or \"random\", got \"spin\"", lambda d: d["layers"][0].update(rotation="spin"))
variant("layer_override_type.json", "$.layers[0].overrides[0].position: expected an array of 3 numbers, got a string", lambda d: d["layers"][0].update(overrides=[{"id": 1, "position": "here"}]))
variant("layer_unknown_field.json", "$.layers[2].densty: unknown field", lambda d: d["layers"][2].update(densty=3))
def many_overrides(d):
    d["layers"][0]["overrides"] = [{"id": i, "deleted": True} for i in range(40000)]
variant("layer_too_many_overrides.json", "over the limit", many_overrides)
variant("layers_without_terrain.json", "scatter layers need a terrain", lambda d: d.pop("terrain"))
variant("erosion_negative.json", "$.terrain.erosion.droplets: value -5 is outside the allowed range", lambda d: d["terrain"]["erosion"].update(droplets=-5))
variant("erosion_huge.json", "$.terrain.erosion.droplets: value 1000000000000 is outside the allowed range", lambda d: d["terrain"]["erosion"].update(droplets=10**12))
variant("missing_mask.json", "file not found", lambda d: d["layers"][0].update(density_mask=os.path.join(out, "no_such_mask.png")), "no_such_mask.png")
def heightmap(path, extra=None):
    def edit(d):
        t = d["terrain"]
        t.pop("size"); t.pop("resolution")
        t["heightmap"] = {"path": path, "metres_per_pixel": 0.5, "min_height": 0, "max_height": 20}
        if extra: t["heightmap"].update(extra)
    return edit
variant("heightmap_missing.json", "file not found", heightmap(os.path.join(out, "no_such_height.png")), "no_such_height.png")
variant("heightmap_range.json", "$.terrain.heightmap.max_height: must be above", heightmap(os.path.join(content, "textures", "boulder_mask.png"), {"max_height": -1}))
variant("heightmap_with_size.json", "$.terrain.size: comes from the heightmap",
        lambda d: (heightmap(os.path.join(content, "textures", "boulder_mask.png"))(d), d["terrain"].update(size=10)))
# Not square: the ground diffuse map is square, so write a 3x2 grey PNG.
def tiny_png(w, h):
    raw = b"".join(b"\0" + bytes([128] * w) for _ in range(h))
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) + png_chunk(b"IDAT", zlib.compress(raw)) + png_chunk(b"IEND", b"")

# Missing and unreadable referenced files.
variant("missing_mesh.json", "file not found", lambda d: d["assets"][0].update(mesh=os.path.join(out, "no_such_rock.obj")), "no_such_rock.obj")
variant("missing_texture.json", "file not found",
        lambda d: d["assets"][0]["textures"].update(cavity=os.path.join(out, "no_such_cavity.png")), "no_such_cavity.png")
os.makedirs(os.path.join(out, "a_folder.png"), exist_ok=True)
variant("texture_is_folder.json", "is a directory, not an image", lambda d: d["terrain"]["textures"].update(normal=os.path.join(out, "a_folder.png")), "a_folder.png")
os.makedirs(os.path.join(out, "a_folder.obj"), exist_ok=True)
variant("mesh_is_folder.json", "is a directory", lambda d: d["assets"][0].update(mesh=os.path.join(out, "a_folder.obj")), "a_folder.obj")

# Corrupt images.
png = open(os.path.join(content, "textures", "detail_diffuse.png"), "rb").read()
def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
# name -> (content, what the message must say is wrong)
images = {
    "truncated.png": png[: len(png) // 3],
    "garbage.png": bytes(rng.randrange(256) for _ in range(2000)),
    "header_only.png": png[:8],
    "zero_length.png": b"",
    "bad_crc.png": png[:40] + bytes(b ^ 0x5A for b in png[40:400]) + png[400:],
    "claims_huge.png": b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)) + png_chunk(b"IEND", b""),
    "claims_4k_truncated.png": b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 4096, 4096, 8, 2, 0, 0, 0))
                               + png_chunk(b"IDAT", zlib.compress(b"\0" * 5000)) + png_chunk(b"IEND", b""),
    "huge_window.exr": b"v/1\x01\x02\x00\x00\x00" + b"dataWindow\x00box2i\x00" + struct.pack("<i4i", 16, 0, 0, 199999, 99999) + b"\x00",
    "truncated.exr": b"v/1\x01\x02\x00\x00\x00channels\x00chlist\x00" + bytes(40),
    "garbage.exr": bytes(rng.randrange(256) for _ in range(3000)),
}
write("not_square.png", tiny_png(3, 2))
variant("heightmap_not_square.json", "must be square", heightmap(os.path.join(out, "not_square.png")), "not_square.png")
image_problems = {
    "truncated.png": "corrupt image data", "garbage.png": "cannot read image (Not a PNG file)",
    "header_only.png": "cannot read image", "zero_length.png": "cannot read image (Not a PNG file)",
    "bad_crc.png": "cannot read image", "claims_huge.png": "cannot read image",
    "claims_4k_truncated.png": "corrupt image data", "huge_window.exr": "is outside the limit",
    "truncated.exr": "cannot read image", "garbage.exr": "is not an OpenEXR file",
}
for name, data in images.items():
    path = write(name, data)
    variant(f"image_{name.replace('.', '_')}.json", image_problems[name], lambda d, p=path: d["assets"][0]["textures"].update(diffuse=p), name)

# Malformed OBJ.
# name -> (content, phrase the message must contain)
objs = {
    "bad_index.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n", "vertex index '7' is out of range"),
    "zero_index.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n", "vertex index '0' is out of range"),
    "empty.obj": ("", "file is empty"),
    "no_faces.obj": ("v 0 0 0\nv 1 0 0\n", "no faces"),
    "nan_vertex.obj": ("v nan 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "not a finite number"),
    "huge_coordinate.obj": ("v 1e39 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "not a finite number"),
    "huge_index.obj": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 99999999999999999999999\n", "is out of range"),
    "binary_garbage.obj": (b"v 0 0 0\n" + bytes(rng.randrange(0, 256) for _ in range(8192)), "binary data (NUL byte) in a text OBJ"),
    "ngon_too_big.obj": ("".join(f"v {i} {i % 3} 0\n" for i in range(4097)) + "f " + " ".join(str(i + 1) for i in range(4097)) + "\n",
                         "more than 4096 vertices"),
    "vertex_weight.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nvw 0 1e10 1\n", "unsupported statement 'vw'"),
    "lone_cr.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\n# c\rf 1 2 99999999999999999999\n", "stray control character"),
    "bad_uv_index.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "texture coordinate index '2' is out of range"),
}
for name, (data, phrase) in objs.items():
    path = write(name, data)
    variant(f"obj_{name.replace('.', '_')}.json", phrase, lambda d, p=path: d["assets"][0].update(mesh=p), name)
# glTF: a square whose JSON each case spoils; binary cases cut or corrupt a GLB.
import base64, json as _json, struct
def gltf_square(spoil=None):
    pos = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)
    idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    binary = pos + idx
    d = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0, "nodes": [{"mesh": 0}],
         "meshes": [{"name": "sq", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
         "buffers": [{"byteLength": len(binary), "uri": "data:application/octet-stream;base64," + base64.b64encode(binary).decode()}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                       {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
    if spoil: spoil(d)
    return d, binary
def glb(d, binary):
    d = _json.loads(_json.dumps(d)); d["buffers"][0].pop("uri", None)
    j = _json.dumps(d).encode(); j += b" " * (-len(j) % 4); b = binary + b"\0" * (-len(binary) % 4)
    return b"glTF" + struct.pack("<II", 2, 28 + len(j) + len(b)) + struct.pack("<I", len(j)) + b"JSON" + j + struct.pack("<I", len(b)) + b"BIN\0" + b
gltfs = {
    "escape.gltf": (_json.dumps(gltf_square(lambda d: d["buffers"][0].update(uri="../../secret.bin"))[0]), "leaves the file's folder"),
    "network.gltf": (_json.dumps(gltf_square(lambda d: d["buffers"][0].update(uri="http://example.com/rock.bin"))[0]), "points to a network"),
    "absolute.gltf": (_json.dumps(gltf_square(lambda d: d["buffers"][0].update(uri="/etc/passwd"))[0]), "is an absolute path"),
    "accessor_past_view.gltf": (_json.dumps(gltf_square(lambda d: d["accessors"][0].update(count=400))[0]), "run past the end of its buffer view"),
    "index_past_vertices.gltf": (_json.dumps(gltf_square(lambda d: d["accessors"][0].update(count=2))[0]), "index 2 is past its 2 vertices"),
    "not_json.gltf": ("{ this is not json", "not a glTF file"),
    "draco.gltf": (_json.dumps(gltf_square(lambda d: d.update(extensionsUsed=["KHR_draco_mesh_compression"], extensionsRequired=["KHR_draco_mesh_compression"]))[0]), "KHR_draco_mesh_compression"),
    "truncated.glb": (glb(*gltf_square())[:40], "GLB length field says"),
    "wrong_length.glb": (glb(*gltf_square())[:-4] + b"\0\0\0\0\0\0\0\0", "GLB length field"),
}
for name, (data, phrase) in gltfs.items():
    path = write(name, data)
    variant(f"gltf_{name.replace('.', '_')}.json", phrase, lambda d, p=path: d["assets"][0].update(mesh=p), name)
variant("mesh_fbx.json", "not a mesh Scree reads", lambda d: d["assets"][0].update(mesh=write("rock.fbx", "Kaydara FBX Binary")), "rock.fbx")

# A 100 MB single line (generated, never committed).
with open(os.path.join(out, "long_line.obj"), "wb") as f:
    f.write(b"v 0 0 0 " + b"1" * (100 * 1024 * 1024) + b"\n")
variant("obj_long_line.json", "line longer than 65536 bytes", lambda d: d["assets"][0].update(mesh=os.path.join(out, "long_line.obj")), "long_line.obj")

# Deposit presets: names the scene gives, variation, and broken preset files in a user folder.
variant("preset_unknown.json", "$.layers[1].deposit.preset: unknown preset \"mos\"", lambda d: d["layers"][1].setdefault("deposit", {}).update(preset="mos"))
variant("preset_instance_unknown.json", "$.instances[1].deposit.preset: unknown preset", lambda d: d["instances"][1]["deposit"].update(preset="tar"))
variant("preset_bad_name.json", "$.deposit.preset: \"Snow!\" is not a preset name", lambda d: d["deposit"].update(preset="Snow!"))
variant("preset_type.json", "$.deposit.preset: expected a string, got an integer", lambda d: d["deposit"].update(preset=3))
variant("variation_range.json", "$.layers[0].variation.coverage: value 5 is outside the allowed range [0, 1]", lambda d: d["layers"][0]["variation"].update(coverage=5))
variant("variation_unknown.json", "$.layers[0].variation.hue_shift: unknown field", lambda d: d["layers"][0]["variation"].update(hue_shift=2))
variant("crevice_range.json", "$.deposit.crevice: value 99 is outside the allowed range [-4, 4]", lambda d: d["deposit"].update(crevice=99))
# The timeline (format 5): tracks and keys.
def track(target, keys, **extra):
    t = {"target": target, "keys": keys}
    t.update(extra)
    return t
def timeline(*tracks, **settings):
    def edit(d):
        d["timeline"] = dict({"duration": 8, "fps": 24}, **settings)
        d["timeline"]["tracks"] = list(tracks)
    return edit
variant("timeline_keys_out_of_order.json", "$.timeline.tracks[0].keys[1].t: keys out of order: 1 comes after 3",
        timeline(track("sun/intensity", [{"t": 3, "value": 1}, {"t": 1, "value": 2}])))
variant("timeline_duplicate_time.json", "$.timeline.tracks[0].keys[1].t: duplicate time 2",
        timeline(track("sun/intensity", [{"t": 2, "value": 1}, {"t": 2, "value": 2}])))
def timeline_text(number):
    d = json.loads(json.dumps(good))
    timeline(track("sun/intensity", [{"t": 12345.678, "value": 1}]))(d)
    return json.dumps(d, indent=1).replace("12345.678", number)
case("timeline_nan.json", timeline_text("NaN"), "invalid JSON")
case("timeline_overflow.json", timeline_text("1e999"), "number overflow")
variant("timeline_unknown_address.json", "$.timeline.tracks[0].target: layers/42/deposit/coverage: no layer with id 42",
        timeline(track("layers/42/deposit/coverage", [{"t": 0, "value": 0}])))
variant("timeline_unknown_property.json", "$.timeline.tracks[0].target: sun/brightness:",
        timeline(track("sun/brightness", [{"t": 0, "value": 0}])))
variant("timeline_bad_address.json", "$.timeline.tracks[0].target: layers/x/deposit/coverage:",
        timeline(track("layers/x/deposit/coverage", [{"t": 0, "value": 0}])))
variant("timeline_value_range.json", "$.timeline.tracks[0].keys[1].value: value 2 is outside the allowed range [0, 1]",
        timeline(track("layers/1/deposit/coverage", [{"t": 0, "value": 0}, {"t": 1, "value": 2}])))
variant("timeline_value_type.json", "$.timeline.tracks[0].keys[0].value: expected an array of 3 numbers, got an integer",
        timeline(track("sun/direction", [{"t": 0, "value": 1}])))
variant("timeline_not_animatable.json", "$.timeline.tracks[0].target: layers/1/seed: \"seed\" cannot be animated",
        timeline(track("layers/1/seed", [{"t": 0, "value": 3}])))
variant("timeline_no_keys.json", "$.timeline.tracks[0].keys: a track needs at least one key", timeline(track("sun/intensity", [])))
variant("timeline_unknown_preset.json", "$.timeline.tracks[0].keys[1].value: unknown preset \"slush\"",
        timeline(track("layers/2/deposit/preset", [{"t": 0, "value": "snow"}, {"t": 2, "value": "slush"}])))
variant("timeline_spread_sun.json", "$.timeline.tracks[0].spread: only a layer's deposit properties spread over its instances",
        timeline(track("sun/intensity", [{"t": 0, "value": 1}], spread={"field": "random", "duration": 2})))
variant("timeline_spread_field.json", "$.timeline.tracks[0].spread.field: expected one of",
        timeline(track("layers/1/deposit/coverage", [{"t": 0, "value": 0}], spread={"field": "wind", "duration": 2})))
variant("timeline_spread_image.json", "file not found",
        timeline(track("layers/1/deposit/coverage", [{"t": 0, "value": 0}], spread={"field": "image", "duration": 2, "image": os.path.join(out, "no_spread.png")})),
        "no_spread.png")
variant("timeline_interp.json", "$.timeline.tracks[0].keys[0].interp: expected \"constant\", \"linear\" or \"bezier\", got \"smooth\"",
        timeline(track("sun/intensity", [{"t": 0, "value": 1, "interp": "smooth"}])))
variant("timeline_stepped.json", "$.timeline.tracks[0].keys[0].interp: render/tonemap is stepped: only \"constant\"",
        timeline(track("render/tonemap", [{"t": 0, "value": "none", "interp": "linear"}])))
variant("timeline_second_track.json", "$.timeline.tracks[1].target: a second track for sun/intensity",
        timeline(track("sun/intensity", [{"t": 0, "value": 1}]), track("sun/intensity", [{"t": 0, "value": 2}])))
variant("timeline_loop.json", "$.timeline.loop: ends after the duration", timeline(loop=[2, 20]))
variant("timeline_fps.json", "$.timeline.fps: value 0 is outside the allowed range", timeline(fps=0))
variant("timeline_unknown_field.json", "$.timeline.tracks[0].ease: unknown field",
        timeline(track("sun/intensity", [{"t": 0, "value": 1}], ease="in")))
variant("timeline_slope_stepped.json", "$.timeline.tracks[0].keys[0].in: a stepped property has no tangents",
        timeline(track("layers/1/deposit/preset", [{"t": 0, "value": "snow", "in": 1}])))
variant("timeline_type.json", "$.timeline: expected an object, got an array", lambda d: d.update(timeline=[]))

snow = json.load(open(os.path.join(content, "presets", "snow.json")))
for k in snow["textures"]: snow["textures"][k] = os.path.normpath(os.path.join(content, "presets", snow["textures"][k]))
def user_preset(name, expect, edit, text=None):
    folder = os.path.join(out, "user_" + name)
    os.makedirs(os.path.join(folder, "presets"), exist_ok=True)
    p = json.loads(json.dumps(snow))
    p["name"] = name
    edit(p)
    with open(os.path.join(folder, "presets", name + ".json"), "w") as f:
        f.write(text if text is not None else json.dumps(p, indent=1))
    with open(os.path.join(folder, "scene.json"), "w") as f:
        f.write(good_text)
    manifest.append({"scene": os.path.join("user_" + name, "scene.json"), "culprit": name + ".json", "expect": expect})
user_preset("p_json", "invalid JSON", lambda p: None, text='{"format": "scree-preset", "version": 1, "name": ')
user_preset("p_field", "$.params.shine: unknown field", lambda p: p["params"].update(shine=1))
user_preset("p_range", "$.params.coverage: value 3 is outside the allowed range [0, 1]", lambda p: p["params"].update(coverage=3))
user_preset("p_name", "does not match the file name", lambda p: p.update(name="other"))
user_preset("p_texture", "no such file", lambda p: p["textures"].update(normal="missing_normal.png"))
user_preset("p_format", "$.format: expected \"scree-preset\", got \"scree-scene\"", lambda p: p.update(format="scree-scene"))
user_preset("p_version", "newer than this program", lambda p: p.update(version=9))
user_preset("p_mapping", "$.mapping: expected \"uv\" or \"triplanar\", got \"cubic\"", lambda p: p.update(mapping="cubic"))
user_preset("p_direction", "zero vector", lambda p: p["params"].update(direction=[0, 0, 0]))
user_preset("p_no_textures", "$.textures: required field is missing", lambda p: p.pop("textures"))
user_preset("p_image", "cannot read image (Not a PNG file)", lambda p: p["textures"].update(diffuse=os.path.join(out, "garbage.png")))

json.dump(manifest, open(os.path.join(out, "manifest.json"), "w"), indent=1)
print(f"{len(manifest)} corpus scenes in {out}")
