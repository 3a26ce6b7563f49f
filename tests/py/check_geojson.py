#!/usr/bin/env python3
"""Independent check of coopnav's tracks.geojson (RFC 7946), with Python's json module only.

For every file given: it parses as JSON; it is a FeatureCollection of Features, each with a
`properties.kind` of lane, estimate or truth and a Point or LineString geometry (a LineString
of two or more positions); every position is [longitude, latitude] with longitude in
[-180, 180] and latitude in [-90, 90], no third value, and no `crs` member (RFC 7946 removed
it). With --near LON,LAT,KM every position must also lie within KM kilometres of that point
(a swapped lon/lat order fails this). Prints one summary line per file; exits 1 on failure.

Usage: check_geojson.py [--near=LON,LAT,KM] FILE...  (with `=`: a negative longitude is not an option)
"""
import argparse
import json
import math
import sys


def fail(path, msg):
    print(f"FAIL {path}: {msg}")
    sys.exit(1)


def check(path, near):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    if doc.get("type") != "FeatureCollection" or not isinstance(doc.get("features"), list):
        fail(path, "not a FeatureCollection with a features array")
    if "crs" in doc:
        fail(path, "crs member (not RFC 7946)")
    kinds = {}
    for i, feat in enumerate(doc["features"]):
        if feat.get("type") != "Feature":
            fail(path, f"feature {i}: type {feat.get('type')!r}")
        kind = feat.get("properties", {}).get("kind")
        if kind not in ("lane", "estimate", "truth"):
            fail(path, f"feature {i}: kind {kind!r}")
        kinds[kind] = kinds.get(kind, 0) + 1
        g = feat.get("geometry") or {}
        if g.get("type") == "Point":
            positions = [g.get("coordinates")]
        elif g.get("type") == "LineString":
            positions = g.get("coordinates")
            if not isinstance(positions, list) or len(positions) < 2:
                fail(path, f"feature {i}: LineString with fewer than two positions")
        else:
            fail(path, f"feature {i}: geometry type {g.get('type')!r}")
        for p in positions:
            if not (isinstance(p, list) and len(p) == 2 and all(isinstance(v, (int, float)) for v in p)):
                fail(path, f"feature {i}: position {p!r} is not [lon, lat]")
            lon, lat = p
            if not (-180 <= lon <= 180 and -90 <= lat <= 90):
                fail(path, f"feature {i}: position {p!r} out of range")
            if near is not None:
                lon0, lat0, km = near
                dx = math.radians(lon - lon0) * math.cos(math.radians(lat0)) * 6371.0
                dy = math.radians(lat - lat0) * 6371.0
                if math.hypot(dx, dy) > km:
                    fail(path, f"feature {i}: position {p!r} is more than {km} km from {lon0},{lat0}")
    summary = ", ".join(f"{k}={v}" for k, v in sorted(kinds.items()))
    print(f"OK {path}: {len(doc['features'])} features ({summary})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--near", help="LON,LAT,KM every position must lie within")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    near = tuple(float(v) for v in args.near.split(",")) if args.near else None
    for path in args.files:
        try:
            check(path, near)
        except ValueError as e:
            fail(path, f"not JSON: {e}")


if __name__ == "__main__":
    main()
