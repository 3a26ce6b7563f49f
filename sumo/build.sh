#!/usr/bin/env bash
# Rebuilds the shipped scenarios with real SUMO: OUTDIR/maps/NAME.net.xml and
# OUTDIR/traces/NAME.fcd.xml[.gz] for NAME in intersection, grid, curved, multilane, skewed,
# motorway and city (traces of more than a megabyte are gzipped). OUTDIR defaults to the crate
# root (the committed files). motorway and city start from OSM-derived networks that ship with
# eclipse-sumo itself (tools/game/A10KW and tools/game/fkk_in).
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
for name in intersection grid curved multilane skewed motorway city; do
  cp "$here/$name"/* "$stage"/
done
game="$SUMO_HOME/tools/game"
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

echo "sumo/build.sh: multilane"
run netconvert -c multilane.netccfg -o multilane.net.xml
run sumo -c multilane.sumocfg
gzip -n -9 multilane.fcd.xml

echo "sumo/build.sh: skewed"
run netconvert -c skewed.netccfg -o skewed.net.xml
run sumo -c skewed.sumocfg
gzip -n -9 skewed.fcd.xml

echo "sumo/build.sh: motorway"
cp "$game/A10KW/osm.net.xml" a10kw.osm.net.xml
run netconvert -c motorway.netccfg -s a10kw.osm.net.xml -o motorway.net.xml
# Trips from the network's fringe (where the motorway leaves the map), one every 2.5 s over
# 0-120 s, at least 800 m apart, routed and validated by duarouter; fixed seed.
run "$py" "$SUMO_HOME/tools/randomTrips.py" -n motorway.net.xml -o motorway.trips.xml \
  -r motorway.rou.xml --seed 42 --begin 0 --end 120 --period 2.5 --fringe-factor max \
  --min-distance 800 --validate --additional-files motorway.vtype.xml \
  --trip-attributes 'type="car" departLane="best" departSpeed="max"'
run sumo -c motorway.sumocfg
gzip -n -9 motorway.fcd.xml
# The source's polygons (polyconvert of the same OSM extract, same netOffset): its building
# polygons are the urban emulator preset's buildings for this scenario.
cp "$game/A10KW/osm.poly.xml" motorway.poly.xml

echo "sumo/build.sh: city"
cp "$game/fkk_in/ingolstadt.net.xml.gz" ingolstadt.net.xml.gz
run netconvert -c city.netccfg -s ingolstadt.net.xml.gz -o city.net.xml
# Passenger-car trips, mostly from the fringe (factor 10), one every 2.5 s over 0-150 s, at
# least 200 m apart, routed and validated by duarouter; fixed seed.
run "$py" "$SUMO_HOME/tools/randomTrips.py" -n city.net.xml -o city.trips.xml -r city.rou.xml \
  --seed 42 --begin 0 --end 150 --period 2.5 --fringe-factor 10 --min-distance 200 --validate \
  --vclass passenger --additional-files city.vtype.xml \
  --trip-attributes 'type="car" departLane="best" departSpeed="max"'
run sumo -c city.sumocfg
gzip -n -9 city.fcd.xml

mkdir -p "$outdir/maps" "$outdir/traces"
for name in intersection grid curved multilane skewed motorway city; do
  mv -f "$name.net.xml" "$outdir/maps/$name.net.xml"
done
mv -f motorway.poly.xml "$outdir/maps/motorway.poly.xml"
for f in intersection.fcd.xml grid.fcd.xml.gz curved.fcd.xml multilane.fcd.xml.gz \
  skewed.fcd.xml.gz motorway.fcd.xml.gz city.fcd.xml.gz; do
  mv -f "$f" "$outdir/traces/$f"
done
echo "sumo/build.sh: wrote $outdir/maps and $outdir/traces with SUMO $have"
