#!/usr/bin/env bash
# Writes docs/cli-reference.md: every subcommand's --help (its flags with units
# and defaults), as the build prints it, so that the reference cannot drift
# from the program.
#   scripts/dev/cli-reference.sh          (needs a build: scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
elevsim=${ELEVSIM:-$PWD/build/bin/elevsim}
out=docs/cli-reference.md
tmp=$(mktemp "$out.XXXXXX")
trap 'rm -f "$tmp"' EXIT
{
  echo "# Every subcommand's flags"
  echo
  echo "Printed by \`elevsim SUBCOMMAND --help\` and written here by \`scripts/dev/cli-reference.sh\`"
  echo "($("$elevsim" --version)). The common parts (rails, exit statuses, where results go) are in [cli.md](cli.md)."
  for sub in run compare benchmark trip render identify crosscheck ride sweep sweep-merge; do
    echo
    echo "## elevsim $sub"
    echo
    echo '```'
    "$elevsim" "$sub" --help | sed "s|^Usage: .*elevsim |Usage: elevsim |"
    echo '```'
  done
} > "$tmp"
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out"
