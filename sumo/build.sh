#!/usr/bin/env bash
# Rebuilds the shipped scenarios with real SUMO: OUTDIR/maps/NAME.net.xml and
# OUTDIR/traces/NAME.fcd.xml (grid: traces/grid.fcd.xml.gz) for NAME in intersection, grid,
# curved. OUTDIR defaults to the crate root (the committed files).
#
#   bash sumo/build.sh [OUTDIR]
#
# SUMO comes from the virtualenv $COOPNAV_VENV, else `.venv` in the crate root (.ci/install.sh
# makes it; the version is pinned in sumo/requirements.txt and checked here). Every random choice
# has a fixed seed, so two runs give the same files except SUMO's `<!-- generated on ... -->`
# header comment (timestamp and options); sumo/check.sh compares without it.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
outdir="${1:-$root}"
venv="${COOPNAV_VENV:-$root/.venv}"

die() {
  echo "sumo/build.sh: error: $*" >&2
  exit 1
}

[ -x "$venv/bin/sumo" ] || die "no SUMO in virtualenv $venv (run .ci/install.sh, or set COOPNAV_VENV)"
want="$(sed -n 's/^eclipse-sumo==//p' "$here/requirements.txt")"
[ -n "$want" ] || die "sumo/requirements.txt does not pin eclipse-sumo==VERSION"
have="$("$venv/bin/sumo" --version | sed -n '1s/.* \([0-9][0-9.]*\)$/\1/p')"
[ "$have" = "$want" ] || die "SUMO in $venv is '$have', sumo/requirements.txt pins $want"

export PATH="$venv/bin:$PATH"
SUMO_HOME="$("$venv/bin/python" -c 'import sumo; print(sumo.SUMO_HOME)')"
export SUMO_HOME
py="$venv/bin/python"

# Everything is built in a staging directory (relative paths only, so SUMO's header comments
# name no directory of this machine), then moved into OUTDIR at the end.
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
cp "$here"/intersection/* "$here"/grid/* "$here"/curved/* "$stage"/
cd "$stage"

run() {
  # Runs a SUMO tool quietly; shows its output only when it fails.
  local log="$stage/log.txt"
  if ! "$@" >"$log" 2>&1; then
    cat "$log" >&2
    die "failed: $*"
  fi
}

echo "sumo/build.sh: intersection"
run netconvert -c intersection.netccfg -o intersection.net.xml
run sumo -c intersection.sumocfg

echo "sumo/build.sh: grid"
run netgenerate -c grid.netgcfg -o grid.net.xml
# About 200 vehicles: one trip every 1.5 s over 0-300 s between random edges at least 300 m
# apart (straight line), routed and validated by duarouter; fixed seed.
run "$py" "$SUMO_HOME/tools/randomTrips.py" -n grid.net.xml -o grid.trips.xml -r grid.rou.xml \
  --seed 42 --begin 0 --end 300 --period 1.5 --min-distance 300 --validate \
  --additional-files grid.vtype.xml \
  --trip-attributes 'type="car" departLane="best" departSpeed="max"'
run sumo -c grid.sumocfg
gzip -n -9 grid.fcd.xml

echo "sumo/build.sh: curved"
run netconvert -c curved.netccfg -o curved.net.xml
run sumo -c curved.sumocfg

mkdir -p "$outdir/maps" "$outdir/traces"
for f in intersection.net.xml grid.net.xml curved.net.xml; do
  mv -f "$f" "$outdir/maps/$f"
done
for f in intersection.fcd.xml grid.fcd.xml.gz curved.fcd.xml; do
  mv -f "$f" "$outdir/traces/$f"
done
echo "sumo/build.sh: wrote $outdir/maps and $outdir/traces with SUMO $have"
