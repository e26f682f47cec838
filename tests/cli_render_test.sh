#!/usr/bin/env bash
# scree-render's command-line contract (DESIGN.md §5): exit codes 0/2, one-line errors naming the
# file, output written.
set -u
render=$1 scene=$2 out=$3
mkdir -p "$out"
fails=0
check() {  # name expected_rc expected_stderr_substring -- command...
    local name=$1 want=$2 text=$3; shift 4
    local err rc
    err=$("$@" 2>&1 >/dev/null); rc=$?
    local lines; lines=$(printf '%s' "$err" | grep -c '' || true)
    if [[ $rc -ne $want ]]; then echo "FAIL $name: exit $rc, wanted $want ($err)"; fails=$((fails+1)); return; fi
    if [[ -n $text ]]; then
        if [[ $err != *"$text"* ]]; then echo "FAIL $name: stderr '$err' lacks '$text'"; fails=$((fails+1)); return; fi
        if [[ $lines -ne 1 ]]; then echo "FAIL $name: $lines lines on stderr"; fails=$((fails+1)); return; fi
    fi
    echo "ok   $name"
}
printf '{"format": "scree-scene", "version": 1, ' > "$out/truncated.json"
printf '{"format": "scree-scene", "version": 1, "asset": 5}' > "$out/wrongtype.json"

check help 0 "" -- "$render" --help
check missing_scene 2 "error: $out/none.json: file not found" -- "$render" "$out/none.json" -o "$out/x.png"
check malformed 2 "error: $out/truncated.json: invalid JSON" -- "$render" "$out/truncated.json" -o "$out/x.png"
check wrong_type 2 "error: $out/wrongtype.json: \$.asset: expected an object" -- "$render" "$out/wrongtype.json" -o "$out/x.png"
check no_output 2 "" -- "$render" "$scene"
check bad_extension 2 "error: $out/x.jpg: output must end in .png or .exr" -- "$render" "$scene" -o "$out/x.jpg"
check bad_size 2 "error: --size 0x5" -- "$render" "$scene" -o "$out/x.png" --size 0x5
check bad_camera 2 "no camera named \"nope\"" -- "$render" "$scene" -o "$out/x.png" --camera nope
check unknown_flag 2 "" -- "$render" "$scene" -o "$out/x.png" --frobnicate
rm -f "$out/ok.png" "$out/ok.exr"
check render_png 0 "" -- "$render" "$scene" -o "$out/ok.png" --size 64x48 --camera close
check render_exr 0 "" -- "$render" "$scene" -o "$out/ok.exr" --size 64x48
for f in ok.png ok.exr; do
    if [[ ! -s "$out/$f" ]]; then echo "FAIL $f not written"; fails=$((fails+1)); fi
done
if command -v oiiotool >/dev/null; then
    info=$(oiiotool --info "$out/ok.png" 2>&1)
    grep -qE "64 x +48, 3 channel, uint8 png" <<<"$info" || { echo "FAIL png: $info"; fails=$((fails+1)); }
    info=$(oiiotool --info -v "$out/ok.exr" 2>&1)
    [[ $info == *half* ]] || { echo "FAIL exr is not half float: $info"; fails=$((fails+1)); }
fi
# Presets: each renders, and each looks different; an unknown one is refused.
check bad_preset 2 "error: --preset slush: unknown preset (known: dust, moss, sand, snow)" -- "$render" "$scene" -o "$out/x.png" --preset slush
sums=""
for p in snow moss sand dust; do
    check "preset_$p" 0 "" -- "$render" "$scene" -o "$out/preset_$p.png" --size 64x48 --camera close --preset "$p"
    sums="$sums $(md5sum < "$out/preset_$p.png" | cut -c1-32)"
done
[[ $(tr ' ' '\n' <<<"$sums" | sed '/^$/d' | sort -u | wc -l) -eq 4 ]] && echo "ok   presets differ" || { echo "FAIL presets render alike"; fails=$((fails+1)); }
check separate_textures 0 "" -- "$render" "$scene" -o "$out/sep.png" --size 64x48 --textures separate --mapping triplanar --no-shelter
# A version 2 scene (deposit_textures, no presets) still loads and renders: its maps become the
# "scene" preset.
python3 - "$scene" "$out/v2.json" <<'PY'
import json, os, sys
src, dest = sys.argv[1:]
d = json.load(open(src)); base = os.path.dirname(os.path.abspath(src))
fix = lambda p: os.path.normpath(os.path.join(base, p))
d["version"] = 2
d["asset"]["mesh"] = fix(d["asset"]["mesh"])
for g in (d["asset"]["textures"], d["terrain"]["textures"]):
    for k in g: g[k] = fix(g[k])
for l in d["layers"]:
    if "density_mask" in l: l["density_mask"] = fix(l["density_mask"])
    l.pop("variation", None)
d["deposit"] = {"coverage": 0.5}
d["deposit_textures"] = {k: fix("../textures/snow_%s.png" % k) for k in ("diffuse", "normal", "specular")}
d["terrain"]["erosion"]["droplets"] = 1000
json.dump(d, open(dest, "w"))
PY
check legacy_v2 0 "" -- "$render" "$out/v2.json" -o "$out/v2.png" --size 64x48
[[ $fails -eq 0 ]]
