#!/usr/bin/env bash
# scree-render on the timeline: --time and --frame render one time, --frames a sequence that a
# frame of is byte-identical to the same time rendered alone, --shard splits it into parts that
# together are the sequence, frames on disk are skipped (resume), Ctrl+C stops after the current
# frame without a partial file, --video encodes with ffmpeg; usage errors are one line.
set -u
render=$1 scene=$2 out=$3
rm -rf "$out"; mkdir -p "$out"
source "$(dirname "$0")/cli_lib.sh"
same() { cmp -s "$2" "$3" && ok "$1" || bad "$1: $2 and $3 differ"; }

# A quick copy of the default scene (little erosion, a small terrain), paths made absolute.
quick=$out/quick.json
python3 - "$scene" "$quick" "$(dirname "$0")/../tools" <<'PY'
import json, sys
src, dest, tools = sys.argv[1:]
sys.path.insert(0, tools)
from level_paths import load_absolute
d = load_absolute(src)
d["terrain"]["erosion"]["droplets"] = 2000
d["terrain"]["resolution"] = 129
json.dump(d, open(dest, "w"), indent=1)
PY
size=(--size 64x48 --camera close)

# Usage errors: one line each.
run frames_syntax 2 "error: --frames 5:2: expected A:B or A:B:S with 0 <= A <= B and S >= 1" -- "$render" "$quick" -o "$out/f_%04d.png" --frames 5:2
run frames_step 2 "error: --frames 0:9:0: expected A:B or A:B:S with 0 <= A <= B and S >= 1" -- "$render" "$quick" -o "$out/f_%04d.png" --frames 0:9:0
run frames_pattern 2 "error: $out/f.png: a sequence needs one frame-number conversion in the output, such as 'out/frame_%04d.png'" -- "$render" "$quick" -o "$out/f.png" --frames 0:3
run pattern_alone 2 "error: $out/f_%04d.png: a frame pattern needs --frames A:B" -- "$render" "$quick" -o "$out/f_%04d.png"
run two_times 2 "error: --time, --frame and --frames: give one of them" -- "$render" "$quick" -o "$out/f.png" --time 1 --frame 3
run bad_time 2 "error: --time: expected seconds in [0, 1000000]" -- "$render" "$quick" -o "$out/f.png" --time -2
run shard_alone 2 "error: --shard needs --frames" -- "$render" "$quick" -o "$out/f.png" --shard 0/2
run shard_syntax 2 "error: --shard 2/2: expected I/N with 0 <= I < N" -- "$render" "$quick" -o "$out/f_%04d.png" --frames 0:3 --shard 2/2
run video_alone 2 "error: --video needs --frames" -- "$render" "$quick" -o "$out/f.png" --video "$out/v.mp4"
run video_shard 2 "error: --video needs the whole sequence: encode after the shards are done, without --shard" -- "$render" "$quick" -o "$out/f_%04d.png" --frames 0:3 --shard 0/2 --video "$out/v.mp4"
run video_ext 2 "error: $out/v.gif: video must end in .mp4, .mov, .mkv or .webm" -- "$render" "$quick" -o "$out/f_%04d.png" --frames 0:3 --video "$out/v.gif"
run video_no_ffmpeg 2 "error: --video: the ffmpeg program is not installed (Debian: apt-get install ffmpeg; tools/setup.sh installs it)" -- env PATH=/nonexistent "$render" "$quick" -o "$out/f_%04d.png" --frames 0:3 --video "$out/v.mp4"
[[ -e "$out/v.mp4" ]] && bad "a refused --video wrote a file" || ok "refused video wrote nothing"

# A sequence, and the same times rendered alone: byte for byte.
run sequence 0 "frame 96 (3/3)" -- "$render" "$quick" -o "$out/seq/f_%04d.png" --frames 0:96:48 "${size[@]}"
for f in 0000 0048 0096; do [[ -s $out/seq/f_$f.png ]] || bad "frame $f missing"; done
run time_alone 0 "" -- "$render" "$quick" -o "$out/t2.png" --time 2 "${size[@]}"
run frame_alone 0 "" -- "$render" "$quick" -o "$out/f48.png" --frame 48 "${size[@]}"
same "frame 48 of the sequence is --time 2 alone" "$out/seq/f_0048.png" "$out/t2.png"
same "frame 48 of the sequence is --frame 48 alone" "$out/seq/f_0048.png" "$out/f48.png"
cmp -s "$out/seq/f_0000.png" "$out/seq/f_0096.png" && bad "frames 0 and 96 are the same picture" || ok "the picture changes over time"
run time_end 0 "" -- "$render" "$quick" -o "$out/t8.png" --time 8 "${size[@]}"
run default_time 0 "" -- "$render" "$quick" -o "$out/tdefault.png" "${size[@]}"
same "a render without --time is the scene's timeline time (8 s)" "$out/t8.png" "$out/tdefault.png"

# Shards: together, the unsharded sequence.
run shards_whole 0 "" -- "$render" "$quick" -o "$out/whole/f_%03d.png" --frames 0:60:12 "${size[@]}"
run shard_0 0 "frame 48 (3/3)" -- "$render" "$quick" -o "$out/parts/f_%03d.png" --frames 0:60:12 --shard 0/2 "${size[@]}"
run shard_1 0 "frame 60 (3/3)" -- "$render" "$quick" -o "$out/parts/f_%03d.png" --frames 0:60:12 --shard 1/2 "${size[@]}"
n=0
for f in "$out"/whole/*.png; do same "shard frame $(basename "$f")" "$f" "$out/parts/$(basename "$f")"; n=$((n+1)); done
[[ $n -eq 6 && $(ls "$out/parts" | wc -l) -eq 6 ]] && ok "6 frames in both" || bad "frames: $n whole, $(ls "$out/parts" | wc -l) in the shards"

# Resume: frames on disk are skipped unless --overwrite.
rm -f "$out/whole/f_024.png"
before=$(stat -c %Y.%s "$out/whole/f_000.png")
run resume 0 "1 frames rendered, 5 already on disk" -- "$render" "$quick" -o "$out/whole/f_%03d.png" --frames 0:60:12 "${size[@]}"
same "the resumed frame is the frame" "$out/whole/f_024.png" "$out/parts/f_024.png"
[[ $(stat -c %Y.%s "$out/whole/f_000.png") == "$before" ]] && ok "frames on disk untouched" || bad "a frame on disk was rewritten"
run overwrite 0 "6 frames rendered, 0 already on disk" -- "$render" "$quick" -o "$out/whole/f_%03d.png" --frames 0:60:12 --overwrite "${size[@]}"

# Ctrl+C: stops after the frame it is rendering, no partial file, exit 130; then resumes.
"$render" "$quick" -o "$out/int/f_%04d.png" --frames 0:400 "${size[@]}" 2>"$out/int.err" >/dev/null &
pid=$!
for _ in $(seq 1 600); do [[ -n $(ls "$out/int" 2>/dev/null) ]] && break; sleep 0.1; done
kill -INT $pid
wait $pid; rc=$?
[[ $rc -eq 130 ]] && ok "interrupted: exit 130" || bad "interrupted: exit $rc"
grep -q "interrupted after" "$out/int.err" && ok "says it was interrupted" || bad "no interruption message: $(tail -1 "$out/int.err")"
have=$(ls "$out/int" | grep -c '^f_[0-9]*\.png$')
[[ $have -ge 1 && $have -lt 401 ]] && ok "$have frames before the stop" || bad "$have frames after the stop"
ls -A "$out/int" | grep -v '^f_[0-9]*\.png$' | grep -q . && bad "partial files: $(ls -A "$out/int" | grep -v '^f_[0-9]*\.png$' | head -3)" || ok "no partial or temporary file"
last=$(ls "$out/int" | sort | tail -1)
python3 -c "import sys,zlib; d=open(sys.argv[1],'rb').read(); sys.exit(0 if d.startswith(b'\x89PNG') and d.endswith(b'IEND\xaeB\x60\x82') else 1)" "$out/int/$last" \
    && ok "the last frame is complete" || bad "the last frame $last is incomplete"

# Video through ffmpeg (tools/setup.sh installs it).
if command -v ffmpeg >/dev/null; then
    run video 0 "" -- "$render" "$quick" -o "$out/vid/f_%04d.png" --frames 0:24:4 --video "$out/vid.mp4" "${size[@]}"
    [[ -s "$out/vid.mp4" ]] && ok "video written" || bad "no video"
    if command -v ffprobe >/dev/null; then
        frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$out/vid.mp4")
        [[ $frames == 7 ]] && ok "video has the 7 frames" || bad "video has '$frames' frames, wanted 7"
    fi
    ls -A "$out" | grep -q '^\.~' && bad "temporary video left" || ok "no temporary video"
else
    bad "ffmpeg is not installed (tools/setup.sh installs it)"
fi
[[ $fails -eq 0 ]]
