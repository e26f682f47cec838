#!/usr/bin/env bash
# scree-asset and scree-bake as a user runs them: info on the bundled rock and on a mesh with
# problems (text and JSON), smooth to glTF and OBJ and read back, pack; a bake of the rock and of
# the smoothed glTF (no maps of its own), the cache (second run does nothing, a damaged map is
# baked again), Ctrl+C leaving no map behind; bad input is one line with exit 2.
set -u
asset=$1 bake=$2 python=$3 content=$4 out=$5
source "$(dirname "$0")/cli_lib.sh"
rm -rf "$out"; mkdir -p "$out"
rock=$content/meshes/rock.obj

# [info]
txt=$("$asset" info "$rock"); rc=$?
[[ $rc -eq 0 && $txt == *"384 quads"* && $txt == *"uvs        yes"* && $txt == *"subdivides yes"* ]] && ok "info rock" || bad "info rock: $rc $txt"
"$asset" info --json "$rock" >"$out/rock.json" && "$python" - "$out/rock.json" <<'PY' && ok "info --json" || bad "info --json"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["vertices"] == 386 and j["quads"] == 384 and j["open_edges"] == 0 and j["faces_with_uvs"] == 384, j
assert j["quads_at_level_3"] == 384 * 64, j
PY
printf 'mtllib x.mtl\no Ell\nv 0 0 0\nv 3 0 0\nv 3 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\nv 9 9 9\nvt 0 0\nf 1 2 3 4 5 6\n' >"$out/ell.obj"
txt=$("$asset" info "$out/ell.obj"); rc=$?
[[ $rc -eq 0 && $txt == *"6 open edges"* && $txt == *"1 concave polygons"* && $txt == *"import     1 concave or large polygons triangulated"* && $txt == *"materials ignored"* && $txt == *"objects    Ell"* ]] \
    && ok "info problems" || bad "info problems: $txt"
run "info missing" 2 "error: $out/none.obj: file not found" -- "$asset" info "$out/none.obj"
printf 'v 0 0 0\nv 1 0 0\nf 1 2 3\n' >"$out/broken.obj"
run "info broken" 2 "error: $out/broken.obj:3: vertex index '3' is out of range (2 vertices so far)" -- "$asset" info "$out/broken.obj"
run "info fbx" 2 "error: $out/rock.fbx: not a mesh Scree reads (.obj, .gltf or .glb)" -- "$asset" info "$out/rock.fbx"
run "no subcommand" 2 "error: A subcommand is required (see --help)" -- "$asset"

# [smooth]
txt=$("$asset" smooth "$rock" --level 2 -o "$out/rock2.glb"); rc=$?
[[ $rc -eq 0 && -s $out/rock2.glb ]] && ok "smooth glb" || bad "smooth glb: $rc $txt"
tris=$(echo "$txt" | grep -oE '[0-9]+ triangles' | grep -oE '[0-9]+')
back=$("$asset" info --json "$out/rock2.glb" | "$python" -c 'import json,sys; j=json.load(sys.stdin); print(j["triangles"], j["open_edges"], j["faces_with_uvs"]==j["faces"])')
[[ $back == "$tris 0 True" ]] && ok "glb reads back ($tris triangles, closed, UVs)" || bad "glb reads back: '$back' vs $tris"
if command -v assimp >/dev/null; then
    assimp info "$out/rock2.glb" >"$out/assimp.txt" 2>&1 && grep -q "Faces: *$tris" "$out/assimp.txt" && ok "assimp reads the glb" || bad "assimp: $(tail -3 "$out/assimp.txt")"
fi
"$asset" smooth "$rock" --level 1 -o "$out/rock1.obj" >/dev/null && [[ $("$asset" info --json "$out/rock1.obj" | "$python" -c 'import json,sys; print(json.load(sys.stdin)["triangles"])') == 3072 ]] \
    && ok "smooth obj reads back" || bad "smooth obj"
run "smooth bad ext" 2 "error: $out/x.fbx: write .obj, .gltf or .glb" -- "$asset" smooth "$rock" -o "$out/x.fbx"

# [pack]
t=$content/textures
"$asset" pack --diffuse "$t/rock_diffuse.png" --specular "$t/rock_specular.png" --normal "$t/rock_normal.png" --cavity "$t/rock_cavity.png" \
    --detail-diffuse "$t/detail_diffuse.png" --detail-normal "$t/detail_normal.png" -o "$out/pack" --name rock >/dev/null \
    && [[ -s $out/pack/rock_diffuse_specular.png && -s $out/pack/rock_normal_cavity.png && -s $out/pack/rock_detail_packed.png ]] && ok "pack" || bad "pack"
run "pack missing map" 2 "error: --cavity is needed" -- "$asset" pack --diffuse "$t/rock_diffuse.png" --specular "$t/rock_specular.png" --normal "$t/rock_normal.png" -o "$out/pack"

# [bake]
small=(--size 64 --voxels 64 --rays 8 --cavity-samples 16 --level 1 --high-level 2 -q)
txt=$("$bake" "$rock" -o "$out/bake" "${small[@]}"); rc=$?
[[ $rc -eq 0 && -s $out/bake/rock_cavity.png && -s $out/bake/rock_ao.png && -s $out/bake/rock_curvature.png && -s $out/bake/rock_normal.png && -s $out/bake/rock_high.vdb ]] \
    && ok "bake rock" || bad "bake rock: $rc $txt"
txt=$("$bake" "$rock" -o "$out/bake" "${small[@]}"); rc=$?
[[ $rc -eq 0 && $txt == *"up to date"* ]] && ok "bake cached" || bad "bake cached: $txt"
printf 'not a png' >"$out/bake/rock_ao.png"
txt=$("$bake" "$rock" -o "$out/bake" "${small[@]}"); rc=$?
[[ $rc -eq 0 && $txt == *"(reused .vdb)"* && $txt != *"up to date"* ]] && ok "bake: a damaged map is baked again" || bad "bake damaged: $txt"
txt=$("$bake" "$out/rock2.glb" -o "$out/bake" --maps cavity,normal "${small[@]}"); rc=$?
[[ $rc -eq 0 && -s $out/bake/rock2_cavity.png && ! -e $out/bake/rock2_ao.png ]] && ok "bake a glTF, two maps" || bad "bake glb: $rc $txt"
run "bake bad map" 2 "error: --maps: unknown map 'gloss' (cavity, ao, curvature, normal)" -- "$bake" "$rock" -o "$out/bake" --maps cavity,gloss
run "bake missing" 2 "error: $out/none.obj: file not found" -- "$bake" "$out/none.obj" -o "$out/bake"
# Ctrl+C: a slow bake interrupted writes no map.
"$bake" "$rock" -o "$out/cancel" --size 1024 --voxels 256 --rays 256 -q >/dev/null 2>"$out/cancel.err" &
pid=$!
sleep 2; kill -INT $pid; wait $pid; rc=$?
[[ $rc -eq 130 && -z $(ls "$out/cancel" 2>/dev/null | grep -E '\.png$') ]] && ok "Ctrl+C writes nothing" || bad "Ctrl+C: exit $rc, $(ls "$out/cancel" 2>/dev/null) $(cat "$out/cancel.err")"

echo "$fails failed"
exit $((fails > 0))
