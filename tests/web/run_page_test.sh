#!/bin/sh
# run_page_test.sh DIR EXPECTED.png [page_test.mjs options...]
# The web page test on a `scree-export --web DIR` folder: serves DIR, opens the page in headless
# Chromium at the level's main camera and the expected picture's size, and compares its masks view
# with EXPECTED.png (`scree-render LEVEL.json --view masks --camera main --size WxH`).
set -e
[ $# -ge 2 ] || { echo "usage: $0 DIR EXPECTED.png [page_test.mjs options...]" >&2; exit 2; }
dir=$1 expected=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
exec node "$here/page_test.mjs" --serve "$dir" --expect "$expected" --camera main --min-agree 0.97 "$@"
