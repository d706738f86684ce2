#!/usr/bin/env python3
"""Overhead of driving a sweep from Python: the 72 cases of
scenarios/study_disturber_speed.yaml (3 fan positions x 12 speeds x ARIS on/off,
30 s of baseline_aris each at 50 Hz) run three ways in one sitting:

  cli     `arisim sweep FILE --jobs J` (each case a run to a file + its summary row)
  python  a Python loop: for each case a Scenario with the case's overrides
          (Scenario.set), arisim.run held in memory (every dataset to numpy),
          arisim.analyze of the rack CM and the experiment point (worst band
          ratio against the ISS requirement), on J threads (the runs release the GIL)
  sweep   arisim.sweep(FILE, jobs=J): the command's code called from Python

and prints the median wall times of --repeat rounds (the three ways interleaved)
and the ratios python/cli and sweep/cli.  Both
Python ways must report the same number of cases as the command.

usage: PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_sweep.py [--jobs J] [--bin build/arisim]
"""
import argparse
import itertools
import statistics
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import yaml

import arisim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--sweep", default=os.path.join(ROOT, "scenarios", "study_disturber_speed.yaml"))
ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
ap.add_argument("--bin", default=os.path.join(ROOT, "build", "arisim"))
ap.add_argument("--repeat", type=int, default=3, help="rounds of the three ways; the medians are compared")
a = ap.parse_args()


def yaml_value(v):
    """A sweep value as --set text: "30 slug", true, [1 ft, 2 ft, 3 ft]."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    return str(v)


spec = yaml.safe_load(open(a.sweep))
base_path = os.path.join(os.path.dirname(os.path.abspath(a.sweep)), spec["base"])
common = []
for o in spec.get("overrides", []):
    if isinstance(o, str):
        common.append(tuple(o.split("=", 1)))
    else:
        common += [(k, json.dumps(v)) for k, v in o.items()]
common.append(("duration", str(spec["duration"])))
grid = spec["study"]["grid"]
keys = list(grid)
cases = [list(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]  # first key slowest
signals = ["rack/specific_force_cm", "points/experiment/specific_force"]
print("%d cases from %s, --jobs %d, %d cores; load average %s" % (len(cases), os.path.relpath(a.sweep, ROOT), a.jobs,
      os.cpu_count(), open("/proc/loadavg").read().split()[:3]))

base = arisim.Scenario.load(base_path)
for k, v in common:
    base.set(k, v)


def one(case):
    sc = base.copy()
    for k, v in case:
        sc.set(k, yaml_value(v))
    r = arisim.run(sc, notice=None)
    an = arisim.analyze(r, signal=signals)
    return [s["worst_ratio"] for s in an["signals"]]


times = {"cli": [], "python": [], "sweep": []}
for rep in range(a.repeat):  # the three ways interleaved, so that a change of load hits each alike
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([a.bin, "sweep", a.sweep, "--jobs", str(a.jobs), "--quiet", "-o", os.path.join(tmp, "cli.h5")],
                       check=True, capture_output=True)
        times["cli"].append(time.perf_counter() - t0)

        t0 = time.perf_counter()
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            rows = list(pool.map(one, cases))
        times["python"].append(time.perf_counter() - t0)

        t0 = time.perf_counter()
        table = arisim.sweep(a.sweep, output=os.path.join(tmp, "py.h5"), jobs=a.jobs)
        times["sweep"].append(time.perf_counter() - t0)
    print("round %d: cli %.2f s, python %.2f s, sweep %.2f s" % (rep + 1, times["cli"][-1], times["python"][-1],
                                                                 times["sweep"][-1]))
t_cli, t_py, t_sweep = (statistics.median(times[k]) for k in ("cli", "python", "sweep"))

assert len(rows) == len(cases) == table.total == table.ran, (len(rows), table.total, table.ran)
print("medians of %d rounds:" % a.repeat)
print("cli     arisim sweep            %7.2f s  %6.3f s/case" % (t_cli, t_cli / len(cases)))
print("python  loop of run + analyze   %7.2f s  %6.3f s/case   ratio python/cli = %.3f" % (t_py, t_py / len(cases), t_py / t_cli))
print("sweep   arisim.sweep            %7.2f s  %6.3f s/case   ratio sweep/cli  = %.3f" % (t_sweep, t_sweep / len(cases), t_sweep / t_cli))
print("load average after %s" % open("/proc/loadavg").read().split()[:3])
