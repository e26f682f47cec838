#!/usr/bin/env python3
"""A level with every file path made absolute, so that a copy of it can live in any folder
(tests and scripts write modified copies of the bundled level into scratch folders).

    python3 tools/level_paths.py SRC.json DEST.json          # the copy, paths absolute
    from level_paths import load_absolute; d = load_absolute("content/scenes/default.json")
"""
import json
import os
import sys

PATH_KEYS = {"mesh", "heightmap", "density_mask", "path"}


def absolute(node, base):
    """Every path in a scene document (asset meshes, texture slots, masks, heightmaps, legacy
    deposit textures) joined onto `base` unless it is already absolute."""
    fix = lambda p: p if os.path.isabs(p) else os.path.normpath(os.path.join(base, p))  # noqa: E731
    if isinstance(node, dict):
        out = {}
        for k, v in node.items():
            if isinstance(v, str) and k in PATH_KEYS:
                out[k] = fix(v)
            elif k in ("textures", "deposit_textures") and isinstance(v, dict):
                out[k] = {s: fix(p) if isinstance(p, str) else p for s, p in v.items()}
            else:
                out[k] = absolute(v, base)
        return out
    if isinstance(node, list):
        return [absolute(v, base) for v in node]
    return node


def load_absolute(path):
    """The scene file at `path` as a dict, its paths absolute."""
    return absolute(json.load(open(path)), os.path.dirname(os.path.abspath(path)))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: tools/level_paths.py SRC.json DEST.json")
    json.dump(load_absolute(sys.argv[1]), open(sys.argv[2], "w"), indent=1)
