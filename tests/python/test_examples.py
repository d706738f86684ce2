"""Every script in examples/python/ runs (short settings: ARISIM_EXAMPLE_QUICK=1)
and says what it should: the PNG figures are written and non-empty; the Bode
comparison finds thesis and full within 1 dB (docs/linear-model.md)."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

from common import ROOT

EXAMPLES = os.path.join(ROOT, "examples", "python")


def run_example(name, *args, cwd):
    env = dict(os.environ, ARISIM_EXAMPLE_QUICK="1", MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name)] + list(args), cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s\n%s" % (name, p.returncode, p.stdout, p.stderr))
    return p.stdout


class Examples(unittest.TestCase):
    def test_every_example_is_tested(self):
        self.assertEqual(sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".py")),
                         ["bode_thesis_vs_full.py", "monte_carlo.py", "term_significance.py"])

    def test_term_significance(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = run_example("term_significance.py", "--position", "0 m, 8 m, 1 m", cwd=tmp)
        self.assertIn("at [0.000, 8.000, 1.000] m", out)
        self.assertRegex(out, r"tidal_gravity\s+[0-9.e+-]+")

    def test_monte_carlo(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = run_example("monte_carlo.py", "--samples", "3", "-o", "mc.png", cwd=tmp)
            self.assertGreater(os.path.getsize(os.path.join(tmp, "mc.png")), 1000)
        self.assertRegex(out, r"3 samples of .*worst band ratio median [0-9.e+-]+")

    def test_bode(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = run_example("bode_thesis_vs_full.py", "-o", "bode.png", cwd=tmp)
            self.assertGreater(os.path.getsize(os.path.join(tmp, "bode.png")), 1000)
        m = re.search(r"largest \|full - thesis\| = ([0-9.e+-]+) dB", out)
        self.assertIsNotNone(m, out)
        self.assertLess(float(m.group(1)), 1.0)


if __name__ == "__main__":
    unittest.main()
