#!/usr/bin/env python3
"""Which orbital terms matter for a rack placed where you choose?

Places the baseline rack at POSITION (its CM from the station CM, station
axes) and runs `arisim terms` on it: one run with every term and one with each
term switched off; prints each term's effect on the rack CM's specific force
in micro-g, largest first, with the worst 1/3-octave band ratio against the
ISS requirement and the thesis's verdict.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/term_significance.py --position "0 m, 10 m, 2 m"

Options: --scenario (default scenarios/baseline_passive.yaml), --position,
--duration [s] (default 200), --discard [s] (default 20), --jobs.
ARISIM_EXAMPLE_QUICK=1 makes it short (a test runs it so).
"""
import argparse
import os

import arisim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
QUICK = bool(os.environ.get("ARISIM_EXAMPLE_QUICK"))

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "baseline_passive.yaml"))
ap.add_argument("--position", default="0 m, 10 m, 2 m", help='rack CM from the station CM, station axes: "X, Y, Z UNIT" or "X m, Y m, Z m"')
ap.add_argument("--duration", type=float, default=4.0 if QUICK else 200.0, help="run length [s]")
ap.add_argument("--discard", type=float, default=0.0 if QUICK else 20.0, help="start-up transient dropped [s]")
ap.add_argument("--jobs", type=int, default=0, help="parallel runs (0: every core)")
a = ap.parse_args()

sc = arisim.Scenario.load(a.scenario)
sc.set("racks[0].position", "[%s]" % a.position)  # the same text as --set "racks[0].position=[...]"
placed = sc.resolved()["racks"][0]["position"]
print("rack %s at [%.3f, %.3f, %.3f] m from the station CM; %g s runs, %g s discarded"
      % (sc.racks[0], placed[0], placed[1], placed[2], a.duration, a.discard))

t = arisim.terms(sc, duration=a.duration, discard=a.discard, jobs=a.jobs)
rows = [r for r in t["terms"] if r["signal"].endswith("/specific_force_cm") and r["name"] != "all_terms"]
rows.sort(key=lambda r: -r["peak_ug"])
print("%-26s %12s %12s %16s %14s  %s" % ("term off", "peak [ug]", "rms [ug]", "quasi-steady [ug]", "worst band", "verdict"))
for r in rows:
    print("%-26s %12.4g %12.4g %16.4g %8.3g Hz %5.2g  %s" % (r["name"], r["peak_ug"], r["rms_ug"], r["quasi_steady_ug"],
                                                         r["worst_band_hz"], r["worst_band_ratio"], r["verdict"]))
