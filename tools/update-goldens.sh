#!/usr/bin/env bash
# Regenerates the golden images from the current renderer (llvmpipe is the reference). Look at
# every changed PNG under tests/golden/ before committing it (git diff --stat tests/golden; open
# the files): a golden is a reviewed picture, not whatever the code does today.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target scree_gl_tests scree-render scree_image_check
SCREE_UPDATE_GOLDEN=1 ./build/tests/scree_gl_tests --gtest_filter='GL.DefaultSceneMatchesGolden'
# The command-line test's golden: the close camera at 64x48, as scree-render writes it.
tmp=$(mktemp -d)
./build/tools/scree-render content/scenes/default.json -o "$tmp/close.png" --size 64x48 --camera close >/dev/null
SCREE_UPDATE_GOLDEN=1 ./build/tests/scree_image_check golden "$tmp/close.png" cli_close_64x48
# The editor's scripted session (tests/editor_test.sh): its screenshot of the edited level.
cmake --build build -j2 --target scree-editor
bash tests/editor_test.sh build/editor/scree-editor build/tools/scree-render build/tests/scree_image_check content/scenes/default.json "$tmp/editor" >/dev/null || true
[[ -f $tmp/editor/editor.png ]] && SCREE_UPDATE_GOLDEN=1 ./build/tests/scree_image_check golden "$tmp/editor/editor.png" editor_edited_256
rm -rf "$tmp"
git status --short tests/golden
