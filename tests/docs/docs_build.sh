#!/usr/bin/env bash
# The docs_build test: tests/docs/docs_build.sh BRAVER_BINARY SOURCE_DIR
# Copies the site's sources (mkdocs.yml, docs/, CHANGELOG.md) into a temporary folder, generates
# the command reference there from BRAVER_BINARY's --help, and builds the site with
# `mkdocs build --strict` into that folder; then checks every relative link of README.md.
set -euo pipefail
bin="$1"; src="$2"
command -v mkdocs >/dev/null || { echo "docs_build: mkdocs is not installed (scripts/setup --test installs it)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp -r "$src/mkdocs.yml" "$src/docs" "$src/CHANGELOG.md" "$tmp/"
rm -f "$tmp/docs/reference/commands.md"
"$src/scripts/gen-cli-docs" "$bin" "$tmp/docs/reference/commands.md"
cd "$tmp"
# --strict turns every warning (a link to a missing page or anchor-less file, a nav entry without
# its page) into a failure; mkdocs prints what it was.
mkdocs build --strict --site-dir "$tmp/site" 2>&1 | tee "$tmp/mkdocs.log"
status=${PIPESTATUS[0]}
if [[ $status -ne 0 ]]; then
  echo "docs_build: mkdocs build --strict failed (status $status)" >&2
  exit 1
fi
if grep -q "WARNING" "$tmp/mkdocs.log"; then
  echo "docs_build: mkdocs printed warnings (above)" >&2
  exit 1
fi
[[ -f "$tmp/site/index.html" && -f "$tmp/site/reference/commands.html" ]] || {
  echo "docs_build: the site lacks index.html or reference/commands.html" >&2; exit 1; }
# README.md: every relative link and image target exists in the source tree.
bad=0
while IFS= read -r target; do
  path="${target%%#*}"
  [[ -z "$path" ]] && continue
  if [[ ! -e "$src/$path" ]]; then echo "docs_build: README.md links to a missing file: $target" >&2; bad=1; fi
done < <(grep -oE '\]\([^)]+\)' "$src/README.md" | sed -E 's/^\]\(//; s/\)$//; s/ .*$//' | grep -vE '^(https?:|mailto:|#)')
[[ $bad -eq 0 ]] || exit 1
echo "docs_build: site built ($(find "$tmp/site" -name '*.html' | wc -l) pages), README links resolve"
