#!/usr/bin/env bash
# Regenerates the scenarios with real SUMO (sumo/build.sh into a temporary directory) and
# checks that every committed map and trace equals what SUMO builds now, after dropping SUMO's
# `<!-- generated on ... -->` header comments (timestamp and options) and decompressing .gz.
# Exits 1 with the differing files named (and the first differing lines) otherwise.
#
#   bash sumo/check.sh            (SUMO from $COOPNAV_VENV, else .venv in the crate root)
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
files=(
  maps/intersection.net.xml maps/grid.net.xml maps/curved.net.xml maps/multilane.net.xml
  maps/skewed.net.xml maps/motorway.net.xml maps/motorway.poly.xml maps/city.net.xml
  traces/intersection.fcd.xml traces/grid.fcd.xml.gz traces/curved.fcd.xml
  traces/multilane.fcd.xml.gz traces/skewed.fcd.xml.gz traces/motorway.fcd.xml.gz
  traces/city.fcd.xml.gz
)

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
bash "$here/build.sh" "$tmp/out" >/dev/null

# The file's text without SUMO's header comments (there may be several: one per tool).
body() {
  case "$1" in
    *.gz) gzip -dc "$1" ;;
    *) cat "$1" ;;
  esac | sed '/^<!-- generated on /,/^-->$/d'
}

bad=0
for f in "${files[@]}"; do
  if [ ! -f "$root/$f" ]; then
    echo "sumo/check.sh: $f is missing from the checkout (run: bash sumo/build.sh)" >&2
    bad=1
    continue
  fi
  [ -f "$tmp/out/$f" ] || { echo "sumo/check.sh: sumo/build.sh did not write $f" >&2; exit 1; }
  body "$root/$f" >"$tmp/committed"
  body "$tmp/out/$f" >"$tmp/rebuilt"
  if ! cmp -s "$tmp/committed" "$tmp/rebuilt"; then
    echo "sumo/check.sh: $f differs from what SUMO builds now (first differences, < committed, > rebuilt):" >&2
    diff "$tmp/committed" "$tmp/rebuilt" | head -n 12 >&2 || true
    bad=1
  fi
done
if [ "$bad" -ne 0 ]; then
  echo "sumo/check.sh: FAILED: the committed scenarios do not match their sources; rebuild with 'bash sumo/build.sh' and commit maps/ and traces/" >&2
  exit 1
fi
echo "sumo/check.sh: ok: ${#files[@]} files match a fresh SUMO build"
