#!/usr/bin/env bash
# scree-terrain: export the default terrain as a 16-bit PNG and a float EXR, import each into a
# scene through the printed "heightmap" block, and check the heights came back: the re-imported
# terrain exported again gives the same heightmap (EXR: exactly; PNG: to the 16-bit step). The
# imported scene renders; errors are one line with exit 2.
set -u
terrain=$1 render=$2 python=$3 scene=$4 out=$5 check=$6
mkdir -p "$out"
fails=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fails=$((fails+1)); }

import_scene() {  # block.json dest.json
"$python" - "$scene" "$1" "$2" "$(dirname "$0")/../tools" <<'PY'
import json, sys
scene, block, dest, tools = sys.argv[1:]
sys.path.insert(0, tools)
from level_paths import load_absolute
d = load_absolute(scene); b = json.load(open(block))
t = d["terrain"]
for k in ("size", "resolution", "erosion"): t.pop(k, None)   # the heightmap is already eroded
t["heightmap"] = b["heightmap"]
json.dump(d, open(dest, "w"), indent=1)
PY
}
field() {  # block.json key -> value
"$python" -c "import json,sys; print(json.load(open(sys.argv[1]))['heightmap'][sys.argv[2]])" "$1" "$2"
}

for ext in png exr; do
    if "$terrain" "$scene" -o "$out/height.$ext" > "$out/block_$ext.json"; then ok "$ext export exit 0"; else bad "$ext export failed"; fi
    [[ -s "$out/height.$ext" ]] && ok "$ext heightmap written" || bad "no $ext heightmap"
    import_scene "$out/block_$ext.json" "$out/imported_$ext.json" && ok "$ext import scene written" || bad "$ext import scene"
    # Export the imported terrain again: the same posts, so the same range and the same pixels.
    if "$terrain" "$out/imported_$ext.json" -o "$out/again.$ext" > "$out/again_$ext.json"; then ok "$ext re-export"; else bad "$ext re-export failed"; fi
    for k in metres_per_pixel min_height max_height; do
        a=$(field "$out/block_$ext.json" $k) b=$(field "$out/again_$ext.json" $k)
        "$python" -c "import sys; a,b=map(float,sys.argv[1:]); sys.exit(0 if abs(a-b) <= 1e-4*max(1,abs(a)) else 1)" "$a" "$b" \
            && ok "$ext $k survives the round trip ($a)" || bad "$ext $k: $a exported, $b after re-import"
    done
    # PNG: one 16-bit step; EXR: float rounding of (h - min) / (max - min) and back.
    tol=0.000001; [[ $ext == png ]] && tol=0.0000153
    msg=$("$check" same "$out/height.$ext" "$out/again.$ext" $tol 2>&1) && ok "$ext heights come back" || bad "$ext heights: $msg"
done
# The heights are really there: the map spans its range (not flat).
msg=$("$check" plausible "$out/height.png" 2>&1) && ok "heightmap has relief" || bad "heightmap: $msg"
if "$render" "$out/imported_png.json" -o "$out/imported.png" --size 160x90 >/dev/null; then ok "imported scene renders"; else bad "imported scene does not render"; fi
msg=$("$check" plausible "$out/imported.png" 2>&1) && ok "imported render is plausible" || bad "imported render: $msg"

err=$("$terrain" "$scene" -o "$out/h.jpg" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == "error: $out/h.jpg: output must end in .png, .tif or .exr" ]] && ok "bad extension" || bad "bad extension: $rc $err"
err=$("$terrain" "$out/none.json" -o "$out/h.png" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == "error: $out/none.json: file not found" ]] && ok "missing scene" || bad "missing scene: $rc $err"
err=$("$terrain" "$scene" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == "error: --output is required (see --help)" ]] && ok "missing output" || bad "missing output: $rc $err"
err=$("$terrain" "$scene" -o "$out/h.png" --bits 12 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"--bits"* && $(printf '%s\n' "$err" | wc -l) -eq 1 ]] && ok "bad bits" || bad "bad bits: $rc $err"
[[ $fails -eq 0 ]]
