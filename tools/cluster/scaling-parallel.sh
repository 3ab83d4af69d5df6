#!/usr/bin/env bash
# The scaling experiment (or any other) on one machine or a few, as SHARDS shards run by GNU
# parallel, then merged: the same runs.csv and table.md as one `deroa experiment` run.
#   tools/cluster/scaling-parallel.sh MAP CONFIG OUT SHARDS [more `deroa experiment` options]
# Environment: DEROA (the binary, default `deroa` on PATH), KIND (default scaling), JOBS (shards
# at once, default the number of cores), PARALLEL_ARGS (more GNU parallel options, e.g.
# "--sshloginfile nodes.txt" to spread the shards over machines that share OUT).
set -euo pipefail
if [[ $# -lt 4 ]]; then
  echo "usage: $0 MAP CONFIG OUT SHARDS [deroa experiment options...]" >&2
  exit 2
fi
map=$1 config=$2 out=$3 shards=$4
shift 4
deroa=${DEROA:-deroa}
kind=${KIND:-scaling}
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: SHARDS must be a whole number >= 1, found '$shards'" >&2
  exit 2
fi
command -v parallel > /dev/null || { echo "$0: GNU parallel is not installed (apt-get install parallel)" >&2; exit 1; }
if [[ -e $out ]]; then
  echo "$0: $out exists: choose a new output folder" >&2
  exit 1
fi
parts="$out.shards"
mkdir -p "$parts"
# shellcheck disable=SC2086
seq 0 $((shards - 1)) | parallel --halt now,fail=1 -j "${JOBS:-0}" ${PARALLEL_ARGS:-} \
  "$deroa" --quiet experiment "$kind" --map "$map" --config "$config" --jobs 1 \
  --shard "{}/$shards" --out "$parts/shard-{}" "$@"
"$deroa" experiment merge --out "$out" "$parts"/shard-*
rm -rf "$parts"
