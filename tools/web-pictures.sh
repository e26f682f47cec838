#!/usr/bin/env bash
# The README's pictures of the exported web page: docs/web-page.jpg (the page with its panel, the
# default level's main camera, 1280x720 in headless Chromium) and docs/web-vs-render.png
# (scree-render on the left, the page on the right; shaded above, the masks view below; 480x270).
# Also prints the masks' agreement. Needs tools/setup.sh's npm packages and Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=content/scenes/default.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/tools/scree-export "$scene" --web "$tmp/site" -q >/dev/null
build/tools/scree-render "$scene" -o "$tmp/r_shaded.png" --size 480x270 --camera main >/dev/null
build/tools/scree-render "$scene" -o "$tmp/r_masks.png" --size 480x270 --camera main --view masks >/dev/null
node tests/web/page_test.mjs --serve "$tmp/site" --camera main --expect "$tmp/r_masks.png" --min-agree 0.5 \
    --masks-out "$tmp/p_masks.png" --shaded-out "$tmp/p_shaded.png" --screenshot "$tmp/page.png" | grep agreement
oiiotool "$tmp/page.png" --attrib Compression jpeg:80 -o docs/web-page.jpg  # a fifth of the PNG's size
oiiotool "$tmp/r_shaded.png" "$tmp/p_shaded.png" "$tmp/r_masks.png" "$tmp/p_masks.png" --mosaic:pad=4 2x2 -d uint8 -o docs/web-vs-render.png
