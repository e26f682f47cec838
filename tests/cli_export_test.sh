#!/usr/bin/env bash
# scree-export as a user runs it, checked by clients nobody here wrote: the default level to .glb
# and .gltf, each passing the Khronos glTF Validator with no error and no warning, opened by
# assimp, and by our own EXT_mesh_gpu_instancing check; the instance table in CSV and JSON; the
# level at another time; Ctrl+C leaving no file; bad input as one line with exit 2.
set -u
export_=$1 level=$2 node=$3 web=$4 python=$5 out=$6
source "$(dirname "$0")/cli_lib.sh"
rm -rf "$out"; mkdir -p "$out"

# [glb, gltf]
# (The level loads once per run, and the tests run under the sanitizers too: few runs, each
# writing several things.)
txt=$("$export_" "$level" -o "$out/level.glb" --instances json -q); rc=$?
[[ $rc -eq 0 && -s $out/level.glb && -s $out/level.instances.json && $txt == *"instances in"*"bytes per instance"* ]] \
    && ok "export glb and a json table: ${txt##*$'\n'}" || bad "export glb: $rc $txt"
# The .gltf, the page beside it (a .glb) and the csv table.
txt=$("$export_" "$level" -o "$out/level.gltf" --web "$out/site" --instances csv -q); rc=$?
[[ $rc -eq 0 && $(head -c 1 "$out/level.gltf") == "{" && $(head -c 4 "$out/site/level.glb") == "glTF" && -s $out/level.instances.csv ]] \
    && ok "export gltf, the page and a table in one run" || bad "export gltf + --web + --instances: $rc $txt"
for f in level.glb level.gltf; do
    v=$("$node" "$web/validate.mjs" "$out/$f" --json "$out/$f.report.json" 2>&1); rc=$?
    [[ $rc -eq 0 && $v == *": 0 errors, 0 warnings"* ]] && ok "validator $f: ${v#*: }" || bad "validator $f: $rc $v"
    c=$("$export_" --check "$out/$f" 2>&1); rc=$?
    [[ $rc -eq 0 && $c == *"instanced nodes"*"_COVERAGE"*"_DEPOSIT_DIRECTION"* ]] && ok "our check $f" || bad "our check $f: $rc $c"
done
if command -v assimp >/dev/null; then
    assimp info "$out/level.glb" >"$out/assimp.txt" 2>&1; rc=$?
    meshes=$(grep -oE '^Meshes: +[0-9]+' "$out/assimp.txt" | grep -oE '[0-9]+')
    cams=$(grep -oE '^Cameras: +[0-9]+' "$out/assimp.txt" | grep -oE '[0-9]+')
    # The terrain's 64 chunks and each asset's LOD 0 (the LODs no node draws are not imported).
    [[ $rc -eq 0 && ${meshes:-0} -ge 66 && ${cams:-0} -eq 3 ]] && ok "assimp opens the glb ($meshes meshes, $cams cameras)" || bad "assimp: $rc $(tail -5 "$out/assimp.txt")"
else
    bad "assimp is not installed (tools/setup.sh installs assimp-utils)"
fi

# [a level without terrain: three hand-placed rocks, one scaled unevenly, one with its own deposit]
"$python" - "$level" "$out/placed.json" "$(dirname "$0")/../tools" <<'PY'
import json, sys
src, dest, tools = sys.argv[1:]
sys.path.insert(0, tools)
from level_paths import load_absolute
d = load_absolute(src)
del d["terrain"]; d["layers"] = []; d.pop("timeline", None)
d["instances"] = [
    {"id": 1, "position": [0, 0, 0]},
    {"id": 2, "position": [3, 0, 0], "rotation": [10, 40, 5], "scale": [1.5, 1, 2], "asset": "slab"},
    {"id": 3, "position": [-3, 1, 0], "scale": [0.5, 0.5, 0.5], "deposit": {"coverage": 0.9, "preset": "moss"}},
]
json.dump(d, open(dest, "w"), indent=1)
PY
txt=$("$export_" "$out/placed.json" -o "$out/placed.glb" -q); rc=$?
[[ $rc -eq 0 && $txt == *"3 instances in"*"(0 terrain chunks)"* ]] && ok "a level without terrain: ${txt##*$'\n'}" || bad "no terrain: $rc $txt"
v=$("$node" "$web/validate.mjs" "$out/placed.glb" 2>&1); rc=$?
[[ $rc -eq 0 && $v == *": 0 errors, 0 warnings"* ]] && ok "validator placed.glb" || bad "validator placed.glb: $rc $v"
c=$("$export_" --check "$out/placed.glb" 2>&1) && ok "our check placed.glb" || bad "our check placed.glb: $c"

# [a level with nothing to instance: no terrain, no rocks]
"$python" -c 'import json,sys; d=json.load(open(sys.argv[1])); d["instances"]=[]; json.dump(d, open(sys.argv[2],"w"))' "$out/placed.json" "$out/empty.json"
txt=$("$export_" "$out/empty.json" -o "$out/empty.glb" -q); rc=$?
v=$("$node" "$web/validate.mjs" "$out/empty.glb" 2>&1); vr=$?
c=$("$export_" --check "$out/empty.glb" 2>&1); cr=$?
[[ $rc -eq 0 && $vr -eq 0 && $v == *": 0 errors, 0 warnings"* && $cr -eq 0 && $c == *"0 instanced nodes"* ]] && ok "an empty level: valid, checked" || bad "empty level: $rc $v / $c"

# [the instance table]
rocks=$(( $(wc -l <"$out/level.instances.csv") - 1 ))
[[ $(head -1 "$out/level.instances.csv") == "id,layer,asset,px,py,pz,qx,qy,qz,qw,sx,sy,sz,preset,coverage,dx,dy,dz" && $rocks -gt 1000 ]] \
    && ok "instances csv ($rocks rocks)" || bad "instances csv: $(head -2 "$out/level.instances.csv")"
"$python" - "$out/level.instances.json" "$rocks" <<'PY' && ok "instances json beside the glb" || bad "instances json"
import json, sys
rows = json.load(open(sys.argv[1]))
assert len(rows) == int(sys.argv[2]), len(rows)
r = rows[0]
assert set(r) == {"id", "layer", "asset", "position", "rotation", "scale", "preset", "coverage", "direction"}, r
assert abs(sum(q * q for q in r["rotation"]) - 1) < 1e-6 and 0 <= r["coverage"] <= 1, r
PY

# [--time]: the level's coverage track moves between 0 s and the end.
"$export_" "$level" -o "$out/t0.csv" --time 0 -q >/dev/null && "$export_" "$level" -o "$out/t10.csv" --time 10 -q >/dev/null
"$python" - "$out/t0.csv" "$out/t10.csv" <<'PY' && ok "--time: coverage differs between 0 s and 10 s" || bad "--time"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and any(x["coverage"] != y["coverage"] for x, y in zip(a, b))
assert all(x["px"] == y["px"] for x, y in zip(a, b))  # the layout does not move
PY

# [Ctrl+C]: no file, exit 130 (while the level loads: it takes over a second; the export itself
# takes 0.05 s). A background job of a script starts with SIGINT ignored until the tool installs
# its handler, and a slow start (a sanitizer build on a busy machine) can take longer than a
# fixed sleep: so Ctrl+C is pressed every 0.2 s from 0.4 s on until the tool stops.
"$export_" "$level" -o "$out/cut.glb" --web "$out/cut_site" -q & pid=$!
sleep 0.4
while kill -INT $pid 2>/dev/null; do sleep 0.2; done
wait $pid; rc=$?
[[ $rc -eq 130 && ! -e $out/cut.glb && ! -e $out/cut_site/level.glb ]] && ok "Ctrl+C: exit 130, nothing written" || bad "Ctrl+C: $rc $(ls -A "$out" | grep cut)"
ls -A "$out" "$out"/cut_site 2>/dev/null | grep -q '\.tmp\|partial' && bad "a temporary file was left: $(ls -A "$out")" || ok "no temporary file left"

# [--web with a table only]: the page still gets its glb, into a new folder.
txt=$("$export_" "$level" --web "$out/site2" -o "$out/only.csv" -q); rc=$?
[[ $rc -eq 0 && $(stat -c %s "$out/site2/level.glb") -gt 1000000 && -s $out/only.csv ]] && ok "--web with -o .csv" || bad "--web with -o .csv: $rc $txt"

# [bad input]
run "missing level" 2 "error: $out/none.json: file not found" -- "$export_" "$out/none.json" -o "$out/x.glb"
run "bad extension" 2 "error: $out/x.fbx: write .glb or .gltf (or .csv / .json with --instances)" -- "$export_" "$level" -o "$out/x.fbx"
run "nothing to write" 2 "error: nothing to write: give -o OUT.glb, or --web DIR (see --help)" -- "$export_" "$level"
run "table mismatch" 2 "error: $out/x.csv: --instances json writes a .json file" -- "$export_" "$level" -o "$out/x.csv" --instances json
printf 'not a glb' >"$out/junk.glb"
run "check junk" 2 "error: $out/junk.glb: not a glTF (neither a GLB nor JSON)" -- "$export_" --check "$out/junk.glb"
printf '{"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]}' >"$out/plain.gltf"
run "check no instancing" 2 "error: $out/plain.gltf: no node uses EXT_mesh_gpu_instancing (and it is not a Scree level export)" -- "$export_" --check "$out/plain.gltf"
run "cell size" 2 "error: --cell-size: at least 0.5 m (or 0: a sixteenth of the terrain)" -- "$export_" "$level" -o "$out/x.glb" --cell-size 0.001
run "unwritable" 1 "error: /proc/level.glb: cannot create a file in its folder (No such file or directory)" -- "$export_" "$out/placed.json" -o /proc/level.glb -q

[[ $fails -eq 0 ]] && echo "cli_export: all passed" || { echo "cli_export: $fails failed"; exit 1; }
