"""Ctrl-C (SIGINT) during arisim.sweep: the call returns the table of the cases
finished, marked interrupted and incomplete (a RuntimeWarning says so), the
table file keeps them, the process goes on (a run after it completes) and exits
by itself (nothing hangs), and a second call resumes the sweep instead of
starting over."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

from common import scenario

CASES = 4

CHILD = textwrap.dedent("""
    import json, sys, warnings
    import arisim
    spec, out = sys.argv[1], sys.argv[2]
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        print("started", flush=True)
        t = arisim.sweep(spec, output=out, jobs=1, quiet=False)
    after = arisim.run(sys.argv[3], duration=1, notice=None)  # the process goes on: the stop is cleared
    print(json.dumps({"after_complete": after.complete, "interrupted": t.interrupted, "complete": t.complete, "total": t.total, "ran": t.ran,
                      "skipped": t.skipped, "status": list(t["status"]), "warned": [str(x.message) for x in w]}))
""")


class SweepInterrupt(unittest.TestCase):
    def test_sigint_keeps_the_partial_table(self):
        with tempfile.TemporaryDirectory() as tmp:
            spec = os.path.join(tmp, "masses.yaml")
            # cases long enough (about a second each with dopri5) to be interrupted in the second one
            with open(spec, "w") as f:
                f.write("base: %s\nduration: 300 s\noverrides:\n  - output.rate=20 Hz\n  - integrator.method=dopri5\n"
                        "study:\n  grid:\n"
                        "    racks[0].mass: [%s]\n" % (scenario("baseline_passive.yaml"),
                                                       ", ".join("%d kg" % (600 + 20 * i) for i in range(CASES))))
            out = os.path.join(tmp, "masses.h5")
            child = os.path.join(tmp, "child.py")
            with open(child, "w") as f:
                f.write(CHILD)
            p = subprocess.Popen([sys.executable, child, spec, out,
                                  scenario("baseline_passive.yaml")],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True, env=os.environ)
            self.assertEqual(p.stdout.readline().strip(), "started")
            # a SIGINT while the second case runs: once the first one's line ("[1/4] ...") is printed
            for line in p.stderr:
                if line.startswith("[1/"):
                    break
            time.sleep(0.3)
            p.send_signal(signal.SIGINT)
            try:
                stdout, stderr = p.communicate(timeout=120)
            except subprocess.TimeoutExpired:
                p.kill()
                self.fail("the interrupted sweep did not return within 120 s")
            self.assertEqual(p.returncode, 0, stderr)
            r = json.loads(stdout.strip().splitlines()[-1])
            print("interrupted sweep:", {k: r[k] for k in ("ran", "total", "interrupted")})
            self.assertTrue(r["interrupted"], r)
            self.assertTrue(r["after_complete"], r)
            self.assertFalse(r["complete"], r)
            self.assertEqual(r["total"], CASES)
            self.assertGreaterEqual(r["ran"], 1, r)
            self.assertLess(r["ran"], CASES, r)
            self.assertTrue(any("interrupted" in m for m in r["warned"]), r)
            done = [s for s in r["status"] if s == "ok"]
            self.assertEqual(len(done), r["ran"], r)
            # the table on disk holds them; a second call runs only the rest
            import arisim
            t = arisim.sweep(spec, output=out, jobs=2)
            self.assertTrue(t.complete)
            self.assertFalse(t.interrupted)
            self.assertEqual(t.skipped, r["ran"])
            self.assertEqual(t.skipped + t.ran, CASES)
            self.assertEqual(list(t["status"]), ["ok"] * CASES)


if __name__ == "__main__":
    unittest.main()
