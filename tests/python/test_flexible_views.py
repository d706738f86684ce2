"""A flexible station's node channels and mode labels through the Python package:
the names pass through to the same library functions as `arisim freqresp` and
`arisim modes`, so the results equal the commands' JSON, and the names are
refused where the station has no nodes."""
import json
import os
import tempfile
import unittest

import numpy as np

import arisim
from common import cli

FLEXIBLE = """
name: flex_views
duration: 10 s
orbit: {altitude: 400 km, eccentricity: 0}
station:
  mode: flexible
  mass: 2.0e4 kg
  inertia: {diagonal: [1e7, 1e7, 1e7], unit: kg*m^2}
  nodes:
    - {name: site, position: [0 m, 0 m, 0 m]}
  modes:
    - frequency: 3 Hz
      damping_ratio: 0.01
      modal_mass: 5.0e3 kg
      shape:
        site: {translation: [1.0, 0.0, 0.0], rotation: [0 rad/m, 0 rad/m, 0 rad/m]}
racks:
  - name: rack
    mass: 800 kg
    inertia: {diagonal: [200, 200, 100], unit: kg*m^2}
umbilicals:
  - name: umbilical
    rack: rack
    k_translation: [3e4 N/m, 5.1e4 N/m, 6.9e4 N/m]
    k_rotation: [100 N*m/rad, 100 N*m/rad, 100 N*m/rad]
"""


class FlexibleViews(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.tmp.name, "flex_views.yaml")
        with open(cls.path, "w") as f:
            f.write(FLEXIBLE)
        cls.sc = arisim.Scenario.load(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_node_channels_equal_the_command(self):
        h = arisim.freqresp(self.sc, "station.node.site.force.x", "station.node.site.accel.x", model="full",
                            fmin=0.5, fmax=5.0, points=7)
        ref = json.loads(cli("freqresp", self.path, "--model", "full", "--input", "station.node.site.force.x",
                             "--output", "station.node.site.accel.x", "--fmin", "0.5 Hz", "--fmax", "5 Hz",
                             "--points", "7", "--json").stdout)
        self.assertEqual((h["input"], h["output"], h["units"]),
                         ("station.node.site.force.x", "station.node.site.accel.x", "(m/s^2)/N"))
        np.testing.assert_array_equal(h["magnitude"], ref["magnitude"])
        np.testing.assert_array_equal(h["phase_deg"], ref["phase_deg"])

    def test_mode_labels_equal_the_command(self):
        m = arisim.modes(self.sc, model="full")
        ref = json.loads(cli("modes", self.path, "--model", "full", "--json").stdout)
        self.assertEqual(list(m["dominant"]), ref["dominant"])
        self.assertIn("station", ref["dominant"])
        for part in ("station", "rack", "controller"):
            np.testing.assert_array_equal(m["share"][part], ref["share"][part])

    def test_node_channels_refused_by_the_thesis_model(self):
        with self.assertRaises(arisim.InputError) as cm:
            arisim.freqresp(self.sc, "station.node.site.force.x", "rack.accel.x")
        self.assertEqual(cm.exception.key, "--input")
        self.assertIn("--model full", str(cm.exception))
        with self.assertRaises(arisim.InputError) as cm:
            arisim.freqresp(self.sc, "station.node.pump.force.x", "rack.accel.x", model="full")
        self.assertIn("known nodes: site", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
