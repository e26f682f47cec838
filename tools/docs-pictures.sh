#!/usr/bin/env bash
# Regenerates the README's pictures of the default level (docs/default.png, presets.png,
# animation.png, default-animation.mp4) and of a user's own rock (docs/user-rock.png) from the
# current build. Look at each before committing it. About 10 minutes on two cores (the video).
#   tools/docs-pictures.sh [--no-video]
set -euo pipefail
cd "$(dirname "$0")/.."
render=build/tools/scree-render bake=build/tools/scree-bake
scene=content/scenes/default.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$render" "$scene" -o docs/default.png --size 960x540 >/dev/null
# The presets on the level without its timeline (its tracks key the scene's deposit direction,
# which would override each preset's own).
python3 - "$scene" "$tmp/still.json" <<'PY'
import json, sys
sys.path.insert(0, "tools")
from level_paths import load_absolute
d = load_absolute(sys.argv[1])
d.pop("timeline", None)
json.dump(d, open(sys.argv[2], "w"), indent=1)
PY
for p in snow moss sand dust; do "$render" "$tmp/still.json" -o "$tmp/p_$p.png" --camera close --preset $p --size 480x270 >/dev/null; done
oiiotool "$tmp/p_snow.png" "$tmp/p_moss.png" "$tmp/p_sand.png" "$tmp/p_dust.png" --mosaic 2x2 -d uint8 -o docs/presets.png
"$render" "$scene" -o "$tmp/f_%04d.png" --frames 0:192:24 --size 480x270 >/dev/null
oiiotool "$tmp"/f_0000.png "$tmp"/f_0024.png "$tmp"/f_0048.png "$tmp"/f_0072.png "$tmp"/f_0096.png "$tmp"/f_0120.png "$tmp"/f_0144.png "$tmp"/f_0192.png \
    --mosaic:pad=4 4x2 -d uint8 -o docs/animation.png
# A user's rock: an OBJ with no UVs and no maps (docs/examples/user_rock.py), baked, at coverage
# 0.15, at 0.3 with a flat cavity (no bake), and at 0.3 with its bake.
python3 docs/examples/user_rock.py "$tmp/user_rock.obj" >/dev/null
"$bake" "$tmp/user_rock.obj" -o "$tmp/baked" --level 0 --high-level 2 --size 1024 --maps cavity,normal -q
oiiotool --pattern constant:color=0.5 16x16 1 -d uint8 -o "$tmp/flat_cavity.png"
for v in a:0.15:baked b:0.3:flat c:0.3:baked; do
    IFS=: read -r name cov cav <<<"$v"
    python3 docs/examples/user_rock_scene.py "$tmp" "$cov" "$cav" >"$tmp/u_$name.json"
    "$render" "$tmp/u_$name.json" -o "$tmp/u_$name.png" >/dev/null
done
oiiotool "$tmp/u_a.png" "$tmp/u_b.png" "$tmp/u_c.png" --mosaic 3x1 -d uint8 -o docs/user-rock.png
if [[ "${1:-}" != "--no-video" ]]; then
    "$render" "$scene" -o "$tmp/v_%04d.png" --frames 0:192:2 --size 480x270 --video docs/default-animation.mp4 >/dev/null
fi
git status --short docs
tools/web-pictures.sh  # the web page's pictures
