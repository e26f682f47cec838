#!/usr/bin/env bash
# Mutation check: does the test suite catch real defects? Applies each deliberate one-line defect
# of tools/mutations.txt to a scratch copy of the working tree, rebuilds it (ccache, incremental),
# runs the whole suite (stopping at the first failure) and prints which test killed the defect.
# Every defect must be killed; the exit code is 1 when one survives.
#
#   tools/mutate.sh                 all mutations (about 3-6 minutes each on 2 cores)
#   tools/mutate.sh NAME...         only these (names from tools/mutations.txt)
#   tools/mutate.sh --list          the mutations
#
# The scratch copy lives in $SCREE_MUTATE_DIR (default /tmp/scree-mutate) at a fixed path, so
# ccache and ninja reuse the previous build: each mutation recompiles one file and relinks.
# Not part of CI (too long); run it before a change that touches the tests' reach.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
list=tools/mutations.txt
scratch=${SCREE_MUTATE_DIR:-/tmp/scree-mutate}

parse() {  # prints one JSON object per mutation
python3 - "$list" <<'PY'
import json, sys
blocks, cur, mode = [], None, None
for line in open(sys.argv[1]).read().split("\n"):
    if line.startswith("#") and mode is None: continue
    if line.startswith("=== "):
        name, path, what = [x.strip() for x in line[4:].split("|", 2)]
        cur = {"name": name, "file": path, "what": what, "old": [], "new": []}
        blocks.append(cur); mode = None; continue
    if cur is None: continue
    if line.startswith("--- "): mode = "old"; cur["old"].append(line[4:]); continue
    if line.startswith("+++ "): mode = "new"; cur["new"].append(line[4:]); continue
    if line.strip() == "": mode = None; continue
    if mode: cur[mode].append(line)
for b in blocks:
    b["old"] = "\n".join(b["old"]); b["new"] = "\n".join(b["new"])
    print(json.dumps(b))
PY
}

if [[ "${1:-}" == "--list" ]]; then
    parse | python3 -c 'import json,sys
for l in sys.stdin:
    b = json.loads(l)
    print("%-32s %-36s %s" % (b["name"], b["file"], b["what"]))'
    exit 0
fi
only=("$@")

bash tools/setup.sh >/dev/null
echo "mutate: scratch copy in $scratch" >&2
mkdir -p "$scratch/src"
# The working tree as it is (committed or not), without build outputs; or, with
# SCREE_MUTATE_REF=<commit>, that commit's tree (the mutation list is always this tree's).
# (tar keeps it to base tools: rsync is not on a minimal Debian.)
find "$scratch/src" -mindepth 1 -maxdepth 1 ! -name content -exec rm -rf {} +
rm -rf "$scratch/src/content/scenes" "$scratch/src/content/presets" "$scratch/src/content/meshes"
if [[ -n ${SCREE_MUTATE_REF:-} ]]; then
    git -C "$root" archive "$SCREE_MUTATE_REF" | tar -C "$scratch/src" -xf -
    find "$scratch/src" -type f -exec touch {} +  # archive mtimes are the commit's: newer than old objects
else
    tar -C "$root" --exclude='./build*' --exclude='./.git' --exclude='./content/textures' -cf - . | tar -C "$scratch/src" -m -xf -  # -m: now as mtime, so a file older than its object from the last run still rebuilds
fi
export CCACHE_BASEDIR=$scratch
cmake -S "$scratch/src" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREE_BUILD_EDITOR=ON >/dev/null
echo "mutate: building the unmutated copy" >&2
cmake --build "$scratch/build" -j2 >/dev/null

results=()
killed=0 total=0
while IFS= read -r json; do
    name=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["name"])' "$json")
    if ((${#only[@]})) && [[ ! " ${only[*]} " == *" $name "* ]]; then continue; fi
    file=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["file"])' "$json")
    what=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["what"])' "$json")
    total=$((total+1))
    target="$scratch/src/$file"
    cp "$target" "$target.orig"
    # Apply: the text must occur exactly once (else the list is stale: fix tools/mutations.txt).
    if ! python3 - "$json" "$target" <<'PY'
import json, sys
b = json.loads(sys.argv[1]); path = sys.argv[2]
s = open(path).read()
n = s.count(b["old"])
if n != 1:
    print(f"mutate: {b['name']}: the text occurs {n} times in {b['file']}", file=sys.stderr); sys.exit(1)
open(path, "w").write(s.replace(b["old"], b["new"]))
PY
    then
        results+=("STALE    $name: text not found once in $file")
        mv "$target.orig" "$target"
        touch "$target"
        continue
    fi
    start=$(date +%s)
    log="$scratch/$name.log"
    verdict="" by=""
    if ! cmake --build "$scratch/build" -j2 >"$log" 2>&1; then
        verdict="killed" by="(does not build)"
    else
        set +e
        (cd "$scratch/build" && timeout 1800 ctest -j2 --stop-on-failure) >>"$log" 2>&1
        rc=$?
        set -e
        if [[ $rc -ne 0 ]]; then
            verdict="killed"
            by=$(sed -n '/The following tests FAILED:/,$p' "$log" | grep -E '^\s+[0-9]+ - ' | sed -E 's/^\s+[0-9]+ - //; s/ \(.*//' | head -3 | paste -sd, -)
            [[ -z $by ]] && by=$(grep -E 'Failed|\*\*\*' "$log" | head -1 | sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: //')
        else
            verdict="SURVIVED"
        fi
    fi
    mv "$target.orig" "$target"
    touch "$target"  # newer than the mutated build: ninja rebuilds the original
    secs=$(( $(date +%s) - start ))
    [[ $verdict == killed ]] && killed=$((killed+1))
    line=$(printf '%-8s %-30s %4ss  %s  [%s]' "$verdict" "$name" "$secs" "${by:-}" "$what")
    echo "$line"
    results+=("$line")
done < <(parse)

# Leave the copy unmutated and built, for the next run.
cmake --build "$scratch/build" -j2 >/dev/null 2>&1 || true
echo
echo "mutation check: $killed of $total defects killed"
for r in "${results[@]}"; do echo "  $r"; done
[[ $killed -eq $total ]]
