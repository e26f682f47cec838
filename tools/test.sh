#!/usr/bin/env bash
# Quick start #2: installs what is missing, builds everything and runs every test (unit, GL on
# llvmpipe through EGL, command-line, bad-input corpus).
#   tools/test.sh            the test suite in the normal build
#   tools/test.sh --full     what CI runs: also the whole suite under ASan + UBSan, and the fuzz
#                            targets for their budget (SCREE_FUZZ_SECONDS, default 60 each)
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
if [[ "${1:-}" == "--full" ]]; then full=1; shift; fi
bash tools/setup.sh --dev

echo "== normal build" >&2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2
(cd build && ctest -j2 --output-on-failure "$@")

if [[ $full -eq 1 ]]; then
    echo "== AddressSanitizer + UndefinedBehaviorSanitizer build" >&2
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_SANITIZE=ON -DSCREE_BUILD_EDITOR=OFF >/dev/null
    cmake --build build-asan -j2
    # The sanitizer options (and tests/lsan.supp) are set per test by tests/CMakeLists.txt.
    (cd build-asan && ctest -j2 --output-on-failure "$@")
    echo "== fuzzing" >&2
    bash tools/fuzz.sh "${SCREE_FUZZ_SECONDS:-60}"
fi
