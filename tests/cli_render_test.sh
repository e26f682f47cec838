#!/usr/bin/env bash
# scree-render's command-line contract (docs/ARCHITECTURE.md, "Command-line contracts"): exit codes 0/2, every error one line naming
# the file and what is wrong; and the pictures it writes are looked at: the PNG against a golden,
# the EXR against the PNG (the same pixels before the tone curve), presets and legacy scenes by
# their colours.
set -u
render=$1 scene=$2 out=$3 check=$4
mkdir -p "$out"
source "$(dirname "$0")/cli_lib.sh"
look() {  # name -- scree_image_check arguments...
    local name=$1; shift 2
    local msg
    if msg=$("$check" "$@" 2>&1); then echo "ok   $name"; else bad "$name: $msg"; fi
}
command -v oiiotool >/dev/null || bad "oiiotool is not installed (tools/setup.sh installs openimageio-tools)"

printf '{"format": "scree-scene", "version": 1, ' > "$out/truncated.json"
printf '{"format": "scree-scene", "version": 1, "asset": 5}' > "$out/wrongtype.json"

run help 0 "" -- "$render" --help
[[ $("$render" --help) == *"--output"* ]] && echo "ok   help text" || bad "help does not list --output"
run missing_scene 2 "error: $out/none.json: file not found" -- "$render" "$out/none.json" -o "$out/x.png"
run malformed 2 "error: $out/truncated.json: invalid JSON: parse error at line 1, column 41: syntax error while parsing object key - unexpected end of input; expected string literal" -- "$render" "$out/truncated.json" -o "$out/x.png"
run wrong_type 2 "error: $out/wrongtype.json: \$.asset: expected an object, got an integer" -- "$render" "$out/wrongtype.json" -o "$out/x.png"
run no_output 2 "error: --output is required (see --help)" -- "$render" "$scene"
run bad_extension 2 "error: $out/x.jpg: output must end in .png or .exr" -- "$render" "$scene" -o "$out/x.jpg"
run bad_size 2 "error: --size 0x5: expected WxH with each side in [1, 8192]" -- "$render" "$scene" -o "$out/x.png" --size 0x5
run bad_size_text 2 "error: --size big: expected WxH with each side in [1, 8192]" -- "$render" "$scene" -o "$out/x.png" --size big
run bad_camera 2 "error: $scene: no camera named \"nope\"" -- "$render" "$scene" -o "$out/x.png" --camera nope
run unknown_flag 2 "error: The following argument was not expected: --frobnicate (see --help)" -- "$render" "$scene" -o "$out/x.png" --frobnicate
run bad_samples 2 "error: --samples: Value 99 not in range 1 to 16 (see --help)" -- "$render" "$scene" -o "$out/x.png" --samples 99
run bad_view 2 "error: --view: frobnicate not in {shaded,masks,normals,geometric-normals,triplanar} (see --help)" -- "$render" "$scene" -o "$out/x.png" --view frobnicate
run bad_preset 2 "error: --preset slush: unknown preset (known: dust, moss, sand, snow)" -- "$render" "$scene" -o "$out/x.png" --preset slush
run bad_preset_name 2 "error: --preset Snow!: not a preset name (1-64 of a-z, 0-9, _ and -)" -- "$render" "$scene" -o "$out/x.png" --preset 'Snow!'

# The pictures.
rm -f "$out/ok.png" "$out/ok.exr" "$out/main.png"
run render_png 0 "" -- "$render" "$scene" -o "$out/ok.png" --size 64x48 --camera close
look "close view matches its golden" -- golden "$out/ok.png" cli_close_64x48
run render_exr 0 "" -- "$render" "$scene" -o "$out/ok.exr" --size 64x48
run render_main_png 0 "" -- "$render" "$scene" -o "$out/main.png" --size 64x48
look "exr is a plausible picture" -- plausible "$out/ok.exr"
look "png is the exr through the tone curve" -- encodes "$out/ok.exr" "$out/main.png"
if command -v oiiotool >/dev/null; then
    info=$(oiiotool --info "$out/ok.png" 2>&1)
    grep -qE "64 x +48, 3 channel, uint8 png" <<<"$info" && echo "ok   png is 8-bit RGB" || bad "png: $info"
    info=$(oiiotool --info -v "$out/ok.exr" 2>&1)
    [[ $info == *half* ]] && echo "ok   exr is half float" || bad "exr is not half float: $info"
fi
# Written atomically, the previous version kept.
run render_again 0 "" -- "$render" "$scene" -o "$out/ok.png" --size 64x48 --camera close
[[ -s "$out/ok.png.bak" ]] && echo "ok   previous render kept as .bak" || bad "no .bak after the second render"
ls "$out"/.ok.tmp* >/dev/null 2>&1 && bad "temporary files left behind" || echo "ok   no temporary files"

# Presets: each renders a plausible, different picture; snow is the whitest, sand the warmest.
sums=""
for p in snow moss sand dust; do
    run "preset_$p" 0 "" -- "$render" "$scene" -o "$out/preset_$p.png" --size 64x48 --camera close --preset "$p"
    look "preset $p is plausible" -- plausible "$out/preset_$p.png"
    sums="$sums $(md5sum < "$out/preset_$p.png" | cut -c1-32)"
done
[[ $(tr ' ' '\n' <<<"$sums" | sed '/^$/d' | sort -u | wc -l) -eq 4 ]] && echo "ok   presets differ" || bad "presets render alike"
look "sand is warmer than snow" -- warmer "$out/preset_sand.png" "$out/preset_snow.png"
look "moss is warmer than snow (green-brown against blue-white)" -- warmer "$out/preset_moss.png" "$out/preset_snow.png"
run separate_textures 0 "" -- "$render" "$scene" -o "$out/sep.png" --size 64x48 --camera close --textures separate --mapping triplanar --no-shelter
look "separate textures are plausible" -- plausible "$out/sep.png"

# A version 2 scene (deposit_textures, no presets) still loads and renders, and its maps are the
# deposit: the "scene" preset. Sand's maps make it warmer than snow's.
legacy() {  # dest deposit_maps_prefix
python3 - "$scene" "$1" "$2" <<'PY'
import json, os, sys
src, dest, prefix = sys.argv[1:]
d = json.load(open(src)); base = os.path.dirname(os.path.abspath(src))
fix = lambda p: os.path.normpath(os.path.join(base, p))
d["version"] = 2
# A version 2 scene has one asset: the first, which every layer draws.
d["asset"] = d.pop("assets")[0]
d["asset"]["mesh"] = fix(d["asset"]["mesh"])
for g in (d["asset"]["textures"], d["terrain"]["textures"]):
    for k in g: g[k] = fix(g[k])
for l in d["layers"]:
    l["asset"] = d["asset"]["name"]
    if "density_mask" in l: l["density_mask"] = fix(l["density_mask"])
    l.pop("variation", None)
d["deposit"] = {"coverage": 0.5}
d["deposit_textures"] = {k: fix("../textures/%s_%s.png" % (prefix, k)) for k in ("diffuse", "normal", "specular")}
d["terrain"]["erosion"]["droplets"] = 1000
json.dump(d, open(dest, "w"))
PY
}
legacy "$out/v2_snow.json" snow
legacy "$out/v2_sand.json" sand
run legacy_v2 0 "" -- "$render" "$out/v2_snow.json" -o "$out/v2_snow.png" --size 64x48 --camera close
run legacy_v2_sand 0 "" -- "$render" "$out/v2_sand.json" -o "$out/v2_sand.png" --size 64x48 --camera close
look "legacy scene is plausible" -- plausible "$out/v2_snow.png"
look "legacy scene uses its own deposit maps" -- warmer "$out/v2_sand.png" "$out/v2_snow.png"
[[ $fails -eq 0 ]]
