#!/usr/bin/env bash
# Builds deroa with its tests and runs the whole suite with ctest.
# Tests that need ../shared/data skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${DEROA_BUILD_DIR:-build}
bash tools/build.sh -DDEROA_BUILD_TESTS=ON -DDEROA_WERROR=ON "$@"
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)"
