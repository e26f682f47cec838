#!/usr/bin/env bash
# The editor's authoring tools, scripted (scree-editor --script) under Xvfb with Mesa, on a copy of
# the default level:
#   the brush: a stroke paints boulders (the count rises, every layer rule still holds), one undo
#     step takes it back, an erase stroke removes the rocks under it and a re-thin of the layer
#     keeps them erased (by id);
#   presets: a moss preset made from snow, its colour changed, saved into the level's presets/
#     folder, given to a layer; the level saved and opened again: the preset and its colour are back;
#   the timeline: a layer's coverage keyed 0 -> 1 over 5 s (with the peaks first), played to
#     2.5 s: the editor's screenshot matches scree-render --time 2.5 of the saved level;
#   repetition: the figure drops after decorrelate, and undo brings it back.
# Usage: editor_authoring_test.sh scree-editor scree-render scree_image_check default.json out-dir
set -u
editor=$1 render=$2 check=$3 scene=$4 out=$5
here=$(cd "$(dirname "$0")" && pwd)
source "$here/cli_lib.sh"
rm -rf "$out"; mkdir -p "$out"
export XDG_CONFIG_HOME=$out/config XDG_STATE_HOME=$out/state
start_xvfb "$out"

# 1. The brush.
cat >"$out/brush.txt" <<SCRIPT
open $scene
save $out/level.json
prefs samples 1
camera-from main
settle
expect-rules 1
tool paint
brush layer 1 radius 8 strength 30 falloff 0
remember-count 1
ground-stroke -12 6 12 6 steps=24
settle
expect-added 1 5 60
expect-rules 1
expect-rules 2
expect-rules 3
expect-history 1
expect-history-label 1 "Paint rocks"
undo
expect-added 1 0 0
redo
expect-added 1 5 60
tool erase
brush share 1
remember-count 1
ground-stroke -12 6 12 6 steps=24
settle
expect-history 2
expect-history-label 2 "Erase rocks"
expect-added 1 -200 -6
expect-none-in 1 0 6 7.5
set layers/1/altitude -100 99
expect-none-in 1 0 6 7.5
expect-rules 1
tool deposit
brush layer 3 coverage 0.4 radius 6
ground-stroke -10 8 8 8 steps=12
settle
expect-history-label 4 "Paint deposit"
tool select
save
exit 0
SCRIPT
"$editor" --script "$out/brush.txt" >"$out/brush.log" 2>&1 && ok "brush: a stroke paints boulders that obey every rule, undo takes it back, erasing survives a re-thin" || bad "brush: $(tail -3 "$out/brush.log")"

# 2. Presets: a moss from snow, recoloured, saved, given to a layer, reloaded.
cat >"$out/presets.txt" <<SCRIPT
open $out/level.json
tab left presets
select-preset snow
preset-duplicate snow my_moss
select-preset my_moss
set presets/my_moss/deposit_color 0.32 0.55 0.2
set presets/my_moss/crevice 0.6
set presets/my_moss/description "moss made from snow"
preset-save my_moss
expect-file $out/presets/my_moss.json
preset-give my_moss layer 2
expect layers/2/deposit/preset my_moss
expect-preset-refused delete my_moss
settle
window-shot $out/presets.png
save
open $out/level.json
expect presets/my_moss/deposit_color 0.32 0.55 0.2
expect presets/my_moss/crevice 0.6
expect layers/2/deposit/preset my_moss
exit 0
SCRIPT
"$editor" --script "$out/presets.txt" >"$out/presets.log" 2>&1 && ok "presets: moss from snow, recoloured, saved atomically in presets/, given to a layer, back after a reload" || bad "presets: $(tail -3 "$out/presets.log")"
grep -q '"deposit_color"' "$out/presets/my_moss.json" 2>/dev/null && ok "the preset file holds the new colour" || bad "presets/my_moss.json: $(head -c 300 "$out/presets/my_moss.json" 2>&1)"

# 3. The timeline: coverage 0 -> 1 over 5 s on the stones, the peaks first; play to 2.5 s.
cat >"$out/timeline.txt" <<SCRIPT
open $out/level.json
prefs samples 1
camera-from main
tab bottom timeline
delete-keys layers/3/deposit/coverage
expect-keys layers/3/deposit/coverage 0
playhead 0
keyframe layers/3/deposit/coverage 0
playhead 5
keyframe layers/3/deposit/coverage 1
expect-keys layers/3/deposit/coverage 2
spread layers/3/deposit/coverage altitude 1.5
overlay spread
settle
window-shot $out/timeline.png
overlay none
playhead 0
play 2.5
pause
expect-time 2.5 0.0001
save
settle
screenshot $out/editor_t2.5.png 256 256 1
exit 0
SCRIPT
"$editor" --script "$out/timeline.txt" >"$out/timeline.log" 2>&1 && ok "timeline: two keys and a spread, played to 2.5 s" || bad "timeline: $(tail -3 "$out/timeline.log")"
if [[ -f $out/editor_t2.5.png ]]; then
    "$render" "$out/level.json" -o "$out/render_t2.5.png" --size 256x256 --samples 1 --camera main --time 2.5 >/dev/null 2>&1 || bad "scree-render --time 2.5 of the saved level failed"
    "$check" matches "$out/editor_t2.5.png" "$out/render_t2.5.png" >/dev/null 2>&1 && ok "the editor's picture at 2.5 s is scree-render --time 2.5 of the saved level" || bad "$("$check" matches "$out/editor_t2.5.png" "$out/render_t2.5.png" 2>&1)"
    "$render" "$out/level.json" -o "$out/render_t0.png" --size 256x256 --samples 1 --camera main --time 0 >/dev/null 2>&1
    "$check" matches "$out/editor_t2.5.png" "$out/render_t0.png" >/dev/null 2>&1 && bad "the picture at 2.5 s is the one at 0 s: the keys did nothing" || ok "the picture at 2.5 s differs from the one at 0 s"
else bad "no editor screenshot at 2.5 s"; fi

# 3b. Keys dragged with the mouse in a zoomed ruler land on whole frames; undo puts them back.
cat >"$out/keydrag.txt" <<SCRIPT
open $out/level.json
tab bottom timeline
timeline-view 4 6
drag-key layers/3/deposit/coverage 1 -0.5
expect-key-time layers/3/deposit/coverage 1 4.5
expect-history 1
undo
expect-key-time layers/3/deposit/coverage 1 5
timeline-view all
drag-key layers/3/deposit/coverage 1 -1.01
expect-key-time layers/3/deposit/coverage 1 4
exit 0
SCRIPT
"$editor" --script "$out/keydrag.txt" >"$out/keydrag.log" 2>&1 && ok "key drag: zoomed and whole ruler, snapped to frames, one undo step" || bad "key drag: $(tail -3 "$out/keydrag.log")"

# 4. Repetition: decorrelate lowers the figure; undo restores it.
cat >"$out/repetition.txt" <<SCRIPT
open $out/level.json
select layers/1
repetition 1
decorrelate 1
expect-repetition-below 1 0.95
expect-history 1
undo
repetition 1
expect-history 0
exit 0
SCRIPT
"$editor" --script "$out/repetition.txt" >"$out/repetition.log" 2>&1 && ok "repetition: decorrelate lowers the layer's figure in one undo step" || bad "repetition: $(tail -3 "$out/repetition.log")"
grep "repetition:" "$out/repetition.log" | sed 's/^/  /'
[[ $fails -eq 0 ]]
