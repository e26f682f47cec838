#!/usr/bin/env bash
# Regenerates the editor's pictures in docs/ from a scripted session (tools/editor-docs.txt), under
# Xvfb at 1600x900: the whole window, each panel, the gizmo's modes, the menus and dialogs. The
# pictures of the 3D view become JPEG (a tenth of the size); the panels stay PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target scree-editor
export XDG_CONFIG_HOME=$(mktemp -d) XDG_STATE_HOME=$(mktemp -d)
xvfb-run -a -s "-screen 0 1600x900x24" ./build/editor/scree-editor --script tools/editor-docs.txt --size 1600x900
for f in editor editor-gizmo-move editor-gizmo-rotate editor-gizmo-scale editor-selection editor-menu-file editor-preferences editor-file-browser editor-unsaved \
         editor-brush editor-presets editor-timeline editor-repetition; do
    oiiotool docs/$f.png --ch R,G,B --attrib Compression jpeg:88 -o docs/$f.jpg && rm docs/$f.png
done
rm -f docs/*.bak  # the atomic writes' previous versions
ls -la docs/editor*
