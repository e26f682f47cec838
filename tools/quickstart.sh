#!/usr/bin/env bash
# Quick start #1: installs what is missing, builds, and runs the main job on the bundled default
# scene: with a display (DISPLAY or WAYLAND_DISPLAY set), opens it in the editor; without one,
# renders it headless and prints the PNG's path.
# Usage: tools/quickstart.sh [--render] [extra scree-render options]   (--render: headless even with a display)
set -euo pipefail
cd "$(dirname "$0")/.."
render=0
if [[ "${1:-}" == "--render" ]]; then render=1; shift; fi
[[ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]] && render=1
bash tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
if [[ $render -eq 0 ]]; then
    cmake --build build -j2 --target scree-editor scree-render
    exec ./build/editor/scree-editor content/scenes/default.json
fi
cmake --build build -j2 --target scree-render
mkdir -p out
./build/tools/scree-render content/scenes/default.json -o out/default.png "$@" >/dev/null
echo "$(pwd)/out/default.png"
