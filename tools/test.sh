#!/usr/bin/env bash
# The whole test suite: the format check, a Release build with warnings as errors, then the same suite built with
# clang under AddressSanitizer + UndefinedBehaviorSanitizer, then every fuzz target for
# DEROA_FUZZ_SECONDS (default 10) seconds with a fixed seed (DEROA_FUZZ_SEED, default 1).
# Tests that need ../shared/data skip when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${DEROA_BUILD_DIR:-build}
asan_dir=${DEROA_ASAN_BUILD_DIR:-build-asan}

echo "== Format (clang-format 14, .clang-format)"
bash tools/format.sh --check

echo "== Release build and tests"
DEROA_BUILD_DIR=$build_dir bash tools/build.sh -DDEROA_BUILD_TESTS=ON -DDEROA_WERROR=ON
(cd "$build_dir" && ctest --output-on-failure -j "$(nproc)")

echo "== ASan + UBSan build (clang) and tests"
DEROA_BUILD_DIR=$asan_dir bash tools/build.sh -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEROA_BUILD_TESTS=ON -DDEROA_SANITIZE=address,undefined \
  -DDEROA_FUZZ=ON
(cd "$asan_dir" && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)")

echo "== Fuzzing (${DEROA_FUZZ_SECONDS:-10} s per target)"
DEROA_FUZZ_SEED=${DEROA_FUZZ_SEED:-1} DEROA_FUZZ_BUILD_DIR=$asan_dir bash tools/fuzz.sh "${DEROA_FUZZ_SECONDS:-10}"
