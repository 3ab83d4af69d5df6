#!/usr/bin/env bash
# Formats every C++ source of deroa with the checked-in .clang-format (clang-format 14), or with
# --check only says which files differ and fails (what tools/test.sh runs).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-fix}
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "$mode" = "--check" ]; then
  clang-format --dry-run --Werror "${files[@]}"
  echo "format: ${#files[@]} files as .clang-format wants them"
else
  clang-format -i "${files[@]}"
fi
