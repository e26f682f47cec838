#!/usr/bin/env bash
# The editor, scripted (scree-editor --script) under Xvfb with Mesa: a designer's session on the
# default level (pick rocks at pixel positions, move and rotate one, change a layer's preset and
# rules, undo everything: the document equals the original; redo, save, reopen; a screenshot
# compared with a golden and with scree-render of the saved file), and a crash: SIGKILL after an
# autosave, then the next start recovers the autosaved edits (and not the later ones).
# Usage: editor_test.sh scree-editor scree-render scree_image_check default.json out-dir
set -u
editor=$1 render=$2 check=$3 scene=$4 out=$5
here=$(cd "$(dirname "$0")" && pwd)
source "$here/cli_lib.sh"
rm -rf "$out"; mkdir -p "$out"
export XDG_CONFIG_HOME=$out/config XDG_STATE_HOME=$out/state  # never the user's preferences
start_xvfb "$out"
xrun() { "$@"; }

# 1. A session.
cat >"$out/session.txt" <<SCRIPT
open $scene
save $out/level.json
expect-dirty no
prefs samples 1
camera-from main
settle
remember original
vclick-layer-rock 1 0
expect-selected 1
expect-selected-kind scattered
vclick-layer-rock 1 2 shift
expect-selected 2
vclick-layer-rock 1 2 ctrl
expect-selected 1
vclick 5 5
expect-selected 0
vdrag 150 260 450 420
expect-selected-kind scattered
vclick-layer-rock 1 0
frame-selection
settle
remember-pose layers/1/instances/60 before
gizmo-drag x 90 0
expect-history 1
expect-history-label 1 "Move rock"
expect-moved layers/1/instances/60 before 0.2
expect layers/1/instances/60/deleted false
key E
expect-gizmo rotate
gizmo-drag ry 50 25
expect-history 2
expect-history-label 2 "Rotate rock"
key W
remember-pose layers/1/instances/60 rotated
gizmo-drag ground 70 20
expect-history 3
expect-moved layers/1/instances/60 rotated 0.15
key End
expect-on-ground layers/1/instances/60
expect-history 4
key A shift
expect-count instances 1
expect-selected-kind placed
expect-on-ground instances/1
key Z ctrl
expect-count instances 0
key Z ctrl shift
expect-count instances 1
key Y ctrl
vclick-rock instances/1
expect-selected-address instances/1
key Delete
expect-count instances 0
expect-history 6
key Z ctrl
key Z ctrl
expect-history 4
select layers/2
set-selected deposit preset moss
expect layers/2/deposit/preset moss
set-selected - spacing 2.2
expect-history 6
expect-table-rebuilt
remember edited
undo-all
settle
expect-same original
expect-dirty no
expect-table-rebuilt
redo-all
settle
expect-same edited
expect-history 6
expect-dirty yes
save
expect-dirty no
open $out/level.json
expect-recovery no
expect-same edited
camera-from main
settle
screenshot $out/editor.png 256 256 1
window-shot $out/window.png
exit 0
SCRIPT
xrun "$editor" --script "$out/session.txt" >"$out/session.log" 2>&1; rc=$?
if [[ $rc -eq 0 ]]; then ok "a scripted session: pick, box, move, rotate, along the ground, snap, preset, rules, undo all = original, redo, save, reopen"
else bad "the scripted session failed (exit $rc): $(tail -3 "$out/session.log")"; fi
if [[ -f $out/editor.png ]]; then
    "$check" golden "$out/editor.png" editor_edited_256 >/dev/null 2>&1 && ok "the editor's screenshot matches its golden" || bad "editor screenshot vs golden: $("$check" golden "$out/editor.png" editor_edited_256 2>&1)"
    "$render" "$out/level.json" -o "$out/render.png" --size 256x256 --samples 1 --camera main >/dev/null 2>&1 || bad "scree-render of the saved level failed"
    "$check" matches "$out/editor.png" "$out/render.png" >/dev/null 2>&1 && ok "the editor's screenshot is scree-render's picture of the saved file" || bad "$("$check" matches "$out/editor.png" "$out/render.png" 2>&1)"
else bad "no editor screenshot"; fi
"$check" plausible "$out/window.png" >/dev/null 2>&1 && ok "the window shot has content" || bad "window shot: $("$check" plausible "$out/window.png" 2>&1)"

# 2. A crash after an autosave: the next start recovers the autosaved edits, not the later ones.
cat >"$out/crash.txt" <<SCRIPT
open $out/level.json
prefs autosave 1
set layers/1/deposit/coverage 0.8
set sun/intensity 2
wait 40
expect-file $out/level.json.recovery
prefs autosave 0
print autosaved
set sun/intensity 5
wait 2
hang
SCRIPT
rm -f "$out/level.json.recovery"
xrun "$editor" --script "$out/crash.txt" >"$out/crash.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do grep -q autosaved "$out/crash.log" 2>/dev/null && break; kill -0 $pid 2>/dev/null || break; sleep 0.1; done
sleep 1
# SIGKILL: no handler can run, nothing is saved on the way out.
if kill -0 $pid 2>/dev/null && grep -q autosaved "$out/crash.log"; then { kill -9 $pid; wait $pid; } 2>/dev/null; ok "the editor was killed with SIGKILL mid-session"; else bad "the editor was not running to be killed: $(tail -3 "$out/crash.log")"; fi
wait $pid 2>/dev/null
[[ -f $out/level.json.recovery ]] && ok "the recovery file is beside the scene" || bad "no recovery file after the crash"
cat >"$out/recover.txt" <<SCRIPT
open $out/level.json
expect-recovery yes
recover
expect layers/1/deposit/coverage 0.8
expect sun/intensity 2
expect-dirty yes
save
expect-no-file $out/level.json.recovery
open $out/level.json
expect-recovery no
expect sun/intensity 2
exit 0
SCRIPT
xrun "$editor" --script "$out/recover.txt" >"$out/recover.log" 2>&1 && ok "the next start offers the recovery and brings back the autosaved edits" || bad "recovery: $(tail -3 "$out/recover.log")"

# 3. Bad input: one line, exit 2.
printf 'wiggle 3\n' >"$out/bad.txt"
run "an unknown script command" 2 "$out/bad.txt:1: wiggle: unknown command \"wiggle\"" -- xrun "$editor" --script "$out/bad.txt"
run "a missing script" 2 "error: $out/none.txt: file not found" -- xrun "$editor" --script "$out/none.txt"
run "a bad size" 2 "error: --size: expected WIDTHxHEIGHT (at least 320x240), got \"12\"" -- "$editor" --size 12
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j["sun"]["intensity"]=-1; json.dump(j,open(sys.argv[2],"w"))' "$scene" "$out/bad.json"
run "a bad scene" 2 "error: $out/bad.json: \$.sun.intensity: value -1 is outside the allowed range [0, 100000]" -- xrun "$editor" "$out/bad.json" --script "$out/bad.txt"
printf 'open %s\nexit 0\n' "$out/missing.json" >"$out/open.txt"
run "opening a missing scene in a script" 2 "$out/open.txt:1: open: $out/missing.json: file not found" -- xrun "$editor" --script "$out/open.txt"
printf 'expect-selected 3\n' >"$out/fail.txt"
run "a failed expectation" 1 "$out/fail.txt:1: expect-selected: 0 selected, expected 3" -- xrun "$editor" --script "$out/fail.txt"
[[ $fails -eq 0 ]]
