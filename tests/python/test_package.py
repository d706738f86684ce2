"""The package itself: `import arisim` needs neither matplotlib nor h5py
(arisim.plot is imported on first use), options are checked as the commands
check them (InputError with the option as key), and the three run models
start from the same equilibrium."""
import subprocess
import sys
import unittest

import numpy as np

import arisim
from common import scenario


class Package(unittest.TestCase):
    def test_import_needs_no_matplotlib(self):
        code = "import sys, arisim; print('matplotlib' in sys.modules, 'h5py' in sys.modules)"
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
        self.assertEqual(out.split(), ["False", "False"])

    def test_public_names(self):
        for n in arisim.__all__:
            if n != "plot":
                self.assertTrue(hasattr(arisim, n), n)
        self.assertTrue(issubclass(arisim.InputError, ValueError))
        self.assertTrue(issubclass(arisim.RunError, RuntimeError))

    def test_bad_options_are_input_errors(self):
        sc = scenario("baseline_passive.yaml")
        for call, key in ((lambda: arisim.run(sc, duration=1, model="bogus"), "--model"),
                          (lambda: arisim.modes(sc, thesis_terms="on"), "--thesis-terms"),
                          (lambda: arisim.freqresp(sc, "station.accel.x", "rack.accel.x", units="imperial"), "--units")):
            with self.assertRaises(arisim.InputError) as cm:
                call()
            self.assertEqual(cm.exception.key, key)

    def test_models_start_at_the_same_equilibrium(self):
        # the thesis and linearized runs and the full run share the scenario's
        # equilibrium: the first sample's CM specific force agrees to 1e-3 ug
        f0 = {}
        for m in ("full", "thesis", "linearized"):
            r = arisim.run(scenario("baseline_passive.yaml"), duration=1, model=m, notice=None)
            self.assertEqual(r.model, m)
            f0[m] = r["rack/specific_force_cm"][0]
        for m in ("thesis", "linearized"):
            np.testing.assert_allclose(f0[m], f0["full"], atol=1e-3 * 9.80665e-6, err_msg=m)

    def test_runs_on_threads_in_a_fresh_process(self):
        # runs on threads that release the GIL, ending close together, the
        # first ones in the process (numpy's API set up once, at import):
        # they finish, and equal the same run on the main thread
        code = ("import arisim, sys, numpy as np\n"
                "from concurrent.futures import ThreadPoolExecutor\n"
                "f = lambda i: arisim.run(sys.argv[1], duration=1, notice=None)['rack/specific_force_cm']\n"
                "with ThreadPoolExecutor(4) as p: out = list(p.map(f, range(8)))\n"
                "ref = f(0)\n"
                "print(all(np.array_equal(o, ref) for o in out))\n")
        p = subprocess.run([sys.executable, "-c", code, scenario("baseline_passive.yaml")], capture_output=True,
                           text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout.split(), ["True"])

    def test_notices_reach_the_callback(self):
        got = []
        arisim.run(scenario("baseline_passive.yaml"), duration=0.5, notice=got.append)
        self.assertTrue(all(isinstance(s, str) for s in got))


if __name__ == "__main__":
    unittest.main()
