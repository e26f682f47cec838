#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) and runs each for a fixed budget.
# A crash, a hang over 10 s or memory over 2 GB fails. Usage: tools/fuzz.sh [seconds per target]
# Findings (crash-*, timeout-*, oom-*) land in build-fuzz/findings/<target>/.
# CI uses a fixed seed and a fixed number of runs per target (capped by the time budget), so a
# CI run repeats exactly what a developer ran; SCREE_FUZZ_SEED=0 picks a random seed for hunting.
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-60}
bash tools/setup.sh --dev
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true  # hits across checkouts, as in tools/test.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_FUZZ=ON >/dev/null
cmake --build build-fuzz -j2
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
printf '%-12s %12s %10s %8s %s\n' target executions exec/s seconds findings
for t in scene obj gltf image; do
    corpus=build-fuzz/corpus/$t findings=build-fuzz/findings/$t
    rm -rf "$findings"; mkdir -p "$corpus" "$findings"
    cp -n tests/fuzz/seeds/$t/* "$corpus"/ 2>/dev/null || true
    log=build-fuzz/fuzz_$t.log
    rc=0
    # OpenImageIO's readers leak small strings on some error paths, inside the library, where the
    # stacks cannot be unwound (no frame pointers): leak detection is off for fuzz_image only.
    leaks=1; [[ $t == image ]] && leaks=0
    case $t in scene) runs=400000 ;; obj) runs=80000 ;; gltf) runs=400000 ;; *) runs=2500 ;; esac
    [[ ${SCREE_FUZZ_SEED:-1} == 0 ]] && runs=-1
    ASAN_OPTIONS="detect_leaks=$leaks:allocator_may_return_null=1" ./build-fuzz/tests/fuzz/fuzz_$t "$corpus" -max_total_time="$budget" -runs="$runs" -seed="${SCREE_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
        -detect_leaks=$leaks -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1 || rc=$?
    execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
    secs=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
    n=$(find "$findings" -type f | wc -l)
    printf '%-12s %12s %10s %8s %s\n' "fuzz_$t" "$execs" "$secs" "$budget" "$n"
    if [[ $rc -ne 0 || $n -ne 0 ]]; then
        status=1
        echo "fuzz_$t FAILED (exit $rc); last lines of $log:"; tail -30 "$log"
    fi
done
exit $status
