#!/usr/bin/env bash
# The same scene renders to byte-identical PNGs in two runs, and its layout is identical with
# LP_NUM_THREADS=1 and with llvmpipe's default thread count.
set -u
render=$1 dump=$2 scene=$3 out=$4
mkdir -p "$out"
fails=0
"$render" "$scene" -o "$out/a.png" --size 160x90 >/dev/null || fails=$((fails+1))
"$render" "$scene" -o "$out/b.png" --size 160x90 >/dev/null || fails=$((fails+1))
if cmp -s "$out/a.png" "$out/b.png"; then echo "ok   two renders are byte-identical"; else echo "FAIL renders differ"; fails=$((fails+1)); fi
LP_NUM_THREADS=1 "$dump" "$scene" > "$out/layout1.txt" || fails=$((fails+1))
"$dump" "$scene" > "$out/layoutN.txt" || fails=$((fails+1))
if [[ -s "$out/layout1.txt" ]] && cmp -s "$out/layout1.txt" "$out/layoutN.txt"; then
    echo "ok   layout identical with LP_NUM_THREADS=1 and default ($(wc -l < "$out/layout1.txt") instances)"
else echo "FAIL layouts differ"; fails=$((fails+1)); fi
LP_NUM_THREADS=1 "$render" "$scene" -o "$out/c.png" --size 160x90 >/dev/null || fails=$((fails+1))
if cmp -s "$out/a.png" "$out/c.png"; then echo "ok   render identical with LP_NUM_THREADS=1"; else echo "FAIL render differs with LP_NUM_THREADS=1"; fails=$((fails+1)); fi
[[ $fails -eq 0 ]]
