"""Reads a RINEX OBS and NAV file with georinex and dumps what coopnav's tests compare as JSON.

Usage: python -W ignore georinex_dump.py OBS NAV OUT.json
obs: one row per (epoch, satellite) with a C1C value: t_unix_s (GPS scale), sv, C1C, D1C, S1C.
nav: one row per ephemeris with every variable georinex reads; alpha, beta from the header.
"""
import json
import math
import sys

import georinex as gr
import numpy as np


def num(v):
    v = float(v)
    return None if math.isnan(v) else v


def main():
    obs_path, nav_path, out_path = sys.argv[1:4]
    obs = gr.load(obs_path)
    rows = []
    times = obs.time.values.astype("datetime64[ns]").astype(np.int64) / 1e9
    for i, t in enumerate(times):
        for sv in obs.sv.values:
            c = num(obs["C1C"].values[i, list(obs.sv.values).index(sv)])
            if c is None:
                continue
            r = {"t_unix_s": float(t), "sv": str(sv), "C1C": c}
            for name in ("D1C", "S1C"):
                if name in obs:
                    r[name] = num(obs[name].sel(time=obs.time.values[i], sv=sv).values)
            rows.append(r)
    nav = gr.load(nav_path)
    ephs = []
    for sv in nav.sv.values:
        sub = nav.sel(sv=sv)
        for j in range(sub.time.size):
            rec = {"sv": str(sv)}
            ok = False
            for var in sub.data_vars:
                val = num(sub[var].values[j])
                rec[var] = val
                ok = ok or val is not None
            if ok and rec.get("sqrtA") is not None:
                ephs.append(rec)
    hdr = gr.rinexheader(nav_path)
    ion = hdr.get("IONOSPHERIC CORR", {})
    out = {
        "obs": rows,
        "nav": ephs,
        "alpha": [float(x) for x in ion.get("GPSA", [])],
        "beta": [float(x) for x in ion.get("GPSB", [])],
    }
    with open(out_path, "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
