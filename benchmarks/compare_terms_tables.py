#!/usr/bin/env python3
"""Compare two `arisim terms --json` tables entry by entry (micro-g fields).

Usage: compare_terms_tables.py A.json B.json [floor_ug]
Prints, for every micro-g entry (peak, rms, quasi-steady, vibratory peak and
RMS, and their per-axis values) whose magnitude in A is above floor_ug
(default 1e-8 ug), the relative difference |B - A| / |A|, and the largest.
Exit status 1 when the largest exceeds 1e-3.
"""
import json
import sys

FIELDS = ["peak_ug", "rms_ug", "quasi_steady_ug", "vibratory_peak_ug", "vibratory_rms_ug"]
AXES = ["peak_axes_ug", "rms_axes_ug", "quasi_steady_axes_ug", "vibratory_peak_axes_ug", "vibratory_rms_axes_ug"]


def entries(table):
    out = {}
    for row in table["terms"]:
        key = row["name"] + " " + row["signal"]
        for f in FIELDS:
            out[key + " " + f] = row[f]
        for f in AXES:
            for i, v in enumerate(row[f]):
                out[key + " " + f + "[" + "xyz"[i] + "]"] = v
    return out


def main():
    a = entries(json.load(open(sys.argv[1])))
    b = entries(json.load(open(sys.argv[2])))
    floor = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-8
    worst, worst_key, n = 0.0, "", 0
    for k, va in a.items():
        if abs(va) <= floor:
            continue
        n += 1
        rel = abs(b[k] - va) / abs(va)
        if rel > worst:
            worst, worst_key = rel, k
        if rel > 1e-3:
            print("%-80s %12.5e %12.5e  rel %.2e" % (k, va, b[k], rel))
    print("%d entries above %g ug; largest relative difference %.3e (%s)" % (n, floor, worst, worst_key))
    return 1 if worst > 1e-3 else 0


if __name__ == "__main__":
    sys.exit(main())
