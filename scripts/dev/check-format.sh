#!/usr/bin/env bash
# Checks that every C++ file in the tree is formatted as .clang-format says
# (clang-format 14, Debian 12's). Lists the files that are not and exits 1;
# `scripts/dev/check-format.sh --fix` formats them in place.
set -euo pipefail
cd "$(dirname "$0")/../.."
format=clang-format-14
command -v "$format" >/dev/null || { echo "check-format: $format is missing (scripts/install-deps.sh installs it)" >&2; exit 2; }
mapfile -t files < <(git ls-files -- '*.cc' '*.h')
if [[ ${1:-} == --fix ]]; then
  "$format" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "check-format: ${#bad[@]} file(s) differ from .clang-format (scripts/dev/check-format.sh --fix formats them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted as .clang-format says"
