#!/usr/bin/env python3
"""Where the time of a sweep driven from Python goes, on one thread: the first
--cases cases of scenarios/study_disturber_speed.yaml, timed piece by piece
against `arisim sweep --jobs 1 --max-cases N` on the same cases.

  interpreter + import   a fresh `python3 -c "import arisim"` (once per script, not per case)
  set                    Scenario.copy() and Scenario.set of the case's overrides
  integrate              the run's integration and recording (the wall time the run reports itself)
  run: rest              the rest of arisim.run: the checks before the run (ARIS loop stability,
                         sampling), the model build, reading the in-memory file back, numpy arrays
  read back + numpy      of that rest: arisim.open of one case's file (HDF5 read, numpy arrays)
  analyze                arisim.analyze of the two signals (numpy -> Eigen, Welch, bands, JSON -> dict)

usage: PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_overhead.py [--cases 6] [--bin build/arisim]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import arisim
import sweep_cases  # benchmarks/sweep_cases.py
from sweep_cases import yaml_value

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--sweep", default=os.path.join(ROOT, "scenarios", "study_disturber_speed.yaml"))
ap.add_argument("--cases", type=int, default=6)
ap.add_argument("--bin", default=os.path.join(ROOT, "build", "arisim"))
a = ap.parse_args()


base, cases = sweep_cases.load(a.sweep, a.cases)
signals = ["rack/specific_force_cm", "points/experiment/specific_force"]
print("%d cases of %s on one thread; load average %s" % (len(cases), os.path.relpath(a.sweep, ROOT),
                                                         open("/proc/loadavg").read().split()[:3]))

t0 = time.perf_counter()
subprocess.run([sys.executable, "-c", "import arisim"], check=True, env=dict(os.environ))
t_import = time.perf_counter() - t0
t0 = time.perf_counter()
subprocess.run([sys.executable, "-c", "pass"], check=True)
t_bare = time.perf_counter() - t0

with tempfile.TemporaryDirectory() as tmp:
    t0 = time.perf_counter()
    subprocess.run([a.bin, "sweep", a.sweep, "--jobs", "1", "--quiet", "--max-cases", str(len(cases)), "-o",
                    os.path.join(tmp, "cli.h5")], check=True, capture_output=True)
    t_cli = time.perf_counter() - t0
    t0 = time.perf_counter()
    subprocess.run([a.bin, "--version"], check=True, capture_output=True)
    t_cli_start = time.perf_counter() - t0

    parts = {"set": 0.0, "integrate": 0.0, "run: rest": 0.0, "analyze": 0.0}
    t_loop0 = time.perf_counter()
    for case in cases:
        t0 = time.perf_counter()
        sc = base.copy()
        for k, v in case:
            sc.set(k, yaml_value(v))
        t1 = time.perf_counter()
        r = arisim.run(sc, notice=None)
        t2 = time.perf_counter()
        arisim.analyze(r, signal=signals)
        t3 = time.perf_counter()
        parts["set"] += t1 - t0
        parts["integrate"] += r.wall_seconds
        parts["run: rest"] += (t2 - t1) - r.wall_seconds
        parts["analyze"] += t3 - t2
    t_loop = time.perf_counter() - t_loop0

    one_file = os.path.join(tmp, "one.h5")
    arisim.run(sc, output=one_file, notice=None)
    t0 = time.perf_counter()
    for _ in range(10):
        arisim.open(one_file)
    t_open = (time.perf_counter() - t0) / 10

    t0 = time.perf_counter()
    arisim.sweep(a.sweep, output=os.path.join(tmp, "py.h5"), jobs=1, max_cases=len(cases))
    t_sweep = time.perf_counter() - t0

n = len(cases)
print("arisim sweep --jobs 1 (process)    %8.3f s   %7.4f s/case   (process start alone %.3f s)" % (t_cli, t_cli / n, t_cli_start))
print("arisim.sweep(jobs=1)               %8.3f s   %7.4f s/case   ratio to the command %.3f" % (t_sweep, t_sweep / n, t_sweep / t_cli))
print("Python loop of run + analyze       %8.3f s   %7.4f s/case   ratio to the command %.3f" % (t_loop, t_loop / n, t_loop / t_cli))
for k, v in parts.items():
    print("  %-10s %8.3f s   %7.4f s/case   %5.1f %%" % (k, v, v / n, 100 * v / t_loop))
print("  read back + numpy (arisim.open of one case) %7.4f s/case   %5.1f %%" % (t_open, 100 * t_open * n / t_loop))
print("interpreter + import arisim (once) %8.3f s   (bare interpreter %.3f s)" % (t_import, t_bare))
print("load average after %s" % open("/proc/loadavg").read().split()[:3])
