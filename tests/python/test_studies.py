"""modes, freqresp, analyze, terms, rme and sweep return what the commands'
--json print (or, for sweep, the table it writes), as numpy arrays; and a
physics check: the passive rack's transmissibility is 1 (0 dB) far below its
first mode."""
import json
import os
import tempfile
import unittest

import numpy as np

import arisim
from common import cli, h5_datasets, scenario, ROOT

PASSIVE = scenario("baseline_passive.yaml")
ARIS = scenario("baseline_aris.yaml")


class Studies(unittest.TestCase):
    def test_modes_equals_cli(self):
        m = arisim.modes(ARIS)
        ref = json.loads(cli("modes", ARIS, "--json").stdout)
        for k in ("undamped_hz", "damped_hz", "damping_ratio"):
            np.testing.assert_array_equal(m[k], np.array(ref[k]), k)
        np.testing.assert_array_equal(m["shapes"], np.array(ref["shapes"]))
        self.assertEqual((m["model"], m["loop"], m["rack"], m["dofs"]), (ref["model"], ref["loop"], ref["rack"], ref["dofs"]))

    def test_freqresp_equals_cli(self):
        h = arisim.freqresp(PASSIVE, "station.accel.x", "rack.accel.x", fmin=1e-3, fmax=1.0, points=50)
        ref = json.loads(cli("freqresp", PASSIVE, "--input", "station.accel.x", "--output", "rack.accel.x",
                             "--fmin", "1e-3", "--fmax", "1", "--points", "50", "--json").stdout)
        for k in ("frequency_hz", "magnitude", "magnitude_db", "phase_deg"):
            np.testing.assert_array_equal(h[k], np.array(ref[k]), k)
        self.assertEqual(h["units"], ref["units"])
        np.testing.assert_allclose(np.abs(h["response"]), h["magnitude"], rtol=1e-12)
        # physics: far below the umbilical modes the rack follows the station (|H| -> 1)
        self.assertAlmostEqual(h["magnitude"][0], 1.0, delta=1e-3)

    def test_analyze_result_equals_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run.h5")
            r = arisim.run(PASSIVE, duration=20, output=out, notice=None)
            a = arisim.analyze(r)
            ref = json.loads(cli("analyze", out, "--json", "--no-write").stdout)
            f = arisim.analyze(out)
        self.assertEqual([s["name"] for s in a["signals"]], [s["name"] for s in ref["signals"]])
        for got, want, fs in zip(a["signals"], ref["signals"], f["signals"]):
            for k in ("band_center_hz", "band_rms_ug", "ratio"):
                w = np.array([np.nan if v is None else v for v in want[k]], dtype=float)
                np.testing.assert_array_equal(got[k], w, k)
                np.testing.assert_array_equal(fs[k], w, k)
            self.assertEqual(got["psd_m2s4_per_hz"].shape[1], 3)

    def test_terms_shape(self):
        t = arisim.terms(PASSIVE, duration=4, jobs=2)
        self.assertEqual(t["cases"][0], "all_terms")
        self.assertTrue(t["terms"])
        row = t["terms"][0]
        self.assertIsInstance(row["band_ratio"], np.ndarray)
        self.assertEqual(row["band_ratio"].shape, row["band_center_hz"].shape)

    def test_rme_thesis_equals_cli(self):
        r = arisim.rme(ARIS, full=False, bands=[15, 20], axes="x")
        ref = json.loads(cli("rme", ARIS, "--no-full", "--bands", "15,20", "--axes", "x", "--json").stdout)
        np.testing.assert_array_equal(r["center_hz"], [b["center_hz"] for b in ref["bands"]])
        np.testing.assert_array_equal(r["axes"]["x"]["thesis_db"], [b["thesis_db"]["x"] for b in ref["bands"]])
        np.testing.assert_array_equal(r["axes"]["x"]["flight_db"], [b["flight_db"]["x"] for b in ref["bands"]])
        self.assertEqual(list(r["band"]), [15, 20])
        with self.assertRaises(arisim.InputError) as cm:
            arisim.rme(ARIS, full=False, bands=[3])
        self.assertEqual(cm.exception.key, "--bands")

    def test_sweep_equals_cli_table(self):
        with tempfile.TemporaryDirectory() as tmp:
            spec = os.path.join(tmp, "small.yaml")
            with open(spec, "w") as f:
                f.write("base: %s\nduration: 4 s\noverrides:\n  - output.rate=20 Hz\n"
                        "study:\n  grid:\n    racks[0].mass: [700 kg, 800 kg]\n" % PASSIVE)
            t = arisim.sweep(spec, output=os.path.join(tmp, "py.h5"), jobs=1)
            cli("sweep", spec, "-o", os.path.join(tmp, "cli.h5"), "--jobs", "1", "--quiet")
            ref = h5_datasets(os.path.join(tmp, "cli.h5"))
        self.assertTrue(t.complete)
        self.assertEqual(t.total, 2)
        self.assertEqual(list(t["status"]), ["ok", "ok"])
        np.testing.assert_array_equal(t["param/racks[0].mass"], [700.0, 800.0])
        for k, v in ref.items():
            if k.startswith("cases/") and not k.endswith("wall_time_s"):
                got = t[k[len("cases/"):]]
                np.testing.assert_array_equal(got, v.reshape(got.shape), k)


if __name__ == "__main__":
    unittest.main()
