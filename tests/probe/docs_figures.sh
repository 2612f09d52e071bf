#!/usr/bin/env bash
# Every figure the README and docs/ show is made by a run of
# scripts/dev/readme-figures.sh: each img/NAME.png they name is in docs/img,
# is the target of one copy_figure line there, and that line's source is the
# result of a run the script knows; and docs/img holds no figure nobody shows.
#   tests/probe/docs_figures.sh SOURCE_DIR   (run by ctest: DocsFigures.Probe)
set -uo pipefail
src=${1:?usage: tests/probe/docs_figures.sh SOURCE_DIR}
script=$src/scripts/dev/readme-figures.sh
failures=0
fail() {
  echo "docs_figures: $*" >&2
  failures=$((failures + 1))
}
mapfile -t shown < <(grep -ohE 'img/[A-Za-z0-9_.-]+\.png' "$src/README.md" "$src"/docs/*.md | sed 's|^img/||' | sort -u)
mapfile -t runs < <(grep -oE '^  \[[a-z0-9-]+\]=' "$script" | sed -E 's/^  \[([a-z0-9-]+)\]=/\1/')
((${#shown[@]} > 0)) || fail "no figure found in the docs (the pattern is wrong)"
((${#runs[@]} > 0)) || fail "no run found in $script (the pattern is wrong)"
for png in "${shown[@]}"; do
  [[ -f $src/docs/img/$png ]] || fail "docs show img/$png, which docs/img does not hold"
  line=$(grep -E "^copy_figure [^ ]+ $png\$" "$script")
  if [[ -z $line ]]; then
    fail "img/$png is shown but no copy_figure line of scripts/dev/readme-figures.sh makes it"
    continue
  fi
  from=$(echo "$line" | awk '{print $2}')
  run=${from%%/*}
  printf '%s\n' "${runs[@]}" | grep -qx "$run" || fail "img/$png comes from $from, but readme-figures.sh has no run '$run'"
done
for f in "$src"/docs/img/*.png; do
  name=$(basename "$f")
  printf '%s\n' "${shown[@]}" | grep -qx "$name" || fail "docs/img/$name is shown nowhere in the README or docs/"
done
echo "docs_figures: ${#shown[@]} figures shown, $failures problem(s)"
((failures == 0))
