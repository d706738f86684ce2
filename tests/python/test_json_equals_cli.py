"""The studies' results in Python are the commands' --json, field for field:
the same keys (plus the few the JSON has no room for, named here) and the same
values (lists of numbers as numpy arrays, null as NaN), because both come from
the same builder.  Also `freqresp(method="sine")` against `arisim freqresp
--method sine`, and (physics) the sine dwell on the nonlinear model against the
linearised model's response."""
import json
import os
import tempfile
import unittest

import numpy as np

import arisim
from common import cli, scenario

PASSIVE = scenario("baseline_passive.yaml")
ARIS = scenario("baseline_aris.yaml")


def same(test, got, want, extras, path=""):
    """got (the Python result) equals want (json.loads of the command's stdout): at every dict the
    keys are want's plus exactly extras[path] ("" the top, "signals[]" each item of signals, ...)."""
    if isinstance(want, dict):
        test.assertIsInstance(got, dict, path)
        extra = extras.get(path, set())
        test.assertEqual(set(got) - extra, set(want), "keys at '%s'" % path)
        test.assertTrue(extra <= set(got), "extras at '%s': %s" % (path, extra - set(got)))
        for k in want:
            same(test, got[k], want[k], extras, (path + "." if path else "") + k)
    elif isinstance(want, list) and want and all(
            x is None or (isinstance(x, (int, float)) and not isinstance(x, bool)) for x in want):
        test.assertIsInstance(got, np.ndarray, path)
        np.testing.assert_array_equal(got, np.array([np.nan if x is None else x for x in want], dtype=float),
                                      path)
    elif isinstance(want, list) and want and all(isinstance(x, list) for x in want) and isinstance(got, np.ndarray):
        np.testing.assert_array_equal(got, np.array([[np.nan if x is None else x for x in row] for row in want],
                                                    dtype=float), path)
    elif isinstance(want, list):
        test.assertEqual(len(got), len(want), path)
        for g, w in zip(got, want):
            same(test, g, w, extras, path + "[]")
    else:
        test.assertEqual(type(got), type(want), path)
        test.assertEqual(got, want, path)


class JsonEqualsCli(unittest.TestCase):
    def test_terms(self):
        t = arisim.terms(PASSIVE, duration=4, discard=1, jobs=2)
        ref = json.loads(cli("terms", PASSIVE, "--duration", "4 s", "--discard", "1 s", "--jobs", "2", "--json").stdout)
        same(self, t, ref, {"": {"cases"}})
        self.assertEqual(t["cases"][0], "all_terms")
        self.assertEqual({r["name"] for r in t["terms"]}, set(t["cases"][1:]))
        # the fields the field-by-field binding lacked
        for k in ("rule", "window", "axes"):
            self.assertIn(k, t)
        for k in ("quasi_steady_verdict", "thesis_ratio", "peak_axes_ug", "vibratory_rms_axes_ug"):
            self.assertIn(k, t["terms"][0])
        self.assertEqual(t["terms"][0]["peak_axes_ug"].shape, (3,))

    def test_analyze(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run.h5")
            r = arisim.run(PASSIVE, duration=20, output=out, notice=None)
            ref = json.loads(cli("analyze", out, "--json", "--no-write").stdout)
            extras = {"": {"warnings"}, "signals[]": {"psd_frequency_hz", "psd_m2s4_per_hz"}}
            same(self, arisim.analyze(out), ref, extras)              # the file
            same(self, arisim.analyze(arisim.open(out)), ref, extras)  # its Result
            mem = arisim.analyze(r)                                   # the run's Result (file: "")
            mem["file"] = out
            same(self, mem, ref, extras)
            one = arisim.analyze(out, signal="rack/specific_force_cm", from_time=5, to_time=15)
            ref1 = json.loads(cli("analyze", out, "--json", "--no-write", "--signal", "/rack/specific_force_cm",
                                  "--from", "5 s", "--to", "15 s").stdout)
            same(self, one, ref1, extras)
        self.assertEqual(one["signals"][0]["window"]["from_s"], 5.0)

    def test_rme(self):
        r = arisim.rme(ARIS, full=False, bands=[15, 20, 25], axes="xz")
        ref = json.loads(cli("rme", ARIS, "--no-full", "--bands", "15,20,25", "--axes", "xz", "--json").stdout)
        same(self, r, ref, {"": {"center_hz", "band", "has_amplitude", "axes"}})
        # the per-axis arrays are the bands' values
        np.testing.assert_array_equal(r["axes"]["z"]["thesis_db"], [b["thesis_db"]["z"] for b in ref["bands"]])
        self.assertEqual(r["axes"]["x"]["rms"]["thesis"], ref["rms"]["thesis"]["x"])

    def test_modes(self):
        m = arisim.modes(ARIS)
        same(self, m, json.loads(cli("modes", ARIS, "--json").stdout), {"": {"notes"}})

    def test_freqresp_linear(self):
        h = arisim.freqresp(ARIS, "station.accel.z", "rack.accel.z", fmin=1e-3, fmax=1.0, points=30, model="full")
        ref = json.loads(cli("freqresp", ARIS, "--input", "station.accel.z", "--output", "rack.accel.z", "--model",
                             "full", "--fmin", "1e-3 Hz", "--fmax", "1 Hz", "--points", "30", "--json").stdout)
        same(self, h, ref, {"": {"response", "description", "notes", "method"}})

    def test_resolved_scenario(self):
        sc = arisim.Scenario.load(PASSIVE).set("racks[0].mass", "30 slug")
        ref = json.loads(cli("validate", PASSIVE, "--set", "racks[0].mass=30 slug").stdout)
        self.assertEqual(sc.resolved(), ref)

    def test_freqresp_sine_equals_cli(self):
        args = dict(fmin=0.2, fmax=0.5, points=2, periods=2)
        h = arisim.freqresp(PASSIVE, "station.accel.x", "rack.accel.x", method="sine", **args)
        ref = json.loads(cli("freqresp", PASSIVE, "--input", "station.accel.x", "--output", "rack.accel.x",
                             "--method", "sine", "--fmin", "0.2 Hz", "--fmax", "0.5 Hz", "--points", "2",
                             "--periods", "2", "--json").stdout)
        same(self, h, ref, {"": {"response", "description", "notes", "method"}})
        self.assertEqual((h["method"], h["model"]), ("sine", "full"))
        np.testing.assert_allclose(np.abs(h["response"]), h["magnitude"], rtol=1e-12)
        # physics: 1e-6 g-level excitation of a linear-elastic rack: the nonlinear model's dwell
        # reproduces the linearised model's |H| and phase
        lin = arisim.freqresp(PASSIVE, "station.accel.x", "rack.accel.x", model="full", frequencies=h["frequency_hz"])
        np.testing.assert_allclose(h["magnitude"], lin["magnitude"], rtol=1e-3)
        np.testing.assert_allclose(h["phase_deg"], lin["phase_deg"], atol=0.1)
        with self.assertRaises(arisim.InputError) as cm:
            arisim.freqresp(PASSIVE, "station.accel.x", "rack.accel.x", method="sine", model="thesis")
        self.assertEqual(cm.exception.key, "--model")
        with self.assertRaises(arisim.InputError) as cm:
            arisim.freqresp(PASSIVE, "station.accel.x", "rack.accel.x", method="sine", amplitude="3 N", points=1)
        self.assertEqual(cm.exception.key, "--amplitude")


if __name__ == "__main__":
    unittest.main()
