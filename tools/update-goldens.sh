#!/usr/bin/env bash
# Regenerates the golden images from the current renderer. Look at every changed PNG under
# tests/golden/ before committing it (git diff --stat tests/golden; open the files).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target scree_gl_tests
SCREE_UPDATE_GOLDEN=1 ./build/tests/scree_gl_tests --gtest_filter='*Golden*'
git status --short tests/golden
