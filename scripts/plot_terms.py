#!/usr/bin/python3
"""Term-significance chart from `arisim terms SCENARIO --json`.

One bar group per term, one bar per 1/3-octave band: the band RMS of the
vibratory difference (term off minus all terms on) as a fraction of the
requirement, log scale.  Usage:
    build/arisim terms scenarios/rotating_disturber.yaml --json > terms.json
    /usr/bin/python3 scripts/plot_terms.py terms.json terms.png [--signal /rack/specific_force_cm]
"""
import argparse
import json

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json_file")
    ap.add_argument("png")
    ap.add_argument("--signal", default=None, help="signal path (default: the first in the file)")
    ap.add_argument("--bands", type=int, default=8, help="how many of the highest bands to show per term")
    a = ap.parse_args()
    with open(a.json_file) as f:
        study = json.load(f)
    rows = study["terms"]
    signal = a.signal or rows[0]["signal"]
    rows = [r for r in rows if r["signal"] == signal]
    centers = sorted({c for r in rows for c in r["band_center_hz"]})
    # the bands where any term comes closest to the requirement
    worst = {c: max((r["band_ratio"][r["band_center_hz"].index(c)] for r in rows if c in r["band_center_hz"]), default=0)
             for c in centers}
    shown = sorted(sorted(centers, key=lambda c: -worst[c])[: a.bands])
    fig, ax = plt.subplots(figsize=(11, 5))
    width = 0.8 / max(1, len(shown))
    cmap = plt.get_cmap("viridis")
    for j, c in enumerate(shown):
        vals = []
        for r in rows:
            v = r["band_ratio"][r["band_center_hz"].index(c)] if c in r["band_center_hz"] else 0.0
            vals.append(max(v, 1e-12))
        ax.bar(np.arange(len(rows)) + (j - len(shown) / 2 + 0.5) * width, vals, width,
               color=cmap(j / max(1, len(shown) - 1)), label=f"{c:.3g} Hz")
    ax.set_yscale("log")
    ax.set_xticks(np.arange(len(rows)))
    ax.set_xticklabels([r["name"] for r in rows], rotation=25, ha="right")
    ax.axhline(1.0, color="r", lw=1, ls="--")
    ax.set_ylabel(f"band RMS of the difference / {study.get('requirement', 'iss')} requirement")
    ax.set_title(f"Term significance, {signal} (first {study.get('discard_s', 0)} s discarded)")
    ax.legend(ncol=4, fontsize=8, title="1/3-octave band")
    ax.grid(True, which="both", axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
