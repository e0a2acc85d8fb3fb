#!/usr/bin/env bash
# Set-up command 1: install the Debian packages, build Ocular, and render the embedded
# default scene (crambin, spacefill by element, ambient occlusion) to ocular.exr + ocular.png;
# `ocular` is installed on PATH (cmake --install build: /usr/local/bin).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target ocular
cmake --install build --prefix /usr/local   # /usr/local/bin/ocular: the README's bare `ocular`
/usr/local/bin/ocular render -o ocular.exr
