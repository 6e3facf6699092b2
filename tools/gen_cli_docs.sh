#!/usr/bin/env bash
# Regenerate docs/cli.md from the commands' own --help (run through `make cli-docs`).
set -euo pipefail
cd "$(dirname "$0")/.."
prtkit=.venv/bin/prtkit
out=docs/cli.md
tmp=$(mktemp)
{
echo "# The \`prtkit\` command line"
echo
echo "Every command prints this help with \`--help\`. Errors in arguments or input files end with one line,"
echo "\`prtkit: error: ...\`, naming the file or option, and exit code 2; unexpected failures exit 1. Outputs are"
echo "written to a temporary file and renamed, so a failed command never leaves a half-written file. Long work"
echo "shows a progress bar on stderr (\`PRTKIT_PROGRESS=0\` hides it); \`PRTKIT_THREADS\` caps the worker threads."
echo
echo "This page is generated from the commands' own help (\`make cli-docs\`)."
for c in "" "demo" "sh" "sh project" "sh preview" "sh light" "bake" "render" "info" "compress" "view" "export"; do
  echo; echo "## \`prtkit${c:+ $c}\`"; echo; echo '```text'
  # shellcheck disable=SC2086
  COLUMNS=110 $prtkit $c --help
  echo '```'
done
} > "$tmp"
mv "$tmp" "$out"
echo "wrote $out"
