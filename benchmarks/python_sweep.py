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

interleaved (--pairs rounds, each running the --ways in turn: A B A B ...), and
prints every round's wall times and ratios to cli, their medians, the CPU
time (user + sys, of the arisim process or of this one's threads: on a loaded
machine the steadier measure of the work), and the load average (uptime)
before and after.  Every Python way must report the same
number of cases as the command.

usage: PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_sweep.py [--jobs J] [--pairs N]
           [--ways cli,python,sweep] [--bin build/arisim]
"""
import argparse
import resource
import statistics
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import arisim
import sweep_cases  # benchmarks/sweep_cases.py
from sweep_cases import yaml_value

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("--sweep", default=os.path.join(ROOT, "scenarios", "study_disturber_speed.yaml"))
ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
ap.add_argument("--bin", default=os.path.join(ROOT, "build", "arisim"))
ap.add_argument("--pairs", "--repeat", type=int, default=5, help="rounds of the ways, interleaved; medians compared")
ap.add_argument("--max-cases", type=int, default=None, help="only the first N cases (a quick look; the target is all)")
ap.add_argument("--ways", default="cli,python,sweep", help="comma-separated: cli, python, sweep (cli first)")
a = ap.parse_args()


base, cases = sweep_cases.load(a.sweep, a.max_cases)
limit = [] if a.max_cases is None else ["--max-cases", str(a.max_cases)]
signals = ["rack/specific_force_cm", "points/experiment/specific_force"]
print("%d cases from %s, --jobs %d, %d cores; load average %s" % (len(cases), os.path.relpath(a.sweep, ROOT), a.jobs,
      os.cpu_count(), open("/proc/loadavg").read().split()[:3]))


def one(case):
    sc = base.copy()
    for k, v in case:
        sc.set(k, yaml_value(v))
    r = arisim.run(sc, notice=None)
    an = arisim.analyze(r, signal=signals)
    return [s["worst_ratio"] for s in an["signals"]]


ways = a.ways.split(",")
assert ways[0] == "cli" and set(ways) <= {"cli", "python", "sweep"}, ways
times = {w: [] for w in ways}
cpu = {w: [] for w in ways}


def cpu_seconds(who):
    u = resource.getrusage(who)
    return u.ru_utime + u.ru_stime


counts = {}
print("uptime before: %s" % subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
for rep in range(a.pairs):  # the ways interleaved, so that a change of load hits each alike
    with tempfile.TemporaryDirectory() as tmp:
        for w in ways:
            who = resource.RUSAGE_CHILDREN if w == "cli" else resource.RUSAGE_SELF
            c0 = cpu_seconds(who)
            t0 = time.perf_counter()
            if w == "cli":
                subprocess.run([a.bin, "sweep", a.sweep, "--jobs", str(a.jobs), "--quiet", "-o",
                                os.path.join(tmp, "cli.h5")] + limit, check=True, capture_output=True)
                counts[w] = len(cases)
            elif w == "python":
                with ThreadPoolExecutor(max_workers=a.jobs) as pool:
                    counts[w] = len(list(pool.map(one, cases)))
            else:
                table = arisim.sweep(a.sweep, output=os.path.join(tmp, "py.h5"), jobs=a.jobs, max_cases=a.max_cases)
                assert table.ran == len(cases), (table.total, table.ran)
                counts[w] = table.ran
            times[w].append(time.perf_counter() - t0)
            cpu[w].append(cpu_seconds(who) - c0)
    print("round %d: " % (rep + 1) + ", ".join(
        "%s %.2f s, cpu %.2f s" % (w, times[w][-1], cpu[w][-1]) +
        ("" if w == "cli" else " (x%.3f, cpu x%.3f)" % (times[w][-1] / times["cli"][-1], cpu[w][-1] / cpu["cli"][-1]))
        for w in ways), flush=True)
assert all(n == len(cases) for n in counts.values()), counts
med = {w: statistics.median(times[w]) for w in ways}
print("medians of %d rounds:" % a.pairs)
label = {"cli": "arisim sweep         ", "python": "loop of run + analyze", "sweep": "arisim.sweep         "}
for w in ways:
    ratios = [t / c for t, c in zip(times[w], times["cli"])]
    cratios = [t / c for t, c in zip(cpu[w], cpu["cli"])]
    print("%-6s  %s %7.2f s  %6.3f s/case  cpu %7.2f s" % (w, label[w], med[w], med[w] / len(cases),
                                                          statistics.median(cpu[w])) +
          ("" if w == "cli" else "   median ratio %s/cli = %.3f (per round: %s); cpu %.3f (per round: %s)" %
           (w, statistics.median(ratios), ", ".join("%.3f" % r for r in ratios), statistics.median(cratios),
            ", ".join("%.3f" % r for r in cratios))))
print("uptime after: %s" % subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
