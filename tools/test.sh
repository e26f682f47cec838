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

# ctest, refusing a run in which any test was skipped or not run (a test that cannot run is a
# failed test: no GL context, a missing tool).
run_ctest() {  # build-dir ctest-args...
    local dir=$1; shift
    local log rc; log=$(mktemp)
    set +e
    (cd "$dir" && ctest -j2 --output-on-failure "$@") 2>&1 | tee "$log"
    rc=${PIPESTATUS[0]}
    set -e
    if grep -qE '\*\*\*Skipped|Not Run|did not run|\[  SKIPPED \]' "$log"; then
        echo "test.sh: some tests were skipped or not run; that is a failure here:" >&2
        grep -E '\*\*\*Skipped|Not Run|\[  SKIPPED \]' "$log" >&2 || true
        rc=1
    fi
    rm -f "$log"
    return $rc
}

# ccache hits across checkouts (CI builds a fresh clone at another path): paths are hashed
# relative to the checkout, and the working directory is left out of the hash (it only names
# the compile directory in the debug information).
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true

echo "== normal build ($(date -u +%T))" >&2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2
run_ctest build "$@"

if [[ $full -eq 1 ]]; then
    # Built from a copy of the tree without editor/: the engine and its tests must not need it.
    echo "== AddressSanitizer + UndefinedBehaviorSanitizer build (a copy without editor/) ($(date -u +%T))" >&2
    rm -rf build-asan-src
    mkdir -p build-asan-src
    if git rev-parse --git-dir >/dev/null 2>&1; then
        git ls-files -co --exclude-standard | grep -v '^editor/' | tar -cf - -T - | tar -C build-asan-src -xf -
    else
        tar --exclude='./build*' --exclude=./editor -cf - . | tar -C build-asan-src -xf -
    fi
    [[ ! -e build-asan-src/editor ]] || { echo "test.sh: editor/ was copied" >&2; exit 1; }
    # The npm packages (git-ignored, so not copied): the validator, three.js and playwright-core.
    ln -s "$PWD/tools/web/node_modules" build-asan-src/tools/web/node_modules
    cmake -S build-asan-src -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_SANITIZE=ON >/dev/null
    cmake --build build-asan -j2
    # The sanitizer options (and tests/lsan.supp) are set per test by tests/CMakeLists.txt.
    run_ctest build-asan "$@"
    echo "== fuzzing ($(date -u +%T))" >&2
    bash tools/fuzz.sh "${SCREE_FUZZ_SECONDS:-60}"
fi
echo "== passed ($(date -u +%T))" >&2
