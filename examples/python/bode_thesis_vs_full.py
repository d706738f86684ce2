#!/usr/bin/env python3
"""Closed-loop Bode comparison: the thesis model against the full model.

The rack's ARIS loop closed, station acceleration x -> rack CM specific force
x, from the thesis's linear rigid-rack model and from the full Simbody model
linearised about its equilibrium; magnitude and phase on one figure (PNG), and
the largest difference between the two in dB.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/bode_thesis_vs_full.py -o bode.png

Options: --scenario (default scenarios/baseline_aris.yaml), --input, --output,
--fmin/--fmax [Hz], --points, -o PNG.  ARISIM_EXAMPLE_QUICK=1 uses fewer points.
"""
import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import arisim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
QUICK = bool(os.environ.get("ARISIM_EXAMPLE_QUICK"))

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "baseline_aris.yaml"))
ap.add_argument("--input", default="station.accel.x")
ap.add_argument("--output", default="rack.accel.x")
ap.add_argument("--fmin", type=float, default=1e-3)
ap.add_argument("--fmax", type=float, default=10.0)
ap.add_argument("--points", type=int, default=20 if QUICK else 300)
ap.add_argument("-o", "--png", default="bode_thesis_vs_full.png")
a = ap.parse_args()

sc = arisim.Scenario.load(a.scenario)
h = {m: arisim.freqresp(sc, a.input, a.output, fmin=a.fmin, fmax=a.fmax, points=a.points, model=m, closed_loop=True)
     for m in ("thesis", "full")}
for m, r in h.items():
    print("%-6s %s loop, rack %s: %s" % (m, r["loop"], r["rack"], r["description"]))
diff = h["full"]["magnitude_db"] - h["thesis"]["magnitude_db"]
k = int(np.argmax(np.abs(diff)))
print("largest |full - thesis| = %.4f dB at %.4g Hz (%s -> %s, %s)"
      % (abs(diff[k]), h["full"]["frequency_hz"][k], a.input, a.output, h["full"]["units"]))

fig, (am, ap_) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
for m, style in (("thesis", "-"), ("full", "--")):
    r = h[m]
    am.semilogx(r["frequency_hz"], r["magnitude_db"], style, label="%s (%s)" % (m, r["model"]))
    ap_.semilogx(r["frequency_hz"], r["phase_deg"], style, label=m)
am.set_ylabel("|H| [dB of %s]" % h["full"]["units"])
am.set_title("%s: %s -> %s, closed loop" % (sc.name, a.input, a.output))
am.grid(True, which="both", alpha=0.3)
am.legend()
ap_.set_ylabel("phase [deg]")
ap_.set_xlabel("frequency [Hz]")
ap_.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(a.png, dpi=120)
print("wrote", a.png)
