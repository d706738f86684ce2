#!/usr/bin/env python3
"""RME comparison plot (thesis Figs. 24-26 analogue) from `arisim rme --json`.

One panel per axis: flight data (STS-79), the thesis model, the full model
and, when present, the amplitude-dependent umbilical (describing-function
thesis model and full model), at the thesis code's band centres.

  /usr/bin/python3 scripts/plot_rme.py rme.json -o docs/figures/rme_isolation.png
"""
import argparse
import json
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def col(bands, key, axis):
    return np.array([np.nan if b.get(key, {}).get(axis) is None else b[key][axis] for b in bands], dtype=float)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("json", help="output of arisim rme --json")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--dpi", type=int, default=120)
    a = p.parse_args(argv)
    with open(a.json) as f:
        d = json.load(f)
    bands = d["bands"]
    f = np.array([b["center_hz"] for b in bands])
    axes_names = list(bands[0]["flight_db"].keys())
    fig, axs = plt.subplots(1, len(axes_names), figsize=(4.2 * len(axes_names), 4.2), sharey=True)
    axs = np.atleast_1d(axs)
    series = [("flight_db", "flight (STS-79)", "ko"), ("thesis_db", "thesis model", "b*-"),
              ("full_db", "full model", "gs--"), ("amplitude_thesis_db", "amplitude-dep., thesis", "r^-"),
              ("amplitude_full_db", "amplitude-dep., full", "mv--")]
    rms = d.get("rms", {})
    for ax, name in zip(axs, axes_names):
        for key, label, st in series:
            if key not in bands[0]:
                continue
            y = col(bands, key, name)
            if np.all(np.isnan(y)):
                continue
            model = key[:-3]
            r = rms.get(model, {}).get(name)
            lab = label + (f" (RMS {r:.1f} dB)" if r is not None and key != "flight_db" else "")
            ax.semilogx(f, y, st, ms=5, lw=1, label=lab, mfc="none" if key == "flight_db" else None)
        ax.set_title(f"{name} -> {name} SISO isolation")
        ax.set_xlabel("band centre [Hz]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axs[0].set_ylabel("band-averaged isolation [dB of (m/s^2)/(m/s^2)]")
    fig.tight_layout()
    fig.savefig(a.output, dpi=a.dpi)
    print(f"wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
