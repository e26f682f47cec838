#!/usr/bin/env bash
# The exported web page in headless Chromium: scree-export --web of the default level, served by
# python3 -m http.server, opened by tests/web/page_test.mjs (no console error, no page error, no
# failed request); its masks view at the main camera agrees with scree-render --view masks of the
# same level, camera and size on at least 97 % of pixels (meshes only: the page has no impostors).
set -u
export_=$1 render=$2 level=$3 out=$4
rm -rf "$out"; mkdir -p "$out"
"$export_" "$level" --web "$out/site" -q >/dev/null || { echo "FAIL scree-export --web"; exit 1; }
for f in index.html scree-viewer.js deposit_law.glsl level.glb three/three.module.js three/addons/loaders/GLTFLoader.js; do
    [[ -s $out/site/$f ]] || { echo "FAIL the page lacks $f"; exit 1; }
done
cmp -s "$out/site/deposit_law.glsl" "$(dirname "$0")/../shaders/deposit_law.glsl" || { echo "FAIL the page's law is not the renderer's"; exit 1; }
"$render" "$level" -o "$out/scree_masks.png" --size 320x180 --camera main --view masks --no-impostors >/dev/null || { echo "FAIL scree-render"; exit 1; }
node "$(dirname "$0")/web/page_test.mjs" --serve "$out/site" --camera main --expect "$out/scree_masks.png" --min-agree 0.97 \
    --masks-out "$out/page_masks.png" --shaded-out "$out/page_shaded.png"
