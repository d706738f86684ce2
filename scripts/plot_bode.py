#!/usr/bin/env python3
"""Bode plot (magnitude in dB and phase in deg) of `arisim freqresp` outputs.

Reads the CSV written by `arisim freqresp ... -o FILE.csv` (comment lines
starting with '#', then the header "frequency [Hz],magnitude [UNITS],magnitude
[dB],phase [deg]") or the JSON printed by `arisim freqresp ... --json`.  Several
files go on one figure; FILE:LABEL sets a curve's legend (default: the file's
input -> output).  Needs numpy and matplotlib (Debian: python3-numpy,
python3-matplotlib; run with /usr/bin/python3 if another python3 comes first).

  /usr/bin/python3 scripts/plot_bode.py -o fig.png --title "Fig. 12" a.csv:"x -> x" b.json
"""
import argparse
import json
import os
import re
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    meta = {}
    rows = []
    header = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                m = re.match(r"#\s*input:\s*(\S+),\s*output:\s*(\S+)", line)
                if m:
                    meta["input"], meta["output"] = m.group(1), m.group(2)
                continue
            if header is None:
                header = line
                m = re.search(r"magnitude \[([^\]]*)\]", line)
                if m:
                    meta["units"] = m.group(1)
                continue
            rows.append([float(x) for x in line.split(",")])
    a = np.array(rows)
    if a.ndim != 2 or a.shape[1] < 4:
        raise SystemExit(f"{path}: expected 4 numeric columns after the header")
    return dict(frequency_hz=a[:, 0], magnitude=a[:, 1], magnitude_db=a[:, 2], phase_deg=a[:, 3], **meta)


def read_json(path):
    with open(path) as f:
        d = json.load(f)
    for k in ("frequency_hz", "magnitude_db", "phase_deg"):
        if k not in d:
            raise SystemExit(f"{path}: no '{k}' (not `arisim freqresp --json` output?)")
        d[k] = np.array([np.nan if v is None else v for v in d[k]], dtype=float)
    return d


def read(path):
    with open(path) as f:
        first = f.read(1)
    return read_json(path) if first == "{" else read_csv(path)


def split_label(arg):
    # "file.csv:label" (a ':' after an existing file name)
    if os.path.exists(arg):
        return arg, None
    i = arg.find(":")
    while i >= 0:
        if os.path.exists(arg[:i]):
            return arg[:i], arg[i + 1:]
        i = arg.find(":", i + 1)
    return arg, None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("files", nargs="+", help="CSV or JSON from arisim freqresp; FILE:LABEL sets the legend")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--title", default="")
    p.add_argument("--ylabel", default=None, help="magnitude axis label (default: dB of the first file's units)")
    p.add_argument("--no-phase", action="store_true", help="magnitude only")
    p.add_argument("--phase-only", action="store_true", help="phase only")
    p.add_argument("--hline", action="append", default=[],
                   help="horizontal reference line on the magnitude axis: DB[:LABEL] (repeatable)")
    p.add_argument("--fmin", type=float, default=None)
    p.add_argument("--fmax", type=float, default=None)
    p.add_argument("--dpi", type=int, default=120)
    a = p.parse_args(argv)

    curves = []
    for arg in a.files:
        path, label = split_label(arg)
        d = read(path)
        if label is None:
            label = f"{d.get('input', '?')} -> {d.get('output', '?')}" if "input" in d else os.path.basename(path)
        curves.append((label, d))

    nrows = 1 if (a.no_phase or a.phase_only) else 2
    fig, axes = plt.subplots(nrows, 1, sharex=True, figsize=(8, 6.5 if nrows == 2 else 4))
    axes = np.atleast_1d(axes)
    styles = ["-", "--", "-.", ":"]
    for k, (label, d) in enumerate(curves):
        ls = "--" if "full" in label else styles[(k // 10) % len(styles)]  # full-model curves dashed
        if not a.phase_only:
            axes[0].semilogx(d["frequency_hz"], d["magnitude_db"], ls, label=label)
        if nrows == 2 or a.phase_only:
            axes[-1].semilogx(d["frequency_hz"], d["phase_deg"], ls, label=label)
    for h in a.hline:
        v, _, lab = h.partition(":")
        axes[0].axhline(float(v), color="k", lw=0.8, ls=":", label=lab or None)
    units = curves[0][1].get("units", "")
    if a.phase_only:
        axes[0].set_ylabel("phase [deg]")
    else:
        axes[0].set_ylabel(a.ylabel or (f"magnitude [dB re 1 {units}]" if units and units != "1" else "magnitude [dB]"))
    axes[0].grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    if a.title:
        axes[0].set_title(a.title)
    if nrows == 2:
        axes[1].set_ylabel("phase [deg]")
        axes[1].grid(True, which="both", alpha=0.3)
    axes[-1].set_xlabel("frequency [Hz]")
    if a.fmin or a.fmax:
        axes[-1].set_xlim(a.fmin, a.fmax)
    fig.tight_layout()
    fig.savefig(a.output, dpi=a.dpi)
    print(f"wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
