"""jobs= of freqresp(method="sine") and rme: the sine dwells on several threads
give the numbers of one thread, bit for bit, and those of `arisim freqresp
--method sine --jobs 1`."""
import json
import unittest

import numpy as np

import arisim
from common import cli, scenario

ARIS = scenario("baseline_aris.yaml")


class ParallelDwells(unittest.TestCase):
    def test_freqresp_sine_jobs(self):
        args = dict(method="sine", fmin=0.2, fmax=1.0, points=3, periods=3)
        one = arisim.freqresp(ARIS, "station.accel.x", "rack.accel.x", jobs=1, **args)
        two = arisim.freqresp(ARIS, "station.accel.x", "rack.accel.x", jobs=2, **args)
        for k in ("frequency_hz", "magnitude", "magnitude_db", "phase_deg", "response"):
            np.testing.assert_array_equal(one[k], two[k], k)
        ref = json.loads(cli("freqresp", ARIS, "--input", "station.accel.x", "--output", "rack.accel.x",
                             "--method", "sine", "--fmin", "0.2 Hz", "--fmax", "1 Hz", "--points", "3",
                             "--periods", "3", "--jobs", "1", "--json").stdout)
        np.testing.assert_array_equal(two["magnitude"], np.array(ref["magnitude"]))
        # physics: the nonlinear dwell is the linearised full model to 0.05 dB at this small amplitude
        lin = arisim.freqresp(ARIS, "station.accel.x", "rack.accel.x", model="full",
                              frequencies=list(two["frequency_hz"]))
        np.testing.assert_allclose(two["magnitude_db"], lin["magnitude_db"], atol=0.05)

    def test_rme_jobs(self):
        args = dict(bands=[20], axes="x", settle=10.0, fit=20.0)
        one = arisim.rme(ARIS, jobs=1, **args)
        two = arisim.rme(ARIS, jobs=2, **args)
        for key in ("flight_db", "thesis_db", "full_db"):
            np.testing.assert_array_equal(one["axes"]["x"][key], two["axes"]["x"][key], key)
        self.assertEqual(one["rms"], two["rms"])
        self.assertTrue(np.isfinite(two["axes"]["x"]["full_db"]).all())


if __name__ == "__main__":
    unittest.main()
