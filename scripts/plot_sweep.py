#!/usr/bin/env python3
"""Worst 1/3-octave band ratio against fan speed from an `arisim sweep` table.

usage: /usr/bin/python3 scripts/plot_sweep.py TABLE.h5 [-o PNG] [--signal points_experiment]

Reads /cases/param/disturbers[0].speed (rad/s), /cases/param/disturbers[0].position
(m), /cases/param/aris.enabled and /cases/summary/SIGNAL/worst_band_ratio; one
line per location and ARIS on/off.  Also prints the table it plots.
"""
import argparse
import math

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("table")
    ap.add_argument("-o", "--output", default="docs/figures/study_disturber_speed.png")
    ap.add_argument("--signal", default="points_experiment")
    ap.add_argument("--mpe", type=float, default=5e-6,
                    help="imbalance m_p e [kg m] for the reference line (the study's fan: 0.01 kg x 0.5 mm)")
    ap.add_argument("--mass", type=float, default=803.45,
                    help="rack + rotor mass [kg] for the reference line (54.916 slug + 2 kg)")
    a = ap.parse_args()
    with h5py.File(a.table, "r") as f:
        c = f["cases"]
        status = np.array([s.decode() if isinstance(s, bytes) else s for s in c["status"][:]])
        speed_hz = c["param/disturbers[0].speed"][:, 0] / (2 * math.pi)
        pos = c["param/disturbers[0].position"][:]
        aris = c["param/aris.enabled"][:, 0]
        ratio = {s: c["summary/%s/worst_band_ratio" % s][:, 0] for s in ("rack", a.signal)}
        worst_hz = c["summary/%s/worst_band_hz" % a.signal][:, 0]
        req = c.attrs["requirement"]
        req = req.decode() if isinstance(req, bytes) else req
    ok = status == "ok"
    print("%d cases, %d ok" % (len(status), ok.sum()))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    locs = sorted({tuple(np.round(p, 4)) for p in pos[ok]}, key=lambda p: -p[2])
    for ax, sig in zip(axes, ("rack", a.signal)):
        for li, loc in enumerate(locs):
            for on in (0.0, 1.0):
                m = ok & (aris == on) & np.all(np.isclose(pos, loc, atol=1e-4), axis=1)
                order = np.argsort(speed_hz[m])
                label = "fan at (%.2f, %.2f, %.2f) m, ARIS %s" % (loc + ("on" if on else "off",))
                ax.loglog(speed_hz[m][order], ratio[sig][m][order], ("-o" if on else "--s"),
                          color="C%d" % li, label=label, ms=4)
        if sig == "rack" and req == "iss":
            # free mass above the umbilical modes: |f_CM| = m_p e W^2 / M, against 18 f ug (0.1-100 Hz)
            fr = np.geomspace(0.5, 20.0, 50)
            ax.loglog(fr, a.mpe * (2 * math.pi * fr) ** 2 / a.mass / 9.80665e-6 / (18 * fr), ":k", lw=1,
                      label="m_p e W^2 / M / (18 f ug)")
            ax.legend(fontsize=7, loc="upper left")
        ax.set_title("%s: worst band RMS / requirement (%s)" % (sig, req))
        ax.set_xlabel("fan speed [Hz]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("worst 1/3-octave band ratio")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print("wrote", a.output)
    print("%-8s %-26s %-5s %12s %12s %10s" % ("speed", "position_m", "aris", "rack_ratio", a.signal, "worst_Hz"))
    for i in np.lexsort((speed_hz, aris, pos[:, 2])):
        if ok[i]:
            print("%-8.3g %-26s %-5s %12.4g %12.4g %10.4g" % (speed_hz[i], np.array2string(pos[i], precision=3),
                                                         "on" if aris[i] else "off", ratio["rack"][i],
                                                         ratio[a.signal][i], worst_hz[i]))


if __name__ == "__main__":
    main()
