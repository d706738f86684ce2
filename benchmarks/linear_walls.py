#!/usr/bin/env python3
"""Wall time of `arisim run SCENARIO --model linearized` (as the run prints it)
for every shipped time-domain scenario and one or more arisim binaries: the
smallest of --repeat runs, the binaries alternating, with the load (uptime)
before and after.  Extra arguments after -- go to every run (e.g. -- --duration 0.01).

    python3 benchmarks/linear_walls.py --repeat 5 build/arisim [OTHER_BINARY ...] [-- RUN_ARGS]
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
                                        "--no-progress", "-o", os.path.join(tmp, "out.h5")] + extra,
                                       capture_output=True, text=True)
                    m = LINE.search(r.stdout + r.stderr)
                    if not m:
                        sys.exit("%s %s: no wall line in its output:\n%s" % (b, s, r.stdout + r.stderr))
                    sim, wall = float(m.group(1)), float(m.group(2))
                    if best[i] is None or wall < best[i][0]:
                        best[i] = (wall, sim)
            print("%-24s" % s + "".join("%14.3f / %6.0f" % (w, sim / w if w > 0 else 0) for w, sim in best))
    print("load after: ", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
