#!/usr/bin/env python3
"""Compare two sine-dwell results of the same command, number by number.

Usage: compare_dwell_json.py A.json B.json [tolerance]
A and B are both `arisim rme --json` or both `arisim freqresp --method sine --json`.
rme: every band value of every model column (thesis_db, full_db, amplitude_*_db) and
axis; the difference in dB and as a relative difference of the linear magnitude,
10^(|dB_B - dB_A| / 20) - 1.  freqresp: every frequency's magnitude (relative) and
phase (its difference in radians, which is the relative difference of the complex
response to first order).  Prints the largest; exit status 1 when it exceeds the
tolerance (default 1e-6, relative).
"""
import json
import math
import sys


def rme_values(j):
    out = {}
    for b in j["bands"]:
        for key, per_axis in b.items():
            if not key.endswith("_db") or key == "flight_db" or not isinstance(per_axis, dict):
                continue
            for axis, v in per_axis.items():
                if v is not None:
                    out["band %d %s %s" % (b["band"], key, axis)] = ("db", v)
    return out


def freqresp_values(j):
    out = {}
    for i, f in enumerate(j["frequency_hz"]):
        out["%.6g Hz magnitude" % f] = ("mag", j["magnitude"][i])
        out["%.6g Hz phase" % f] = ("rad", math.radians(j["phase_deg"][i]))
    return out


def values(j):
    return rme_values(j) if "bands" in j else freqresp_values(j)


def relative(kind, a, b):
    if kind == "db":
        return 10.0 ** (abs(b - a) / 20.0) - 1.0
    if kind == "mag":
        return abs(b - a) / abs(a)
    return abs(b - a)  # phase [rad]


def main():
    a = values(json.load(open(sys.argv[1])))
    b = values(json.load(open(sys.argv[2])))
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-6
    worst, worst_key, worst_db = 0.0, "", 0.0
    for k, (kind, va) in a.items():
        if k not in b:
            print("missing in B: " + k)
            return 1
        r = relative(kind, va, b[k][1])
        if r > worst:
            worst, worst_key = r, k
        if kind == "db":
            worst_db = max(worst_db, abs(b[k][1] - va))
    print("%d numbers compared; largest relative difference %.3e (%s)%s" %
          (len(a), worst, worst_key, "; largest |dB difference| %.3e dB" % worst_db if worst_db else ""))
    return 0 if worst <= tol else 1


if __name__ == "__main__":
    sys.exit(main())
