#!/usr/bin/env bash
# Quick start #2: installs what is missing, builds everything and runs every test (unit, GL on
# llvmpipe through EGL, command-line). Usage: tools/test.sh [extra ctest options]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh --dev
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2
cd build
ctest -j2 --output-on-failure "$@"
