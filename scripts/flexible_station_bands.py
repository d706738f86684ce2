#!/usr/bin/python3
"""Band plots of the shipped flexible-station case (docs/validation.md, "Flexible station").

Runs scenarios/flexible_station.yaml four ways and draws, for each rack, the
1/3-octave band RMS of its CM specific force against the vibratory requirement:

  two_way, per_node   the shipped case: every attachment on its own node, the
                      racks' reaction driving the modes
  one_way             station.coupling=one_way: the modal motion computed
                      without the racks' reaction (the thesis's Sec. 7.1
                      assumption (a))
  rigid_patch         station.interface=rigid_patch: every attachment of a
                      rack moves with its bay centre (assumption (b))
  rigid station       station.mode=free with the same mass and inertia and no
                      modes: the station of the orbital-term studies

It also prints, for each rack, the RMS of each variant's specific force minus the
shipped case's (mean removed, over the analysis window): the vibratory RMS of
`arisim terms`' station_feedback (one_way) and station_local_rigidity
(rigid_patch) rows, computed here from the runs.

Run (from the repository root; numpy, h5py, matplotlib, PyYAML):
  /usr/bin/python3 scripts/flexible_station_bands.py --arisim build/arisim \\
      --duration 600 --from 400 --jobs 1 --work /tmp/flexible_bands --out docs/figures/flexible_station_bands.png
Extra `--set KEY=VALUE` options go to every run (e.g. a lighter rack); --reuse keeps
the run files already in --work and only analyses and draws again.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

import h5py
import numpy as np
import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SCENARIO = os.path.join(ROOT, "scenarios", "flexible_station.yaml")
RACKS = ["rack_a", "rack_b"]
SIGNALS = ["/%s/specific_force_cm" % r for r in RACKS]


def rigid_station_yaml(path, out):
    """The shipped scenario on a rigid free station: the flexible keys removed,
    node references replaced by the nodes' positions (read from the modal file)."""
    with open(path) as f:
        sc = yaml.safe_load(f)
    st = sc["station"]
    modes_file = os.path.join(os.path.dirname(path), st["modes"]["file"])
    with h5py.File(modes_file, "r") as h:
        names = [n.decode() if isinstance(n, bytes) else n for n in h["nodes/names"][()]]
        assert h["nodes/positions"].attrs["units"] in ("m", b"m")
        pos = dict(zip(names, h["nodes/positions"][()]))
    st["mode"] = "free"
    for k in ("coupling", "interface", "modes", "nodes"):
        st.pop(k, None)
    for r in sc["racks"]:
        r.pop("station_node", None)
        if isinstance(r.get("aris"), dict):
            r["aris"].pop("actuator_nodes", None)
    for u in sc["umbilicals"]:
        u.pop("station_node", None)

    def at(entry, key):
        node = entry.pop("node", None)
        if node is not None and key not in entry:
            entry[key] = ["%.9g m" % v for v in pos[node]]

    for d in sc.get("disturbers", []):
        at(d, "position")
    for fo in sc.get("disturbances", {}).get("forces", []):
        at(fo, "point")
    for p in sc.get("points", []):
        at(p, "position")
    sc["name"] = sc["name"] + "_rigid_station"
    with open(out, "w") as f:
        yaml.safe_dump(sc, f, sort_keys=False)
    return out


def run(arisim, scenario, sets, out, log, reuse=False):
    if reuse and os.path.exists(out):
        return out
    cmd = ["nice", arisim, "run", scenario, "-o", out, "--no-progress"]
    for s in sets:
        cmd += ["--set", s]
    with open(log, "w") as lf:
        lf.write(" ".join(cmd) + "\n")
        lf.flush()
        subprocess.run(cmd, check=True, stdout=lf, stderr=subprocess.STDOUT)
    return out


def analyse(arisim, h5, t_from):
    cmd = [arisim, "analyze", h5, "--from", "%g s" % t_from, "--json", "--no-write"]
    for s in SIGNALS:
        cmd += ["--signal", s]
    res = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    return {s["name"]: s for s in res["signals"]}


def window(h5, signal, t_from):
    with h5py.File(h5, "r") as h:
        t = h["/time"][()]
        x = h[signal][()]
    return t[t >= t_from], x[t >= t_from]


def stepped(centres, v):
    """x, y flat over each 1/3-octave band (centres 10^(n/10) Hz, edges 10^((n -+ 1/2)/10) Hz)."""
    xs, ys = [], []
    for c, y in zip(centres, v):
        a, b = c * 10 ** -0.05, c * 10 ** 0.05
        xs += [a, b, np.nan]
        ys += [y, y, np.nan]
    return xs, ys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--arisim", default=os.path.join(ROOT, "build", "arisim"))
    ap.add_argument("--duration", type=float, default=600.0, help="run length [s]")
    ap.add_argument("--from", dest="t_from", type=float, default=400.0, help="start of the analysis window [s]")
    ap.add_argument("--work", default="/tmp/flexible_bands", help="directory for the runs")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "figures", "flexible_station_bands.png"))
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="KEY=VALUE for every run")
    ap.add_argument("--title", default="")
    ap.add_argument("--reuse", action="store_true", help="keep run files already in --work (same options!)")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    base = ["duration=%g s" % a.duration] + a.sets
    rigid = rigid_station_yaml(SCENARIO, os.path.join(a.work, "flexible_station_rigid_station.yaml"))
    variants = [  # (label, scenario, extra sets, file stem, line style)
        ("two_way, per_node (shipped)", SCENARIO, [], "per_node", dict(color="k", lw=1.8)),
        ("one_way (assumption a)", SCENARIO, ["station.coupling=one_way"], "one_way", dict(color="tab:blue", ls="--")),
        ("rigid_patch (assumption b)", SCENARIO, ["station.interface=rigid_patch"], "rigid_patch",
         dict(color="tab:orange", ls="-.")),
        ("rigid station (no modes)", rigid, [], "rigid_station", dict(color="tab:green", ls=":", lw=1.8)),
    ]
    files = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {ex.submit(run, a.arisim, sc, base + extra, os.path.join(a.work, stem + ".h5"),
                          os.path.join(a.work, stem + ".log"), a.reuse): stem for _, sc, extra, stem, _ in variants}
        for f in concurrent.futures.as_completed(futs):
            files[futs[f]] = f.result()
            print("done:", futs[f], flush=True)
    res = {stem: analyse(a.arisim, files[stem], a.t_from) for _, _, _, stem, _ in variants}

    # differences from the shipped case (as the terms rows), vibratory RMS
    # and over the window's second half: a start-up transient still decaying shows as a larger first half
    half = 0.5 * (a.t_from + a.duration)
    print("RMS of each variant minus the shipped case, mean removed [ug], over %g-%g s (and %g-%g s):"
          % (a.t_from, a.duration, half, a.duration))
    for sig in SIGNALS:
        for _, _, _, stem, _ in variants[1:]:
            out = []
            for t_from in (a.t_from, half):
                t0, x0 = window(files["per_node"], sig, t_from)
                t1, x1 = window(files[stem], sig, t_from)
                assert np.array_equal(t0, t1)
                d = (x1 - x0) / 9.80665e-6
                d -= d.mean(axis=0)
                out.append(np.sqrt((d ** 2).sum(axis=1).mean()))
            print("  %-28s %-14s %.4g (%.4g)" % (sig, stem, out[0], out[1]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # top: band RMS against the requirement; bottom: each variant's band RMS over the shipped case's, in the
    # bands that carry the response (band RMS above FLOOR_UG; below it lies the spectral estimate's leakage)
    FLOOR_UG = 1e-6
    fig, axes = plt.subplots(2, len(SIGNALS), figsize=(12, 8), sharex=True, gridspec_kw=dict(height_ratios=[3, 2]))
    for col, (sig, rack) in enumerate(zip(SIGNALS, RACKS)):
        ax, rel = axes[0, col], axes[1, col]
        ref = res["per_node"][sig]
        ax.plot(*stepped(ref["band_center_hz"], ref["requirement_ug"]), color="r", lw=1.2, label="requirement")
        base_rms = np.array(ref["band_rms_ug"])
        keep = base_rms > FLOOR_UG
        for label, _, _, stem, style in variants:
            s = res[stem][sig]
            ax.plot(*stepped(s["band_center_hz"], s["band_rms_ug"]), label=label, **style)
            ratio = np.where(keep, np.array(s["band_rms_ug"]) / np.where(keep, base_rms, 1.0) - 1.0, np.nan)
            rel.plot(*stepped(s["band_center_hz"], 100.0 * ratio), label=label, **style)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(FLOOR_UG, 3e3)
        ax.set_xlim(ref["band_center_hz"][0] * 10 ** -0.05, ref["band_center_hz"][-1] * 10 ** 0.05)
        ax.grid(True, which="both", alpha=0.3)
        aris = "ARIS" if rack == "rack_a" else "passive"
        ax.set_title("%s (%s): CM specific force" % (rack, aris))
        rel.set_yscale("symlog", linthresh=0.01)
        top = max([100.0] + [np.nanmax(l.get_ydata()) for l in rel.get_lines() if np.isfinite(l.get_ydata()).any()])
        rel.set_ylim(-100.0, 1.5 * top)
        rel.grid(True, which="both", alpha=0.3)
        rel.set_xlabel("frequency [Hz] (1/3-octave bands)")
    axes[1, 0].set_ylabel("band RMS / shipped case - 1 [%%]\n(bands above %g ug)" % FLOOR_UG)
    axes[0, 0].set_ylabel("band RMS [ug]")
    axes[0, 0].legend(fontsize=8, loc="upper left")
    title = a.title or "flexible_station: band RMS, window %g-%g s" % (a.t_from, a.duration)
    fig.suptitle(title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=100)
    print("wrote", a.out)
    print("band RMS [ug] in the bands above %g ug of the shipped case (variant / shipped - 1 in %%):" % FLOOR_UG)
    for sig in SIGNALS:
        ref = np.array(res["per_node"][sig]["band_rms_ug"])
        for i in np.where(ref > FLOOR_UG)[0]:
            c = res["per_node"][sig]["band_center_hz"][i]
            print("  %-28s %7.3g Hz  shipped %.4g" % (sig, c, ref[i]) + "".join(
                "  %s %+.3g%%" % (stem, 100 * (res[stem][sig]["band_rms_ug"][i] / ref[i] - 1))
                for _, _, _, stem, _ in variants[1:]))
    for sig in SIGNALS:  # the worst band of each variant
        for _, _, _, stem, _ in variants:
            s = res[stem][sig]
            r = np.array(s["band_rms_ug"]) / np.array(s["requirement_ug"])
            i = int(np.argmax(r))
            print("  %-28s %-14s worst band %.3g Hz: %.4g ug = %.3g of the requirement; total RMS %.4g ug"
                  % (sig, stem, s["band_center_hz"][i], s["band_rms_ug"][i], r[i], np.sqrt(np.sum(np.square(s["band_rms_ug"])))))


if __name__ == "__main__":
    sys.exit(main())
