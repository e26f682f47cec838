#!/usr/bin/env bash
# scree-terrain: export the default terrain as a 16-bit PNG, import it into a scene through the
# printed "heightmap" block, render that scene; errors are one line with exit 2.
set -u
terrain=$1 render=$2 python=$3 scene=$4 out=$5
mkdir -p "$out"
fails=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fails=$((fails+1)); }

if "$terrain" "$scene" -o "$out/height.png" > "$out/block.json"; then ok "export exit 0"; else bad "export failed"; fi
[[ -s "$out/height.png" ]] && ok "heightmap written" || bad "no heightmap"
"$python" - "$scene" "$out/block.json" "$out/imported.json" <<'PY' && ok "import scene written" || bad "import scene"
import json, os, sys
scene, block, dest = sys.argv[1:]
d = json.load(open(scene)); b = json.load(open(block))
base = os.path.dirname(os.path.abspath(scene))
fix = lambda p: os.path.normpath(os.path.join(base, p))
d["asset"]["mesh"] = fix(d["asset"]["mesh"])
for group in (d["asset"]["textures"], d["terrain"]["textures"]):
    for k in group: group[k] = fix(group[k])
for l in d.get("layers", []):
    if "density_mask" in l: l["density_mask"] = fix(l["density_mask"])
t = d["terrain"]
for k in ("size", "resolution", "erosion"): t.pop(k, None)   # the heightmap is already eroded
t["heightmap"] = b["heightmap"]
json.dump(d, open(dest, "w"), indent=1)
PY
if "$render" "$out/imported.json" -o "$out/imported.png" --size 160x90 >/dev/null; then ok "imported scene renders"; else bad "imported scene does not render"; fi

err=$("$terrain" "$scene" -o "$out/h.jpg" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"output must end in .png, .tif or .exr"* ]] && ok "bad extension" || bad "bad extension: $rc $err"
err=$("$terrain" "$out/none.json" -o "$out/h.png" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $err == *"none.json: file not found"* && $(printf '%s' "$err" | grep -c '') -eq 1 ]] && ok "missing scene" || bad "missing scene: $rc $err"
[[ $fails -eq 0 ]]
