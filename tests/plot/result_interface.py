"""python/arisim/plot.py on objects that are not files: a Result held in memory
(the interface arisim.run returns) and an analyze result as a dict.

Run by tests/plot/test_plot_module.cpp with the interpreter CMake found:
    PYTHON tests/plot/result_interface.py SOURCE_DIR OUTDIR
Exit status 0 when every check holds; the first failed check is printed.
"""
import importlib.util
import math
import os
import sys

import numpy as np

src, outdir = sys.argv[1], sys.argv[2]
spec = importlib.util.spec_from_file_location("arisim_plot", os.path.join(src, "python", "arisim", "plot.py"))
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)  # by path: the module imports no compiled extension
os.makedirs(outdir, exist_ok=True)

G0 = 9.80665
UG = G0 * 1e-6


class MemoryResult:
    """The Result interface over a dict of arrays (as arisim.run returns it)."""

    def __init__(self, data, units, scenario, attrs=None):
        self._d, self._u, self.scenario, self._a = data, units, scenario, attrs or {}
        self.file = ""
        self.complete = True

    def __getitem__(self, name):
        return self._d[name.strip("/")]

    def names(self):
        return list(self._d)

    def units(self, name):
        return self._u.get(name.strip("/"), "")

    def frame(self, name):
        return "body:rack" if name.endswith("specific_force_cm") else ""

    def attrs(self, obj=""):
        return self._a.get(obj.strip("/"), {})

    @property
    def time(self):
        return self._d["time"]


def check(cond, what):
    if not cond:
        print("FAILED: " + what)
        sys.exit(1)


# A rack reading a 30 ug sine at 1 Hz along x: band RMS A/sqrt(2) = 21.2 ug in the
# 1 Hz band, above the ISS limit there (18 ug at 1 Hz).
fs, T, A = 50.0, 20.0, 30 * UG
t = np.arange(int(fs * T)) / fs
f = np.zeros((len(t), 3))
f[:, 0] = A * np.sin(2 * math.pi * 1.0 * t)
r = MemoryResult({"time": t, "rack/specific_force_cm": f}, {"time": "s", "rack/specific_force_cm": "m/s^2"},
                 {"name": "memory_rack"})

fig = plot.time_history(r)
check(fig._suptitle.get_text().startswith("memory_rack"), "time history titled by the scenario name: "
      + fig._suptitle.get_text())
ymax = max(abs(line.get_ydata()).max() for line in fig.axes[0].get_lines())
want = abs(f[:, 0]).max() / UG  # 30 sin(2 pi k / 50) at the samples: 29.94 ug
check(abs(ymax - want) < 1e-9 * want and want > 29.9, "time history in ug: peak %.6f, expected %.6f" % (ymax, want))
fig.savefig(os.path.join(outdir, "memory_time.png"))

centres = np.array([10 ** (n / 10) for n in (-1, 0, 1)])  # 0.794, 1, 1.26 Hz
rms = np.array([0.01, A / math.sqrt(2) / UG, 0.01])  # ug
req = 18.0 * centres  # ISS curve above 0.1 Hz: 18 f ug
analysis = {"requirement": "iss", "signals": [{
    "name": "/rack/specific_force_cm", "band_center_hz": centres.tolist(), "band_rms_ug": rms.tolist(),
    "requirement_ug": req.tolist(), "ratio": (rms / req).tolist(), "mean_ug": [0.0, 0.0, 0.0],
    "band_rms_axes_ug": [rms.tolist(), [0, 0, 0], [0, 0, 0]]}]}
fig = plot.bands(r, analysis=analysis)
notes = getattr(fig, "arisim_notes", [])
check(fig._suptitle.get_text().startswith("memory_rack"), "band figure titled by the scenario name")
check(any("EXCEEDS in 1 band(s); worst 1 Hz: 21.2 ug = 1.18 x limit" in n for n in notes),
      "the 1 Hz band marked as exceeding (21.2 ug / 18 ug = 1.18): %s" % notes)
fig.savefig(os.path.join(outdir, "memory_bands.png"))

# A sweep table in memory: rack mass in kg, one case above the requirement, one failed.
cases = {
    "cases/status": np.array(["ok", "ok", "failed: negative mass", "ok"], dtype=object),
    "cases/name": np.array(["case_0000", "case_0001", "case_0002", "case_0003"], dtype=object),
    "cases/param/racks[0].mass": np.array([[400.0], [800.0], [-1.0], [1200.0]]),
    "cases/summary/rack/worst_band_ratio": np.array([[1.5], [0.4], [np.nan], [0.2]]),
}
table = MemoryResult(cases, {"cases/param/racks[0].mass": "kg", "cases/summary/rack/worst_band_ratio": "1"}, {},
                     {"cases": {"base_scenario": "scenarios/baseline_passive.yaml", "requirement": "iss"}})
fig = plot.sweep(table)
notes = getattr(fig, "arisim_notes", [])
check(fig._suptitle.get_text().startswith("baseline_passive"), "sweep titled by its base scenario")
check("x axis: racks[0].mass [kg]; one curve per table" in notes, "mass on the x axis: %s" % notes)
check(any("rack/worst_band_ratio: 1 of 3 cases EXCEED the requirement (case_0000)" in n for n in notes),
      "one ok case of three above the requirement: %s" % notes)
fig.savefig(os.path.join(outdir, "memory_sweep.png"))

# A frequency response as a dict (what arisim.freqresp returns): 1/(1 - (f/f0)^2), f0 = 0.1 Hz.
fr = np.sort(np.append(np.geomspace(1e-3, 10, 200), 0.1))
h = 1 / (1 - (fr / 0.1) ** 2 + 0.02j * fr / 0.1)
fig = plot.bode({"frequency_hz": fr, "magnitude_db": 20 * np.log10(abs(h)), "phase_deg": np.degrees(np.angle(h)),
                 "input": "station.accel.x", "output": "rack.accel.x", "scenario": "memory_rack"})
check(fig._suptitle.get_text().startswith("memory_rack"), "Bode titled by the scenario name")
peak = max(fig.axes[0].get_lines()[0].get_ydata())
check(abs(peak - 20 * math.log10(1 / 0.02)) < 0.5, "resonance peak %.2f dB, expected 1/(2 zeta) = 34.0 dB" % peak)
fig.savefig(os.path.join(outdir, "memory_bode.png"))
print("all checks passed")
