#!/usr/bin/env bash
# Installs every Debian 12 package Scree needs to build, test and run headless.
# Fast when everything is present (dpkg check first, apt only for what is missing).
# Usage: tools/setup.sh [--dev]   (--dev adds the fuzzing/sanitizer toolchain and xdotool, which
#                                  the editor's real-input tests drive the window with)
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build ccache git pkg-config ca-certificates
  libglfw3-dev libglm-dev libosd-dev libmeshoptimizer-dev
  libopenvdb-dev libboost-dev libboost-iostreams-dev libtbb-dev zlib1g-dev
  libopenimageio-dev openimageio-tools
  libegl-dev libgl-dev libepoxy-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libimgui-dev libstb-dev nlohmann-json3-dev libtinygltf-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth python3
  fonts-dejavu-core  # the editor's UI font (DejaVu Sans)
  ffmpeg  # scree-render --video (and its test)
  assimp-utils  # `assimp info` opens every export in the tests (a glTF reader nobody here wrote)
  chromium      # the exported web page's test (headless, WebGL 2 through SwiftShader)
)
# Node.js and npm (the glTF validator, three.js for the web page, the page's browser test): Debian's,
# unless the machine already has a node and npm of its own (NodeSource's nodejs bundles npm and
# conflicts with Debian's npm package).
command -v node >/dev/null 2>&1 || PKGS+=(nodejs)
command -v npm >/dev/null 2>&1 || PKGS+=(npm)
if [[ "${1:-}" == "--dev" ]]; then
  PKGS+=(clang-14 libclang-rt-14-dev xdotool)
fi

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} package(s): ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all packages present" >&2
fi

# The npm packages, pinned by tools/web/package-lock.json: three.js (copied into exported web
# pages), the Khronos glTF Validator and playwright-core (the tests). `npm ci` only when the lock
# changed since the last install (node_modules/.scree-lock keeps the lock it installed).
WEB="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/web"
if ! cmp -s "$WEB/package-lock.json" "$WEB/node_modules/.scree-lock" 2>/dev/null; then
  echo "setup: installing the npm packages (tools/web/package-lock.json)" >&2
  (cd "$WEB" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) \
    || { echo "setup: npm ci failed in tools/web (the npm registry must be reachable over HTTPS)" >&2; exit 1; }
  cp "$WEB/package-lock.json" "$WEB/node_modules/.scree-lock"
fi
