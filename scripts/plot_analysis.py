#!/usr/bin/env python3
"""Plots the results `arisim analyze` wrote into a run's HDF5 file.

usage: plot_analysis.py RESULT.h5 [--signal PATH ...] [--time PNG] [--psd PNG] [--bands PNG]

  --time  PNG   (a) specific-force time histories [ug] of each signal, one panel per signal
  --psd   PNG   (b) PSD per axis and the sum of the axes [g^2/Hz], log-log
  --bands PNG   (c) 1/3-octave band RMS (vector magnitude, per axis dotted) against the
                requirement curve, drawn as PIMS does: a step per band, flat between
                the band edges
  --signal PATH source dataset(s) to plot (default: every signal under /analysis)

At least one PNG must be given.  Needs python3-h5py, python3-numpy, python3-matplotlib
(Debian packages; run with /usr/bin/python3 if another python3 comes first on PATH).
"""
import argparse
import sys

import h5py
import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MICRO_G = 9.80665e-6  # m/s^2 per micro-g
AXES = ("x", "y", "z")


def group_name(signal):
    return "analysis/" + signal.strip("/").replace("/", "_")


def signal_of(group):
    """Source signal path, from the description attribute 'signal=...; ...'."""
    desc = group["band_rms_ug"].attrs.get("description", b"")
    if isinstance(desc, bytes):
        desc = desc.decode()
    for part in str(desc).split(";"):
        part = part.strip()
        if part.startswith("signal="):
            return part[len("signal="):]
    return None


def requirement_of(group):
    desc = group["requirement_ug"].attrs.get("description", b"")
    if isinstance(desc, bytes):
        desc = desc.decode()
    for part in str(desc).split(";"):
        part = part.strip()
        if part.startswith("requirement="):
            return part[len("requirement="):]
    return "?"


def stepped(lower, upper, values):
    """x, y for a curve flat over each band [lower, upper], NaN gaps between non-adjacent bands."""
    xs, ys = [], []
    for i, (lo, hi, v) in enumerate(zip(lower, upper, values)):
        if i > 0 and not np.isclose(lo, upper[i - 1], rtol=1e-9):
            xs.append(np.nan)
            ys.append(np.nan)
        xs += [lo, hi]
        ys += [v, v]
    return np.array(xs), np.array(ys)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--signal", action="append", default=[])
    ap.add_argument("--time", dest="time_png")
    ap.add_argument("--psd", dest="psd_png")
    ap.add_argument("--bands", dest="bands_png")
    a = ap.parse_args(argv)
    if not (a.time_png or a.psd_png or a.bands_png):
        ap.error("give at least one of --time, --psd, --bands")

    try:
        f = h5py.File(a.result, "r")
    except OSError as e:
        sys.exit(f"plot_analysis: {a.result}: cannot open: {e}")
    with f:
        if "analysis" not in f:
            sys.exit(f"plot_analysis: {a.result}: no /analysis group (run `arisim analyze {a.result}` first)")
        if a.signal:
            groups = []
            for s in a.signal:
                g = group_name(s)
                if g not in f:
                    sys.exit(f"plot_analysis: {a.result}: /{g} missing (analyse {s} first)")
                groups.append(g)
        else:
            groups = ["analysis/" + k for k in sorted(f["analysis"].keys())]
        sigs = []
        for g in groups:
            grp = f[g]
            src = signal_of(grp) or "/" + g[len("analysis/"):]
            sigs.append((src, grp))
        t = f["time"][:].ravel()
        n = len(sigs)

        if a.time_png:
            fig, axs = plt.subplots(n, 1, figsize=(9, 2.6 * n), sharex=True, squeeze=False)
            for ax, (src, _) in zip(axs[:, 0], sigs):
                if src not in f:
                    ax.set_title(f"{src}: not in the file")
                    continue
                x = f[src][:]
                x = x.reshape(len(x), -1) / MICRO_G
                for c in range(x.shape[1]):
                    ax.plot(t[: len(x)], x[:, c], lw=0.8, label=AXES[c] if c < 3 else f"c{c}")
                ax.set_ylabel("specific force [ug]")
                ax.set_title(src, fontsize=9)
                ax.grid(True, alpha=0.3)
                ax.legend(fontsize=8, loc="upper right")
            axs[-1, 0].set_xlabel("time [s]")
            fig.tight_layout()
            fig.savefig(a.time_png, dpi=120)
            plt.close(fig)
            print(f"wrote {a.time_png}")

        if a.psd_png:
            fig, ax = plt.subplots(figsize=(9, 5.5))
            for src, grp in sigs:
                fr = grp["frequency_hz"][:].ravel()
                p = grp["psd_g2_per_hz"][:]
                p = p.reshape(len(fr), -1)
                keep = fr > 0
                line = ax.loglog(fr[keep], p[keep].sum(axis=1), lw=1.2, label=f"{src} (sum of axes)")[0]
                for c in range(p.shape[1]):
                    ax.loglog(fr[keep], p[keep, c], lw=0.6, alpha=0.6, color=line.get_color(),
                              ls=(":", "--", "-.")[c % 3], label=f"{src} {AXES[c] if c < 3 else c}")
            lo_, hi_ = ax.get_ylim()
            ax.set_ylim(bottom=max(lo_, 1e-12 * hi_))  # cut numerical noise 12 decades below the peak
            ax.set_xlabel("frequency [Hz]")
            ax.set_ylabel("PSD [g$^2$/Hz]")
            ax.set_title("Welch PSD (Hann, one-sided)")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
            fig.tight_layout()
            fig.savefig(a.psd_png, dpi=120)
            plt.close(fig)
            print(f"wrote {a.psd_png}")

        if a.bands_png:
            fig, ax = plt.subplots(figsize=(9, 5.5))
            req_drawn = False
            for src, grp in sigs:
                lo = grp["band_lower_hz"][:].ravel()
                hi = grp["band_upper_hz"][:].ravel()
                if len(lo) == 0:
                    continue
                rms = grp["band_rms_ug"][:].ravel()
                axes = grp["band_rms_axes_ug"][:].reshape(len(lo), -1)
                xs, ys = stepped(lo, hi, rms)
                line = ax.loglog(xs, ys, lw=1.4, label=f"{src} |a|")[0]
                for c in range(axes.shape[1]):
                    xs, ys = stepped(lo, hi, axes[:, c])
                    ax.loglog(xs, ys, lw=0.6, ls=(":", "--", "-.")[c % 3], color=line.get_color(), alpha=0.7,
                              label=f"{src} {AXES[c] if c < 3 else c}")
                if not req_drawn:
                    req = grp["requirement_ug"][:].ravel()
                    xs, ys = stepped(lo, hi, req)
                    req_min = np.nanmin(req)
                    ax.loglog(xs, ys, "k-", lw=2.0, label=f"requirement ({requirement_of(grp)})")
                    req_drawn = True
            if req_drawn:  # numerical-noise levels far below the limit are cut off
                ax.set_ylim(bottom=max(ax.get_ylim()[0], 1e-4 * req_min))
            ax.set_xlabel("frequency [Hz] (1/3-octave bands, centres 10^(n/10))")
            ax.set_ylabel("band RMS [ug]")
            ax.set_title("1/3-octave band RMS against the vibratory requirement")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
            fig.tight_layout()
            fig.savefig(a.bands_png, dpi=120)
            plt.close(fig)
            print(f"wrote {a.bands_png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
