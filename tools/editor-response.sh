#!/usr/bin/env bash
# The editor's response times with real X input: from the X event (xdotool on Xvfb) to the first
# frame that shows the answer, read from the editor's --probe file (tests/xinput/first_hour.py
# prints them). Run idle and with the machine loaded (LOAD busy loops, one per core by default),
# as a designer's machine is while a build runs. Not in CI: the figures depend on the machine.
#   tools/editor-response.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
rounds=${2:-3}
load=${LOAD:-$(nproc)}
editor=$build/editor/scree-editor
[[ -x $editor ]] || { echo "editor-response.sh: no $editor (configure with -DSCREE_BUILD_EDITOR=ON and build)" >&2; exit 2; }
out=$(mktemp -d /tmp/scree-response.XXXXXX)
run() {  # $1: label
    for ((i = 0; i < rounds; i++)); do
        xvfb-run -a -s "-screen 0 1920x1080x24" python3 tests/xinput/first_hour.py "$editor" content "$out/run" \
            gizmo_click_is_no_edit every_input_answers_at_once | sed -n "s/^response: /$1 /p"
    done
}
{
    run idle
    pids=()
    for ((i = 0; i < load; i++)); do (while :; do :; done) & pids+=($!); done
    trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
    run "loaded($load)"
    kill "${pids[@]}" 2>/dev/null || true
} >"$out/responses.txt"
python3 - "$out/responses.txt" <<'EOF'
import re, sys, collections
rows = collections.OrderedDict()
for line in open(sys.argv[1]):
    m = re.match(r"(\S+) (.+) (\d+) ms$", line.strip())
    if m:
        rows.setdefault((m.group(2), m.group(1)), []).append(int(m.group(3)))
print("%-48s %-10s %6s %6s %6s" % ("input -> first frame showing the answer", "machine", "min", "median", "max"))
for (what, load), v in rows.items():
    v.sort()
    print("%-48s %-10s %6d %6d %6d" % (what, load, v[0], v[len(v) // 2], v[-1]))
EOF
rm -rf "$out"
