#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time (seconds per target, default 30), starting from
# the seed corpus in tests/fuzz/corpus. Builds the clang ASan+UBSan+fuzzer tree first if needed.
# New corpus entries and crash artifacts go under the build folder, never into the repository.
# DEROA_FUZZ_SEED fixes libFuzzer's random seed (CI uses 1, so a slower machine runs a prefix of
# the inputs a rehearsal ran); unset or 0, every campaign explores differently.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build_dir=${DEROA_FUZZ_BUILD_DIR:-build-asan}
targets=(region_yaml mission_yaml manifest geojson geotiff mission_json flown_tracks reports live_events)
if [ ! -x "$build_dir/tests/fuzz/fuzz_${targets[-1]}" ]; then
  DEROA_BUILD_DIR=$build_dir bash tools/build.sh -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEROA_SANITIZE=address,undefined -DDEROA_FUZZ=ON
fi
export ASAN_OPTIONS=detect_leaks=0  # GDAL/PROJ keep caches alive at exit
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
seed=${DEROA_FUZZ_SEED:-0}
failed=0
for t in "${targets[@]}"; do
  work="$build_dir/fuzz-corpus/$t"
  artifacts="$build_dir/fuzz-artifacts"
  mkdir -p "$work" "$artifacts"
  log="$build_dir/fuzz-$t.log"
  if "$build_dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
       -seed="$seed" -print_final_stats=1 -artifact_prefix="$artifacts/$t-" "$work" "tests/fuzz/corpus/$t" \
       >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz $t: $runs executions in ${seconds} s (seed $seed), no crash"
  else
    echo "fuzz $t: CRASH (seed $seed; see $log and $artifacts/$t-*)"
    tail -40 "$log"
    failed=1
  fi
done
exit $failed
