#!/usr/bin/env python3
"""Wall time of `arisim run SCENARIO --model linearized` (as the run prints it)
for every shipped time-domain scenario and one or more arisim binaries: the
smallest of --repeat runs, the binaries alternating, with the load (uptime)
before and after.  Extra arguments after -- go to every run (e.g. -- --duration 0.01).
With --compare (needs h5py), each further binary's output is compared with the
first's: max |b - a| of the rack's specific_force_cm [m/s^2], that over
max |a|, and the largest such ratio over every floating-point dataset.

    python3 benchmarks/linear_walls.py --repeat 5 [--compare] build/arisim [OTHER_BINARY ...] [-- RUN_ARGS]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

SCENARIOS = ["baseline_aris", "baseline_passive", "flexible_station", "free_drift", "one_orbit_quasi_steady",
             "rme_baseline_robust", "rme_high_gain", "rotating_disturber", "station_disturber", "two_aris_racks"]
LINE = re.compile(r"over ([0-9.e+-]+) s simulated, .* ([0-9.]+) s wall \(([0-9]+)x real time\)")


def compare(fa, fb):
    import h5py
    import numpy as np
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        rows = []
        a.visititems(lambda name, o: rows.append(name) if isinstance(o, h5py.Dataset) and o.dtype.kind == "f" else None)
        sf = next(n for n in rows if n.endswith("/specific_force_cm") and not n.startswith("points"))
        worst, worst_name = 0.0, ""
        for n in rows:
            x, y = a[n][()], b[n][()]
            ref = np.max(np.abs(x)) if x.size else 0.0
            r = np.max(np.abs(y - x)) / ref if ref > 0 else 0.0
            if r > worst:
                worst, worst_name = r, n
        x, y = a[sf][()], b[sf][()]
        d, ref = np.max(np.abs(y - x)), np.max(np.abs(x))
        return "%s: max|d| %.2e m/s^2, %.2e of max|f|; worst %s %.2e" % (sf, d, d / ref if ref else 0.0, worst_name, worst)


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binaries", nargs="+")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--model", default="linearized")
    ap.add_argument("--compare", action="store_true")
    a = ap.parse_args(argv)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    print("load before:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    print("%-24s" % "scenario" + "".join("%22s" % ("wall [s] / RTF (%d)" % i) for i in range(len(a.binaries))))
    with tempfile.TemporaryDirectory() as tmp:
        for s in SCENARIOS:
            best = [None] * len(a.binaries)
            for _ in range(a.repeat):
                for i, b in enumerate(a.binaries):
                    r = subprocess.run([b, "run", os.path.join(root, "scenarios", s + ".yaml"), "--model", a.model,
                                        "--no-progress", "-o", os.path.join(tmp, "out%d.h5" % i)] + extra,
                                       capture_output=True, text=True)
                    m = LINE.search(r.stdout + r.stderr)
                    if not m:  # refused (e.g. --model thesis on two racks): said once, the scenario skipped
                        best = (r.stdout + r.stderr).strip().splitlines()[-1]
                        break
                    sim, wall = float(m.group(1)), float(m.group(2))
                    if best[i] is None or wall < best[i][0]:
                        best[i] = (wall, sim)
                if isinstance(best, str):
                    break
            if isinstance(best, str):
                print("%-24s %s" % (s, best))
                continue
            line = "%-24s" % s + "".join("%14.3f / %6.0f" % (w, sim / w if w > 0 else 0) for w, sim in best)
            if a.compare:
                for i in range(1, len(a.binaries)):
                    line += "   " + compare(os.path.join(tmp, "out0.h5"), os.path.join(tmp, "out%d.h5" % i))
            print(line)
    print("load after: ", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
