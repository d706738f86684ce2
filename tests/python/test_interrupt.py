"""A run stopped by KeyboardInterrupt (from the progress callback, or Ctrl-C as
SIGINT) returns cleanly with the samples so far, marked incomplete; a file
output is kept and flagged incomplete; another exception from the callback
propagates."""
import os
import signal
import tempfile
import threading
import unittest
import warnings

import arisim
from common import scenario

FULL = 5000.0  # [s] long enough that an interrupt lands mid-run (200 s of baseline_passive
# takes about 0.3 s on an idle machine, less than the SIGINT timer below)


class Interrupt(unittest.TestCase):
    def interrupted_run(self, **kw):
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter("always")
            r = arisim.run(scenario("baseline_passive.yaml"), duration=FULL, notice=None, **kw)
        self.assertTrue(any("interrupted" in str(x.message) for x in w))
        self.assertFalse(r.complete)
        self.assertTrue(r.interrupted)
        self.assertTrue(r.status.startswith("incomplete"), r.status)
        n = len(r.time)
        self.assertGreater(n, 0)
        self.assertLess(r.time[-1], FULL)
        for name in r.names():  # every series stops at the same sample
            if r[name].ndim >= 1 and r[name].shape[0] > 1:
                self.assertEqual(r[name].shape[0], n, name)
        return r

    def test_keyboard_interrupt_from_progress(self):
        calls = []

        def progress(t, t_end):
            calls.append(t)
            self.assertEqual(t_end, FULL)
            if len(calls) == 3:
                raise KeyboardInterrupt
        self.interrupted_run(progress=progress)
        self.assertEqual(len(calls), 3)  # no call after the stop

    def test_sigint_stops_the_run(self):
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        try:
            self.interrupted_run()
        finally:
            timer.cancel()

    def test_file_output_is_kept_flagged_incomplete(self):
        def progress(t, t_end):
            if t > 1.0:
                raise KeyboardInterrupt
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "stopped.h5")
            r = self.interrupted_run(progress=progress, output=out)
            # the target is written only by a complete run: the stopped run is in its working file
            self.assertFalse(os.path.exists(out))
            f = arisim.open(out + ".partial")
            self.assertFalse(f.complete)
            self.assertEqual(f.time.tobytes(), r.time.tobytes())

    def test_other_exception_propagates(self):
        def progress(t, t_end):
            raise ZeroDivisionError("from the callback")
        with self.assertRaises(ZeroDivisionError):
            arisim.run(scenario("baseline_passive.yaml"), duration=FULL, progress=progress, notice=None)


if __name__ == "__main__":
    unittest.main()
