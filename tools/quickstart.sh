#!/usr/bin/env bash
# Quick start #1: installs what is missing, builds, renders the bundled default scene and prints
# the path of the PNG. Usage: tools/quickstart.sh [extra scree-render options]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2 --target scree-render
mkdir -p out
./build/tools/scree-render content/scenes/default.json -o out/default.png "$@" >/dev/null
echo "$(pwd)/out/default.png"
