#!/usr/bin/env bash
# The same scene renders to byte-identical PNGs in two runs and with llvmpipe on one thread or
# all; its layout (every instance's matrix, exact) is identical with 1, 2 and 7 worker threads.
set -u
render=$1 dump=$2 scene=$3 out=$4
mkdir -p "$out"
fails=0
"$render" "$scene" -o "$out/a.png" --size 160x90 >/dev/null || fails=$((fails+1))
"$render" "$scene" -o "$out/b.png" --size 160x90 >/dev/null || fails=$((fails+1))
if cmp -s "$out/a.png" "$out/b.png"; then echo "ok   two renders are byte-identical"; else echo "FAIL renders differ"; fails=$((fails+1)); fi
for t in 1 2 7; do "$dump" "$scene" $t > "$out/layout$t.txt" || fails=$((fails+1)); done
if [[ -s "$out/layout1.txt" ]] && cmp -s "$out/layout1.txt" "$out/layout2.txt" && cmp -s "$out/layout1.txt" "$out/layout7.txt"; then
    echo "ok   layout identical with 1, 2 and 7 threads ($(wc -l < "$out/layout1.txt") instances)"
else echo "FAIL layouts differ between thread counts"; fails=$((fails+1)); fi
LP_NUM_THREADS=1 "$render" "$scene" -o "$out/c.png" --size 160x90 >/dev/null || fails=$((fails+1))
if cmp -s "$out/a.png" "$out/c.png"; then echo "ok   render identical with LP_NUM_THREADS=1"; else echo "FAIL render differs with LP_NUM_THREADS=1"; fails=$((fails+1)); fi
[[ $fails -eq 0 ]]
