"""arisim from Python: scenarios, runs and studies with numpy results.

The simulator's embedding façade (include/arisim/arisim.hpp) bound with
pybind11.  Every function does what the arisim command of the same name does,
through the same library code, and returns what its --json prints, as Python
objects with numpy arrays (docs/python.md):

    import arisim
    sc = arisim.Scenario.load("scenarios/baseline_passive.yaml")
    sc.set("racks[0].mass", "30 slug")            # as --set "racks[0].mass=30 slug"
    r = arisim.run(sc, duration=10)                # arisim run, held in memory
    f = r["rack/specific_force_cm"]                # numpy (N, 3), m/s^2, rack axes
    h = arisim.freqresp(sc, "station.accel.x", "rack.accel.x")

Units: SI (m, s, kg, N, rad), micro-g where a name says so (_ug).  Bad input
raises arisim.InputError (file, line, key, reason); a failed run raises
arisim.RunError.  arisim.plot (matplotlib) is imported on first use.
"""

import json as _json
import os as _os
import sys as _sys
import tempfile as _tempfile
import warnings as _warnings

import numpy as _numpy

from . import _arisim
from ._arisim import InputError, RunError

__all__ = [
    "InputError", "RunError", "Scenario", "Result", "SweepTable",
    "run", "open", "modes", "freqresp", "terms", "analyze", "rme", "sweep", "plot",
]


def __getattr__(name):
    # arisim.plot needs matplotlib: imported when first used, so that
    # `import arisim` works without it
    if name == "plot":
        import importlib
        module = importlib.import_module(".plot", __name__)
        globals()["plot"] = module
        return module
    raise AttributeError("module 'arisim' has no attribute %r" % name)


def _input_error(key, reason):
    """An InputError for an option given to a function (no file, no line)."""
    e = InputError("%s: %s" % (key, reason))
    e.file, e.line, e.key, e.reason = "", 0, key, reason
    return e


def _value_text(value):
    """A --set value as YAML text: strings as given ("30 slug"), others as YAML/JSON."""
    if isinstance(value, str):
        return value
    return _json.dumps(value)


def _yaml_text(d):
    try:
        import yaml
        return yaml.safe_dump(d, sort_keys=False, default_flow_style=False)
    except ImportError:  # JSON is YAML
        return _json.dumps(d, indent=2)


class Scenario:
    """A validated scenario (a value: set() changes this one only; copy() for another).

    Scenario.load(path), Scenario.from_yaml(text), Scenario.from_dict(d).
    """

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, path):
        """Reads and validates a YAML scenario file (relative CSV paths resolve against its folder)."""
        return cls(_arisim.Scenario.load(_os.fspath(path)))

    @classmethod
    def from_yaml(cls, text, name=""):
        """The same from YAML text; `name` is the file name errors give (its folder resolves CSV paths)."""
        return cls(_arisim.Scenario.from_yaml(text, name))

    @classmethod
    def from_dict(cls, d, name=""):
        """The same from a dict of the YAML document (values with units as strings: "30 slug")."""
        return cls.from_yaml(_yaml_text(d), name)

    def set(self, key, value):
        """Overrides one value as `--set KEY=VALUE` does ("racks[0].mass", "30 slug"); returns self.

        On an error (InputError) the scenario is unchanged."""
        self._core.set(key, _value_text(value))
        return self

    def resolved(self):
        """The resolved scenario in SI, every field: the JSON `arisim validate` prints, as a dict."""
        return _json.loads(self._core.resolved_json())

    def summary(self):
        """The readable summary `arisim validate` prints."""
        return self._core.summary()

    def copy(self):
        return Scenario(self._core.copy())

    @property
    def name(self):
        return self._core.name()

    @property
    def duration(self):
        """[s]"""
        return self._core.duration()

    @property
    def file(self):
        """The scenario file ("" for from_yaml/from_dict without a name)."""
        return self._core.source_file()

    @property
    def overrides(self):
        """The "KEY=VALUE" overrides set, in order."""
        return list(self._core.overrides())

    @property
    def racks(self):
        """The rack names."""
        return list(self._core.rack_names())

    def __repr__(self):
        return "arisim.Scenario(%r, file=%r, overrides=%r)" % (self.name, self.file, self.overrides)


def _core(scenario):
    if isinstance(scenario, Scenario):
        return scenario._core
    if isinstance(scenario, dict):
        return Scenario.from_dict(scenario)._core
    return Scenario.load(scenario)._core


class Result:
    """A run's output: every dataset of the HDF5 file as a numpy array.

    r["rack/specific_force_cm"] (names = the HDF5 dataset paths without the
    leading '/'), r.names(), r.units(name), r.frame(name), r.attrs(obj="")
    (the attributes of an HDF5 object; "" the root), r.time, r.complete,
    r.status, r.scenario (the resolved scenario, a dict), r.file ("" in memory).
    """

    def __init__(self, d):
        self._d = d
        self._datasets = d["datasets"]
        self._scenario = None

    @staticmethod
    def _key(name):
        return name[1:] if name.startswith("/") else name

    def __getitem__(self, name):
        try:
            return self._datasets[self._key(name)][0]
        except KeyError:
            raise KeyError("no dataset %r in %s (r.names() lists them)" % (name, self.file or "the result")) from None

    def __contains__(self, name):
        return self._key(name) in self._datasets

    def names(self):
        """Every dataset name, sorted."""
        return sorted(self._datasets)

    keys = names

    def _meta(self, name, i):
        self[name]  # KeyError with the message
        return self._datasets[self._key(name)][i]

    def units(self, name):
        return self._meta(name, 1)

    def frame(self, name):
        return self._meta(name, 2)

    def description(self, name):
        return self._meta(name, 3)

    def attrs(self, obj=""):
        """The attributes of an HDF5 object ("" the root, "aris", ...) as a dict."""
        return dict(self._d["attributes"].get(self._key(obj), {}))

    @property
    def time(self):
        """Sample times [s]."""
        return self["time"]

    @property
    def complete(self):
        """False when the run stopped early (Ctrl-C, a stop, a failure): the arrays hold the samples up to it."""
        return bool(self._d["complete"])

    @property
    def interrupted(self):
        """True when this call was stopped by KeyboardInterrupt (Ctrl-C)."""
        return bool(self._d.get("interrupted", False))

    @property
    def status(self):
        return self._d["status"]

    @property
    def model(self):
        return self._d["model"]

    @property
    def file(self):
        """The HDF5 file read or written ("" when the run was held in memory)."""
        return self._d["file"]

    @property
    def scenario(self):
        """The resolved scenario (SI) the run used, as a dict (`arisim validate`'s JSON)."""
        if self._scenario is None:
            text = self._d["scenario_json"]
            self._scenario = _json.loads(text) if text else {}
        return self._scenario

    @property
    def program_version(self):
        return self._d["program_version"]

    @property
    def git_commit(self):
        return self._d["git_commit"]

    @property
    def wall_seconds(self):
        """Wall time of this run [s] (0 for arisim.open)."""
        return self._d["wall_seconds"]

    def __repr__(self):
        n = len(self._datasets["time"][0]) if "time" in self._datasets else 0
        return "arisim.Result(%s, %d samples, %d datasets, %s)" % (
            self.file or "in memory", n, len(self._datasets), "complete" if self.complete else "INCOMPLETE")


def _print_notice(line):
    print(line, file=_sys.stderr)


def run(scenario, duration=None, model="full", output=None, progress=None, integrator=None,
        linear_stepping="foh", allow_unstable=False, notice=_print_notice):
    """Runs a scenario (a Scenario, a YAML path or a dict) as `arisim run` does; returns a Result.

    duration [s] (as --duration), model "full" | "thesis" | "linearized", integrator (as
    --integrator), linear_stepping "foh" | "zoh" | "dopri5", allow_unstable (as --allow-unstable).
    output="file.h5" also writes the file `arisim run -o file.h5` writes; without it the run is
    held in memory.  progress(t, t_end) is called (at most every 50 ms) as the run goes; notice(line)
    receives the warnings and notes the command prints (default: stderr).  The GIL is released
    during the run.  Ctrl-C (KeyboardInterrupt) stops it cleanly: the Result then holds the samples
    so far, with r.complete False and r.interrupted True (a file output is kept, flagged incomplete).
    """
    d = _arisim.run(_core(scenario), model, None if duration is None else float(duration), integrator or "",
                    linear_stepping, bool(allow_unstable), "" if output is None else _os.fspath(output),
                    progress, notice)
    r = Result(d)
    if r.interrupted:
        _warnings.warn("arisim.run interrupted (%s): the result holds the samples up to the stop" % r.status,
                       RuntimeWarning, stacklevel=2)
    return r


def open(path):
    """The Result of a file written by `arisim run` (or arisim.run with output=)."""
    return Result(_arisim.open(_os.fspath(path)))


_NUMBER_TYPES = {int, float, type(None)}


def _arrays(v):
    """A value of a command's JSON with its lists of numbers as numpy arrays (null -> NaN; a list
    of equal-length number lists: a 2-D array); everything else as json.loads gives it."""
    t = type(v)
    if t is dict:
        return {k: _arrays(x) for k, x in v.items()}
    if t is not list or not v:
        return v
    kinds = set(map(type, v))
    if kinds <= _NUMBER_TYPES and kinds != {type(None)}:  # bool is not int here: lists of flags stay lists
        if kinds == {int}:
            return _numpy.array(v, dtype=_numpy.int64)
        return _numpy.array([_numpy.nan if x is None else x for x in v] if type(None) in kinds else v, dtype=float)
    items = [_arrays(x) for x in v]
    first = items[0]
    if type(first) is _numpy.ndarray and first.ndim == 1 and first.dtype.kind == "f" and all(
            type(x) is _numpy.ndarray and x.ndim == 1 and x.dtype.kind == "f" and x.shape == first.shape
            for x in items):
        return _numpy.array(items)
    return items


def _study(d):
    """A study's result: its command's --json (the "json" text, the same builder) as Python objects with
    arrays, and the fields that JSON lacks, which the compiled module adds beside it."""
    out = _arrays(_json.loads(d.pop("json")))
    for k, v in d.items():
        if k not in out:
            out[k] = v
    return out


def _at(at):
    return None if at is None else [float(v) for v in at]


def _thesis_terms(thesis_terms):
    if thesis_terms not in ("off", "scenario"):
        raise _input_error("--thesis-terms", "expected off or scenario, got %r" % (thesis_terms,))
    return thesis_terms == "scenario"


def modes(scenario, model="thesis", rack="", thesis_terms="off", open_loop=False, closed_loop=False):
    """Natural frequencies, damping ratios and mode shapes, as `arisim modes --json`.

    model "thesis" | "full" (or "linearized"), rack (default: the first), thesis_terms "off" |
    "scenario", open_loop (leave the rack's ARIS out).  Returns a dict: undamped_hz, damped_hz,
    damping_ratio (arrays), shapes (modes x dofs), dofs, participation (closed loop), model,
    loop, rack, and on a flexible station with model "full" dominant ("station" | "rack" | "controller"
    per mode) and share ({"station", "rack", "controller"}: arrays): the command's JSON; and notes (what
    the command prints as "note:" lines)."""
    return _study(_arisim.modes(_core(scenario), model, rack, _thesis_terms(thesis_terms), bool(open_loop), None))


def freqresp(scenario, input, output, fmin=1e-3, fmax=10.0, points=None, frequencies=None, units="si",
             model=None, rack="", thesis_terms="off", open_loop=False, closed_loop=False, at=None,
             method="linear", amplitude=None, settle=0.0, periods=0, from_rest=False, steady=True, jobs=0):
    """Frequency response H(j 2 pi f) from input to output, as `arisim freqresp --json`.

    input: station.accel.x|y|z, station.angaccel.x|y|z, rack.force.x|y|z; output: rack.accel.x|y|z,
    rack.angaccel.x|y|z, rack.pos.x|y|z, rack.rot.x|y|z; on a flexible station with model "full" also
    input station.node.NAME.force.x|y|z [N, the node's axes] and output station.node.NAME.accel.x|y|z
    (specific force at the node, its axes).  fmin/fmax [Hz] and points (log-spaced;
    default 200, 8 with method "sine"), or frequencies [Hz]; units "si" | "thesis" (ft, lbf); model
    "thesis" (default for method "linear") | "full" (or "linearized"; the only model of "sine"), rack,
    thesis_terms, open_loop, closed_loop as the command; at: the rack.force point [m], rack axes from the CM.
    method "linear" | "sine": a sine dwell on the nonlinear full model (as --method sine; slow), with
    amplitude (a quantity with its unit, "1 ug"; None: automatic), settle [s], periods (0: the
    default of the start, as --periods), from_rest (as --from-rest), steady (True: as --steady, the
    default; False: as --no-steady), jobs (dwells at once, as --jobs; 0: the machine's
    cores; the result is the same for every value); Ctrl-C stops it (KeyboardInterrupt).
    Returns a dict: the command's JSON (frequency_hz, magnitude, magnitude_db, phase_deg (unwrapped),
    units, input, output, model, loop, rack, scenario) and response (complex), description, notes, method."""
    if units not in ("si", "thesis"):
        raise _input_error("--units", "expected si or thesis, got %r" % (units,))
    if method not in ("linear", "sine"):
        raise _input_error("--method", "expected linear or sine, got %r" % (method,))
    if model is None:
        model = "full" if method == "sine" else "thesis"
    freqs = [] if frequencies is None else [float(f) for f in frequencies]
    return _study(_arisim.freqresp(_core(scenario), input, output, float(fmin), float(fmax),
                                   0 if points is None else int(points), freqs, units == "thesis", model, rack,
                                   _thesis_terms(thesis_terms), bool(open_loop), bool(closed_loop), _at(at),
                                   method, amplitude or "", float(settle), int(periods), bool(from_rest),
                                   bool(steady), int(jobs)))


def terms(scenario, duration=None, discard=0.0, requirement="iss", jobs=0):
    """Term significance, as `arisim terms --json`: one run with every term and one per term off.

    duration [s], discard [s] (dropped from the start of every statistic), requirement "iss" |
    "thesis", jobs (parallel runs; 0: the machine's cores).  Ctrl-C stops it (KeyboardInterrupt).
    Returns a dict: the command's JSON (discard_s, requirement, window, axes, quasi_steady_limit_ug,
    rule, terms: a list of rows with name, signal, peak_ug, rms_ug, quasi_steady_ug, vibratory_peak_ug,
    vibratory_rms_ug, worst_band_hz, worst_band_ratio, thesis_estimate, thesis_estimate_ug, verdict,
    band_center_hz, band_ratio, thesis_ratio, quasi_steady_*, the *_axes_ug per axis, ...) and cases
    (the runs, "all_terms" first)."""
    return _study(_arisim.terms(_core(scenario), None if duration is None else float(duration), float(discard),
                                requirement, int(jobs)))


def _analysis(d):
    """analyze's result: the command's JSON, with each signal's Welch PSD beside it."""
    psd = d.pop("signals")
    out = _study(d)
    for sig, p in zip(out["signals"], psd):
        sig.update(p)
    return out


def analyze(result, signal=None, requirement="iss", segment=0.0, overlap=0.5, min_bins=1.0, write=False,
            from_time=None, to_time=None):
    """Welch PSD and 1/3-octave band RMS against the requirement, as `arisim analyze --json`.

    result: a Result or an HDF5 file written by `arisim run`; signal: a dataset name or a list
    (default: every specific-force dataset); segment [s] (<= 0: min(100 s, record)); overlap;
    min_bins; from_time/to_time [s] (as --from/--to: the window on /time); write=True writes
    /analysis into the file as the command does without --no-write.
    Returns a dict: the command's JSON (file, requirement, complete, requirement_source, exceedances,
    exceeds, signals: a list with name, group, frame, sample_rate_hz, ..., band_center_hz, band_rms_ug,
    requirement_ug, ratio, mean_ug, band_rms_axes_ug, worst_band_hz, worst_ratio, window, bands,
    quasi_steady, cumulative_rms_ug, spectrogram, ...), warnings (what the command prints on stderr)
    and in each signal psd_frequency_hz [Hz] and psd_m2s4_per_hz (bins x axes)."""
    signals = [] if signal is None else ([signal] if isinstance(signal, str) else list(signal))
    window = (None if from_time is None else float(from_time), None if to_time is None else float(to_time))
    if isinstance(result, Result):
        if write:
            raise _input_error("write", "only for a file: arisim.analyze(path, write=True)")
        datasets = result._datasets
        if signals:  # only what the analysis reads
            keep = ["time"] + [Result._key(s) for s in signals]
            datasets = {k: datasets[k] for k in keep if k in datasets}
        return _analysis(_arisim.analyze_arrays(datasets, result.complete, result.status, result.file, signals,
                                                requirement, float(segment), float(overlap), float(min_bins),
                                                *window))
    return _analysis(_arisim.analyze_file(_os.fspath(result), signals, requirement, float(segment), float(overlap),
                                          float(min_bins), bool(write), *window))


def rme(scenario, rack="", amplitude="1 ug", small_motion_factor=None, transition=None, rotation_transition=None,
        bands=None, axes="xyz", settle=20.0, fit=None, steady=True, full=True, amplitude_full=True, jobs=0):
    """The RME flight comparison, as `arisim rme --json` (the options of the command; fit None: the
    default of the start, steady=False is --no-steady, full=False is
    --no-full, amplitude_full=False --no-amplitude-full, jobs the sine dwells at once as --jobs, 0:
    the machine's cores; the result is the same for every value).  Ctrl-C stops it (KeyboardInterrupt).
    Returns a dict: the command's JSON (scenario, units, bands: a list of {center_hz, band, flight_db,
    thesis_db, full_db, [amplitude_*_db], diff} with per-axis values {"x": ..., ...}, rms, notes) and,
    arranged by axis, center_hz, band (15..29), has_amplitude, axes {"x": {flight_db, thesis_db,
    full_db, [amplitude_*_db], rms: {thesis, full, ...}}, ...} (arrays over the bands)."""
    out = _study(_arisim.rme(_core(scenario), rack, amplitude, small_motion_factor or "", transition or "",
                             rotation_transition or "", [int(b) for b in (bands or [])], axes, float(settle),
                             float("nan") if fit is None else float(fit), bool(steady), bool(full),
                             bool(amplitude_full), int(jobs)))
    return _rme_by_axis(out)


def _rme_by_axis(out):
    """The per-axis arrays of an rme result, from its bands (the command's JSON)."""
    np = _numpy
    bands = out["bands"]
    out["center_hz"] = np.array([b["center_hz"] for b in bands], dtype=float)
    out["band"] = np.array([b["band"] for b in bands], dtype=np.int64)

    def column(key, axis):
        return np.array([np.nan if b[key][axis] is None else b[key][axis] for b in bands], dtype=float)
    keys = ["flight_db", "thesis_db", "full_db"]
    if out["has_amplitude"]:
        keys += ["amplitude_thesis_db", "amplitude_small_db", "amplitude_full_db"]
    axes = {}
    for axis in (bands[0]["flight_db"] if bands else out["rms"]["thesis"]):
        a = {k: column(k, axis) for k in keys}
        a["rms"] = {k: v[axis] for k, v in out["rms"].items()}
        axes[axis] = a
    out["axes"] = axes
    return out


class SweepTable(dict):
    """The table of `arisim sweep`: a dict of numpy columns, one row per case ("id", "name",
    "status", "param/KEY", "summary/SIG/worst_band_ratio", ...), with .units (column -> units),
    .file, .attributes (of /cases) and the command's report (.total, .ran, .failed, .complete, ...)."""

    def __init__(self, d):
        super().__init__(d["columns"])
        self.keyboard_interrupt = bool(d.get("keyboard_interrupt", False))
        self.units = d["units"]
        self.file = d["file"]
        self.attributes = d["attributes"]
        for k in ("total", "skipped", "ran", "failed", "complete", "interrupted", "wall_seconds"):
            setattr(self, k, d[k])


def sweep(sweep, output=None, jobs=0, max_cases=None, quiet=True):
    """Runs a sweep (a SWEEP.yaml path, or a dict of its document) as `arisim sweep` does and
    returns its table (SweepTable).  output: the HDF5 table (default: the sweep file's name with
    .h5, here; "sweep.h5" for a dict); an existing table is resumed.  jobs (0: the machine's cores),
    max_cases (as --max-cases), quiet=False prints a line per case on stderr.  Ctrl-C
    (KeyboardInterrupt) stops the cases in flight and returns the table of the cases finished, with
    .interrupted True and .complete False (a RuntimeWarning says so); calling sweep again resumes it."""
    max_cases = -1 if max_cases is None else int(max_cases)
    if isinstance(sweep, dict):
        fd, path = _tempfile.mkstemp(suffix=".yaml", prefix=".arisim_sweep_", dir=".")
        with _os.fdopen(fd, "w") as f:
            f.write(_yaml_text(sweep))
        try:
            t = SweepTable(_arisim.sweep(path, _os.fspath(output or "sweep.h5"), int(jobs), max_cases, bool(quiet)))
        finally:
            _os.remove(path)
    else:
        t = SweepTable(_arisim.sweep(_os.fspath(sweep), "" if output is None else _os.fspath(output), int(jobs),
                                     max_cases, bool(quiet)))
    if t.keyboard_interrupt:
        _warnings.warn("arisim.sweep interrupted: the table %s holds the %d case(s) finished of %d; run the sweep "
                       "again to resume it" % (t.file, t.skipped + t.ran, t.total), RuntimeWarning, stacklevel=2)
    return t
