#!/usr/bin/env python3
"""Independent check of coopnav's MCAP files.

For every file given:
  * reads it with the PyPI `mcap` reader, CRCs validated;
  * validates every message against the JSON schema embedded in its channel's schema record
    (jsonschema, draft 2020-12), after checking the schema itself;
  * checks that each message's `timestamp` equals its log time (UTC nanoseconds), that log times
    never decrease per channel, and that the required topics are present;
  * where the GNSS diagnostics topics are present, checks that they agree: one
    `/diagnostics/dop` per `/diagnostics/satellites` message at the same log time, whose counts
    are those of its satellites' statuses, a satellite `used` exactly when its used share is at
    least 1/2, and DOPs present exactly when four or more satellites are used;
  * runs `pymcap-cli doctor FILE` (from the same virtualenv) and requires a clean exit.

Usage: check_mcap.py [--require TOPIC]... FILE...
Prints one summary line per file; exits 1 on the first failed file, with the reason.
"""
import argparse
import json
import os
import subprocess
import sys

import jsonschema
from mcap.reader import make_reader

DEFAULT_REQUIRED = ["/estimate/fix", "/estimate/pose", "/tf", "/map/lanes", "/estimate/state"]
EXPECTED_SCHEMA = {
    "/estimate/fix": "foxglove.LocationFix",
    "/truth/fix": "foxglove.LocationFix",
    "/estimate/pose": "foxglove.PoseInFrame",
    "/tf": "foxglove.FrameTransform",
    "/map/lanes": "foxglove.SceneUpdate",
    "/estimate/state": "coopnav.VehicleState",
    "/estimate/common_bias": "coopnav.CommonBias",
    "/estimate/error": "coopnav.EstimateError",
    "/diagnostics/satellites": "coopnav.SatelliteDiagnostics",
    "/diagnostics/dop": "coopnav.Dop",
}


def fail(path, msg):
    print(f"FAIL {path}: {msg}")
    sys.exit(1)


def timestamps(msg):
    """Every `timestamp` object in a message (top level and inside scene entities)."""
    out = []
    if isinstance(msg.get("timestamp"), dict):
        out.append(msg["timestamp"])
    for e in msg.get("entities", []):
        if isinstance(e.get("timestamp"), dict):
            out.append(e["timestamp"])
    return out


def check_file(path, required, pymcap_cli):
    validators = {}
    counts = {}
    last_time = {}
    sat_msgs = {}
    dop_msgs = {}
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        if summary is None or summary.statistics is None:
            fail(path, "no summary section with statistics")
        n = 0
        for schema, channel, message in reader.iter_messages():
            n += 1
            topic = channel.topic
            if schema is None:
                fail(path, f"channel {topic} has no schema")
            if schema.encoding != "jsonschema" or channel.message_encoding != "json":
                fail(path, f"channel {topic}: encodings {schema.encoding}/{channel.message_encoding}")
            want = EXPECTED_SCHEMA.get(topic)
            if want is not None and schema.name != want:
                fail(path, f"channel {topic} has schema {schema.name}, expected {want}")
            v = validators.get(schema.id)
            if v is None:
                s = json.loads(schema.data)
                jsonschema.Draft202012Validator.check_schema(s)
                v = jsonschema.Draft202012Validator(s)
                validators[schema.id] = v
            try:
                msg = json.loads(message.data)
            except ValueError as e:
                fail(path, f"{topic} message {message.sequence}: not JSON: {e}")
            errors = sorted(v.iter_errors(msg), key=lambda e: list(e.path))
            if errors:
                e = errors[0]
                fail(path, f"{topic} message {message.sequence}: {e.message} at {list(e.path)}")
            for ts in timestamps(msg):
                t = ts["sec"] * 1_000_000_000 + ts["nsec"]
                if t != message.log_time:
                    fail(path, f"{topic} message {message.sequence}: timestamp {t} != log time {message.log_time}")
            if message.log_time < last_time.get(topic, 0):
                fail(path, f"{topic}: log time decreases at message {message.sequence}")
            last_time[topic] = message.log_time
            if topic == "/estimate/fix" and msg["position_covariance_type"] != 3:
                fail(path, "/estimate/fix covariance type is not KNOWN (3)")
            if topic == "/diagnostics/satellites":
                for s in msg["satellites"]:
                    if (s["status"] == "used") != (s["used_share"] >= 0.5 and s["status"] != "masked"):
                        fail(path, f"{topic} message {message.sequence}: {s['sat']} is {s['status']} with used share {s['used_share']}")
                sat_msgs[message.log_time] = msg
            if topic == "/diagnostics/dop":
                dop_msgs[message.log_time] = msg
            counts[topic] = counts.get(topic, 0) + 1
        if n != summary.statistics.message_count:
            fail(path, f"read {n} messages, statistics say {summary.statistics.message_count}")
    for t in required:
        if counts.get(t, 0) == 0:
            fail(path, f"required topic {t} has no messages")
    if set(sat_msgs) != set(dop_msgs):
        fail(path, "/diagnostics/satellites and /diagnostics/dop are not at the same log times")
    for t, d in dop_msgs.items():
        status = [s["status"] for s in sat_msgs[t]["satellites"]]
        want = (len(status), status.count("used"), status.count("rejected"), status.count("masked"))
        got = (d["sats_in_view"], d["sats_used"], d["sats_rejected"], d["sats_masked"])
        if want != got:
            fail(path, f"/diagnostics/dop at {t}: counts {got}, its satellites say {want}")
        if (d["hdop"] is not None) != (want[1] >= 4):
            fail(path, f"/diagnostics/dop at {t}: hdop {d['hdop']} with {want[1]} satellites used")
    if counts.get("/map/lanes", 0) != 1:
        fail(path, f"/map/lanes has {counts.get('/map/lanes', 0)} messages, expected 1")
    doctor = subprocess.run([pymcap_cli, "doctor", path], capture_output=True, text=True)
    if doctor.returncode != 0:
        fail(path, f"pymcap-cli doctor exit {doctor.returncode}: {doctor.stdout.strip()} {doctor.stderr.strip()}")
    topics = ", ".join(f"{t}={c}" for t, c in sorted(counts.items()))
    print(f"OK {path}: {n} messages ({topics}); doctor clean")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--require", action="append", default=[], help="topic that must have messages")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    pymcap_cli = os.path.join(os.path.dirname(sys.executable), "pymcap-cli")
    if not os.path.exists(pymcap_cli):
        print(f"FAIL: {pymcap_cli} not found (pip install pymcap-cli)")
        sys.exit(1)
    for path in args.files:
        try:
            check_file(path, DEFAULT_REQUIRED + args.require, pymcap_cli)
        except Exception as e:  # reader errors: CRC mismatch, bad compression, truncation
            fail(path, f"{type(e).__name__}: {e}")


if __name__ == "__main__":
    main()
