"""arisim.run's arrays equal, bit for bit, the datasets `arisim run` writes
(baseline_passive and baseline_aris), held in memory or written with output=;
arisim.open reads the same; units and frames are the file's attributes."""
import os
import tempfile
import unittest

import numpy as np

import arisim
from common import cli, h5_datasets, scenario

DURATION = 5.0  # [s]: short runs; the comparison is exact whatever the length


class RunEqualsCli(unittest.TestCase):
    def check(self, name):
        with tempfile.TemporaryDirectory() as tmp:
            ref_file = os.path.join(tmp, "cli.h5")
            cli("run", scenario(name), "--duration", DURATION, "-o", ref_file, "--no-progress")
            ref = h5_datasets(ref_file)
            mem = arisim.run(scenario(name), duration=DURATION, notice=None)
            out_file = os.path.join(tmp, "py.h5")
            written = arisim.run(scenario(name), duration=DURATION, output=out_file, notice=None)
            opened = arisim.open(ref_file)
            self.assertTrue(mem.complete and written.complete and opened.complete)
            self.assertEqual(mem.file, "")
            self.assertEqual(written.file, out_file)
            self.assertEqual(sorted(ref), mem.names())
            self.assertGreater(len(ref), 5)
            py_file = h5_datasets(out_file)
            for k, v in ref.items():
                for label, got in (("in memory", mem[k]), ("output=", written[k]), ("open", opened[k]),
                                   ("file written by output=", py_file[k])):
                    self.assertEqual(got.shape, v.shape, "%s %s" % (label, k))
                    # bit for bit: the same bytes, NaN included
                    self.assertEqual(np.ascontiguousarray(got, dtype=v.dtype).tobytes(), v.tobytes(), "%s %s" % (label, k))
            n = int(round(DURATION * mem.scenario["output"]["rate"])) + 1
            self.assertEqual(mem.time.shape, (n,))
            self.assertEqual(mem.time[-1], DURATION)
            self.assertEqual(mem.units("rack/specific_force_cm"), "m/s^2")
            self.assertTrue(mem.frame("rack/specific_force_cm"))
            self.assertEqual(mem.attrs()["model"], "full")
            self.assertEqual(mem.scenario["duration"], DURATION)
            return mem

    def test_baseline_passive(self):
        r = self.check("baseline_passive.yaml")
        self.assertIn("rack/specific_force_cm", r)
        self.assertEqual(r["/rack/specific_force_cm"].shape[1], 3)

    def test_baseline_aris(self):
        r = self.check("baseline_aris.yaml")
        self.assertTrue(any(n.startswith("aris/") for n in r.names()))

    def test_missing_dataset_is_a_key_error(self):
        res = arisim.run(scenario("baseline_passive.yaml"), duration=0.5, notice=None)
        with self.assertRaises(KeyError):
            res["rack/no_such_thing"]


if __name__ == "__main__":
    unittest.main()
