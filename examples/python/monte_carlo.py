#!/usr/bin/env python3
"""Monte Carlo of rack mass and CM offset: the worst 1/3-octave band ratio.

Draws N racks around the baseline (mass uniform within +-10 %; CM offset: each
component normal, standard deviation 1 in, moving the CM inside the rack, so
the umbilical's attachment point measured from the CM moves by -offset), runs
each (threads: the runs release the GIL), analyses the rack CM's specific
force against the ISS requirement and plots the histogram of the worst band
ratio (band RMS / requirement; above 1 the rack fails) to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/monte_carlo.py --samples 40 -o monte_carlo.png

Options: --scenario (default scenarios/baseline_aris.yaml), --samples,
--duration [s], --seed, --jobs, -o PNG.  ARISIM_EXAMPLE_QUICK=1 makes it short.
"""
import argparse
import os
from concurrent.futures import ThreadPoolExecutor

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import arisim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
QUICK = bool(os.environ.get("ARISIM_EXAMPLE_QUICK"))

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "baseline_aris.yaml"))
ap.add_argument("--samples", type=int, default=3 if QUICK else 40)
ap.add_argument("--duration", type=float, default=10.0 if QUICK else 100.0, help="run length [s]")
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
ap.add_argument("-o", "--output", default="monte_carlo.png")
a = ap.parse_args()

base = arisim.Scenario.load(a.scenario)
nominal = base.resolved()
mass0 = nominal["racks"][0]["mass"]                      # [kg]
point0 = np.array(nominal["umbilicals"][0]["point"])     # [m] from the rack CM, rack axes
rng = np.random.default_rng(a.seed)
masses = mass0 * rng.uniform(0.9, 1.1, a.samples)        # [kg]
offsets = rng.normal(0.0, 0.0254, (a.samples, 3))        # [m]


def one(i):
    sc = base.copy()
    sc.set("racks[0].mass", "%.17g kg" % masses[i])
    p = point0 - offsets[i]
    sc.set("umbilicals[0].point", "[%.17g m, %.17g m, %.17g m]" % tuple(p))
    r = arisim.run(sc, duration=a.duration, notice=None)
    s = arisim.analyze(r, signal="rack/specific_force_cm")["signals"][0]
    return s["worst_ratio"], s["worst_band_hz"]


with ThreadPoolExecutor(max_workers=a.jobs) as pool:
    out = list(pool.map(one, range(a.samples)))
ratio = np.array([np.nan if w is None else w for w, _ in out])
print("%d samples of %s, %g s each: worst band ratio median %.3g, max %.3g (at %.3g Hz), %d above 1"
      % (a.samples, base.name, a.duration, np.nanmedian(ratio), np.nanmax(ratio),
         out[int(np.nanargmax(ratio))][1], int(np.sum(ratio > 1))))

fig, ax = plt.subplots(figsize=(6, 4))
ax.hist(ratio[np.isfinite(ratio)], bins=max(5, a.samples // 4), color="tab:blue", edgecolor="k")
ax.axvline(1.0, color="r", ls="--", label="requirement")
ax.set_xlabel("worst 1/3-octave band RMS / ISS requirement [-]")
ax.set_ylabel("racks")
ax.set_title("%s: mass +-10 %%, CM offset 1 in (1 sigma), %d samples" % (base.name, a.samples), fontsize=9)
ax.legend()
fig.tight_layout()
fig.savefig(a.output, dpi=120)
print("wrote", a.output)
