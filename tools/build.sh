#!/usr/bin/env bash
# Configures and builds deroa (Release) into build/ (or $DEROA_BUILD_DIR). Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${DEROA_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
echo "build: $build_dir/tools/deroa/deroa"
