"""Figures of arisim outputs, on matplotlib.

Needs only numpy, h5py and matplotlib; imports nothing else of arisim, so it also
runs as a file:

    python3 python/arisim/plot.py RESULT.h5 [-o DIR]          (what `arisim plot` runs)

Every figure function takes either a path or an object with the Result
interface (`r[name]` -> numpy array, `r.names()`, `r.units(name)`,
`r.frame(name)`, `r.attrs(obj="")`, `r.time`, `r.complete`, `r.scenario`,
`r.file`; names are the HDF5 dataset paths without the leading '/'), and
returns a matplotlib Figure.  `plot_file(path, outdir)` detects what a file is
and writes every figure it supports as PNG.

Inputs and figures:
  run (HDF5 from `arisim run`)        time history; with /analysis (from `arisim analyze`,
                                      or `analysis=`): band RMS against the requirement, PSD
  sweep table (HDF5 from `arisim sweep`)  worst band ratio over the table's own parameters
  freqresp (JSON, CSV or HDF5)        Bode magnitude and phase (several files: one figure)
  rme (`arisim rme --json`)           band-averaged isolation against the STS-79 flight data
  terms (`arisim terms --json`)       band ratio of each term's difference
  analyze (`arisim analyze --json`)   band RMS against the requirement
  work-precision CSV (benchmarks/work_precision.sh)  cpu time against error

Every figure carries the scenario's name; bands above the requirement are
marked in red and listed in the figure.
"""
import argparse
import builtins
import csv
import json
import math
import os
import re
import sys
import textwrap

try:
    import numpy as np
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as _e:  # pragma: no cover - reported to the user of a wrong interpreter
    if __name__ == "__main__":
        sys.stderr.write(
            "arisim plot: error: %s: this Python (%s) lacks %s; the figures need numpy, h5py and matplotlib "
            "(Debian: apt install python3-numpy python3-h5py python3-matplotlib), or set ARISIM_PYTHON to an "
            "interpreter that has them\n" % (__file__, sys.executable, _e.name or _e))
        sys.exit(2)
    raise

MICRO_G = 9.80665e-6  # m/s^2 per micro-g (g0 = 9.80665 m/s^2)
QUASI_STEADY_LIMIT_UG = 1.0  # ISS quasi-steady requirement at a science point [ug]
AXES = ("x", "y", "z")
EXCEED_COLOR = "red"

__all__ = ["open_result", "H5Result", "detect", "plot_file", "time_history", "psd", "bands", "bode", "terms", "rme",
           "sweep", "work_precision", "analyses", "scenario_name"]


_builtin_open = builtins.open


class InputError(Exception):
    """A file that is not what the figure needs (the message names the file and the reason)."""


# ------------------------------------------------------------------ reading


def _text(v):
    if isinstance(v, bytes):
        return v.decode("utf-8", "replace")
    if isinstance(v, np.ndarray) and v.shape == () and v.dtype.kind in "SO":
        return _text(v.item())
    return v


class H5Result:
    """An arisim HDF5 file (run output, sweep table, freqresp file) behind the Result interface."""

    def __init__(self, path):
        self.file = str(path)
        try:
            self._f = h5py.File(self.file, "r")
        except OSError as e:
            raise InputError("%s: cannot open as HDF5: %s" % (self.file, e))

    def close(self):
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __contains__(self, name):
        return name.strip("/") in self._f

    def __getitem__(self, name):
        name = name.strip("/")
        if name not in self._f or not isinstance(self._f[name], h5py.Dataset):
            raise KeyError("%s: no dataset '/%s'" % (self.file, name))
        d = self._f[name]
        if d.dtype.kind in "SO":
            return np.array([_text(x) for x in d[()].ravel()], dtype=object)
        return d[()]

    def names(self):
        out = []
        self._f.visititems(lambda n, o: out.append(n) if isinstance(o, h5py.Dataset) else None)
        return out

    def groups(self, under=""):
        g = self._f[under.strip("/")] if under.strip("/") else self._f
        return [k for k in g.keys() if isinstance(g[k], h5py.Group)]

    def units(self, name):
        return _text(self._f[name.strip("/")].attrs.get("units", ""))

    def frame(self, name):
        return _text(self._f[name.strip("/")].attrs.get("frame", ""))

    def attrs(self, obj=""):
        o = self._f[obj.strip("/")] if obj.strip("/") else self._f
        return {k: _text(v) for k, v in o.attrs.items()}

    @property
    def time(self):
        return np.asarray(self["time"], dtype=float).ravel()

    @property
    def complete(self):
        c = self.attrs().get("complete", 1)
        try:
            return int(np.asarray(c).ravel()[0]) == 1
        except (TypeError, ValueError, IndexError):
            return bool(c)

    @property
    def scenario(self):
        try:
            return json.loads(self.attrs().get("scenario_json", "") or "{}")
        except ValueError:
            return {}


def open_result(path):
    """An HDF5 output behind the Result interface."""
    return H5Result(path)


def _names(r):
    return set(n.strip("/") for n in r.names())


def _has(r, name):
    return name.strip("/") in _names(r)


def _stem(path):
    return os.path.splitext(os.path.basename(str(path)))[0]


def scenario_name(r, default=None):
    """The scenario's name: `name` of the resolved scenario, else the file name."""
    sc = {}
    try:
        sc = r.scenario or {}
    except Exception:  # noqa: BLE001 - a Result without a scenario
        sc = {}
    if isinstance(sc, dict):
        for k in ("name",):
            if sc.get(k):
                return str(sc[k])
    f = getattr(r, "file", None)
    return default or (_stem(f) if f else "scenario")


def _json(path):
    try:
        with _builtin_open(path) as f:
            return json.load(f)
    except ValueError as e:
        raise InputError("%s: not JSON: %s" % (path, e))


def _is_hdf5(path):
    with _builtin_open(str(path), "rb") as f:
        return f.read(8).startswith(b"\x89HDF")


def detect(path):
    """What an arisim output file is: run, sweep, freqresp, rme, terms, analyze or work-precision."""
    path = str(path)
    if not os.path.exists(path):
        raise InputError("%s: no such file" % path)
    with _builtin_open(path, "rb") as f:
        head = f.read(8)
    if head.startswith(b"\x89HDF"):
        with h5py.File(path, "r") as f:
            if "cases" in f:
                return "sweep"
            if "frequency_hz" in f and "magnitude_db" in f:
                return "freqresp"
            if "time" in f:
                return "run"
        raise InputError("%s: an HDF5 file with neither /time (a run), /cases (a sweep table) nor "
                         "/frequency_hz (a frequency response)" % path)
    text = _builtin_open(path).read(4096).lstrip()
    if text.startswith("{"):
        d = _json(path)
        return _json_kind(d, path)
    if text.startswith("#") or text.lower().startswith("frequency"):
        return "freqresp"
    first = text.splitlines()[0] if text else ""
    if "wall_s" in first and "error_ug" in first:
        return "work-precision"
    raise InputError("%s: not an arisim output (run or sweep HDF5; freqresp, rme, terms or analyze JSON; "
                     "freqresp CSV; work-precision CSV)" % path)


def _json_kind(d, path="JSON"):
    if "frequency_hz" in d and "magnitude_db" in d:
        return "freqresp"
    if "terms" in d:
        return "terms"
    if "bands" in d and d["bands"] and "flight_db" in d["bands"][0]:
        return "rme"
    if "signals" in d and (not d["signals"] or "band_rms_ug" in d["signals"][0]):
        return "analyze"
    raise InputError("%s: JSON that is none of freqresp, rme, terms, analyze (keys: %s)"
                     % (path, ", ".join(sorted(d)[:8])))


def _arr(v):
    return np.array([np.nan if x is None else x for x in np.ravel(np.asarray(v, dtype=object))], dtype=float)


# ------------------------------------------------------------------ analyses


class Analysis:
    """One signal's band RMS / PSD results (from /analysis or analyze JSON)."""

    def __init__(self, signal, center, rms, requirement, lower=None, upper=None, axes=None, ratio=None,
                 exceeds=None, requirement_name="", frequency=None, psd_g2=None, mean_ug=None, frame=""):
        self.signal = signal
        self.center = _arr(center)
        self.lower = _arr(lower) if lower is not None else self.center * 10 ** (-1 / 20)
        self.upper = _arr(upper) if upper is not None else self.center * 10 ** (1 / 20)
        self.rms = _arr(rms)
        self.requirement = _arr(requirement)
        nb = len(self.center)
        self.axes = np.asarray(axes, dtype=float).reshape(nb, -1) if axes is not None and nb else np.zeros((nb, 0))
        self.ratio = _arr(ratio) if ratio is not None else self.rms / self.requirement
        if exceeds is not None:
            self.exceeds = np.array([bool(x) for x in np.ravel(exceeds)], dtype=bool)
        else:
            with np.errstate(invalid="ignore"):
                self.exceeds = self.ratio > 1.0
        self.requirement_name = requirement_name or "?"
        self.frequency = None if frequency is None else _arr(frequency)
        self.psd_g2 = None if psd_g2 is None else np.asarray(psd_g2, dtype=float).reshape(len(self.frequency), -1)
        self.mean_ug = None if mean_ug is None else _arr(mean_ug)
        self.frame = frame


def _desc_field(desc, key):
    for part in str(_text(desc) or "").split(";"):
        part = part.strip()
        if part.startswith(key + "="):
            return part[len(key) + 1:]
    return None


def _attrs_of(r, name):
    try:
        return r.attrs(name) or {}
    except (KeyError, ValueError, TypeError):
        return {}


def _analyses_from_result(r):
    names = _names(r)
    groups = sorted({n.split("/")[1] for n in names if n.startswith("analysis/") and n.count("/") >= 2})
    out = []
    for g in groups:
        base = "analysis/" + g + "/"
        if base + "band_rms_ug" not in names:
            continue
        sig = _desc_field(_attrs_of(r, base + "band_rms_ug").get("description", ""), "signal") or "/" + g
        req = _desc_field(_attrs_of(r, base + "requirement_ug").get("description", ""), "requirement") or "?"
        get = (lambda k: r[base + k] if base + k in names else None)
        out.append(Analysis(sig, get("band_center_hz"), get("band_rms_ug"), get("requirement_ug"),
                            lower=get("band_lower_hz"), upper=get("band_upper_hz"), axes=get("band_rms_axes_ug"),
                            ratio=get("ratio"), exceeds=get("exceeds"), requirement_name=req,
                            frequency=get("frequency_hz"), psd_g2=get("psd_g2_per_hz"), mean_ug=get("mean_ug"),
                            frame=r.frame(base + "band_rms_axes_ug") if base + "band_rms_axes_ug" in names else ""))
    return out


def _analyses_from_json(d):
    out = []
    for s in d.get("signals", []):
        axes = s.get("band_rms_axes_ug")
        if axes is not None:
            axes = np.array([_arr(a) for a in axes]).T if len(axes) else None
        freq, psd_ = s.get("frequency_hz"), s.get("psd_g2_per_hz")
        if freq is not None and psd_ is not None:  # frequencies x axes, or axes x frequencies as in band_rms_axes_ug
            psd_ = np.asarray(psd_, dtype=float)
            if psd_.ndim == 2 and psd_.shape[0] != len(freq) and psd_.shape[1] == len(freq):
                psd_ = psd_.T
        out.append(Analysis(s.get("name", "?"), s.get("band_center_hz", []), s.get("band_rms_ug", []),
                            s.get("requirement_ug", []), lower=s.get("band_lower_hz"), upper=s.get("band_upper_hz"),
                            axes=axes, ratio=s.get("ratio"), exceeds=s.get("exceeds"),
                            requirement_name=d.get("requirement", ""), frequency=s.get("frequency_hz"),
                            psd_g2=psd_ if freq is not None else None,
                            mean_ug=s.get("mean_ug"), frame=s.get("frame", "")))
    return out


def analyses(source, signals=None):
    """The analysed signals of a run (Result or path with /analysis), an analyze JSON path or dict."""
    if isinstance(source, dict):
        out = _analyses_from_json(source)
    elif isinstance(source, (str, os.PathLike)) and not _is_hdf5(source):  # analyze JSON
        out = _analyses_from_json(_json(str(source)))
    else:
        r, own = _as_result(source)
        try:
            out = _analyses_from_result(r)
        finally:
            if own:
                r.close()
    if signals:
        want = ["/" + s.strip("/") for s in signals]
        out = [a for a in out if a.signal in want]
    return out


def _as_result(x):
    """(Result, whether we opened it)."""
    if isinstance(x, (str, os.PathLike)):
        return H5Result(x), True
    return x, False


# ------------------------------------------------------------------ drawing helpers


def _stepped(lower, upper, values):
    """x, y flat over each band [lower, upper], with a gap between non-adjacent bands."""
    xs, ys = [], []
    for i, (lo, hi, v) in enumerate(zip(lower, upper, values)):
        if i > 0 and not np.isclose(lo, upper[i - 1], rtol=1e-6):
            xs.append(np.nan)
            ys.append(np.nan)
        xs += [lo, hi]
        ys += [v, v]
    return np.array(xs, dtype=float), np.array(ys, dtype=float)


def _suptitle(fig, name, what, note=""):
    text = "%s: %s%s" % (name, what, (" (" + note + ")") if note else "")
    width = max(40, int(fig.get_figwidth() * 11))  # characters that fit at 11 pt
    fig.suptitle("\n".join(textwrap.wrap(text, width)), fontsize=11)


def _finish(fig):
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


def _axis_label(c, n):
    return AXES[c] if n <= 3 and c < 3 else "c%d" % c


def default_signals(r):
    """/BODY/specific_force_cm of every root group, then /points/P/specific_force (what analyze takes)."""
    names = _names(r)
    out = sorted("/" + n for n in names if n.count("/") == 1 and n.endswith("/specific_force_cm"))
    out += sorted("/" + n for n in names if n.startswith("points/") and n.endswith("/specific_force"))
    return out


# ------------------------------------------------------------------ run figures


def time_history(result, signals=None, title=None):
    """Specific-force time histories [ug], one panel per signal."""
    r, own = _as_result(result)
    try:
        sigs = ["/" + s.strip("/") for s in signals] if signals else default_signals(r)
        if not sigs:
            raise InputError("%s: no specific-force dataset (/BODY/specific_force_cm, /points/P/specific_force)"
                             % getattr(r, "file", "result"))
        t = np.asarray(r.time, dtype=float).ravel()
        fig, axs = plt.subplots(len(sigs), 1, figsize=(9, 1.2 + 2.4 * len(sigs)), sharex=True, squeeze=False)
        for ax, s in zip(axs[:, 0], sigs):
            if not _has(r, s):
                raise InputError("%s: no dataset '%s'" % (getattr(r, "file", "result"), s))
            x = np.asarray(r[s.strip("/")], dtype=float)
            x = x.reshape(len(x), -1)
            units = r.units(s.strip("/")) or "m/s^2"
            scale, ylab = (1 / MICRO_G, "specific force [ug]") if units in ("m/s^2", "m s^-2", "m/s2") else \
                (1.0, "[%s]" % units)
            for c in range(x.shape[1]):
                ax.plot(t[:len(x)], x[:, c] * scale, lw=0.8, label=_axis_label(c, x.shape[1]))
            fr = r.frame(s.strip("/"))
            ax.set_title(s + (" (frame %s)" % fr if fr else ""), fontsize=9)
            ax.set_ylabel(ylab)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        axs[-1, 0].set_xlabel("time [s]")
        note = "" if r.complete else "INCOMPLETE run"
        _suptitle(fig, title or scenario_name(r), "time history", note)
        return _finish(fig)
    finally:
        if own:
            r.close()


def psd(result, signals=None, title=None, analysis=None):
    """Welch PSD [g^2/Hz] per axis and the sum of the axes, log-log (needs /analysis)."""
    src = analysis if analysis is not None else result
    an = [a for a in analyses(src, signals) if a.frequency is not None and a.psd_g2 is not None]
    name = title or _name_of(result)
    if not an:
        raise InputError("%s: no PSD under /analysis (run `arisim analyze FILE` first)" % _file_of(src))
    fig, ax = plt.subplots(figsize=(9, 5.5))
    top = 0.0
    for a in an:
        keep = a.frequency > 0
        tot = a.psd_g2[keep].sum(axis=1)
        line = ax.loglog(a.frequency[keep], tot, lw=1.3, label="%s (sum of axes)" % a.signal)[0]
        top = max(top, np.nanmax(tot) if tot.size else 0.0)
        for c in range(a.psd_g2.shape[1]):
            ax.loglog(a.frequency[keep], a.psd_g2[keep, c], lw=0.6, alpha=0.6, color=line.get_color(),
                      ls=(":", "--", "-.")[c % 3], label="%s %s" % (a.signal, _axis_label(c, a.psd_g2.shape[1])))
    if top > 0:
        ax.set_ylim(bottom=max(ax.get_ylim()[0], 1e-12 * top))  # numerical noise 12 decades down is cut
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("PSD [g$^2$/Hz]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    _suptitle(fig, name, "Welch PSD (Hann, one-sided)")
    return _finish(fig)


def _name_of(x):
    if isinstance(x, dict):
        return str(x.get("scenario") or _stem(x.get("file", "result")))
    if isinstance(x, (str, os.PathLike)):
        p = str(x)
        try:
            if detect(p) == "run":
                with H5Result(p) as r:
                    return scenario_name(r)
        except (InputError, OSError):
            pass
        if p.endswith(".json"):
            try:
                d = _json(p)
                if d.get("scenario"):
                    return _stem(d["scenario"])
                if d.get("file") and os.path.exists(d["file"]):
                    return _name_of(d["file"])
            except InputError:
                pass
        return _stem(p)
    return scenario_name(x)


def _file_of(x):
    if isinstance(x, (str, os.PathLike)):
        return str(x)
    if isinstance(x, dict):
        return str(x.get("file", "analysis"))
    return str(getattr(x, "file", "result"))


def bands(result, signals=None, title=None, analysis=None):
    """1/3-octave band RMS stepped over each band against the requirement; exceeding bands in red."""
    src = analysis if analysis is not None else result
    an = [a for a in analyses(src, signals) if len(a.center)]
    name = title or _name_of(result)
    if not an:
        raise InputError("%s: no band RMS under /analysis (run `arisim analyze FILE` first)" % _file_of(src))
    fig, ax = plt.subplots(figsize=(9.5, 5.8))
    req_drawn = set()
    notes = []
    req_min = np.inf
    for a in an:
        xs, ys = _stepped(a.lower, a.upper, a.rms)
        line = ax.loglog(xs, ys, lw=1.5, label="%s |a|" % a.signal)[0]
        for c in range(a.axes.shape[1]):
            xs, ys = _stepped(a.lower, a.upper, a.axes[:, c])
            ax.loglog(xs, ys, lw=0.6, ls=(":", "--", "-.")[c % 3], color=line.get_color(), alpha=0.7,
                      label="%s %s" % (a.signal, _axis_label(c, a.axes.shape[1])))
        key = (a.requirement_name, tuple(np.round(a.requirement, 9)))
        if key not in req_drawn:
            xs, ys = _stepped(a.lower, a.upper, a.requirement)
            ax.loglog(xs, ys, "k-", lw=2.0, label="requirement (%s)" % a.requirement_name)
            req_drawn.add(key)
            req_min = min(req_min, np.nanmin(a.requirement))
        ex = np.flatnonzero(a.exceeds)
        if ex.size:
            ax.loglog(a.center[ex], a.rms[ex], "o", ms=8, mfc="none", mec=EXCEED_COLOR, mew=1.8,
                      label="%s: %d band(s) EXCEED" % (a.signal, ex.size))
            worst = ex[np.nanargmax(a.ratio[ex])]
            notes.append("%s EXCEEDS in %d band(s); worst %.3g Hz: %.3g ug = %.3g x limit"
                         % (a.signal, ex.size, a.center[worst], a.rms[worst], a.ratio[worst]))
        else:
            with np.errstate(invalid="ignore"):
                ok = np.isfinite(a.ratio)
            if ok.any():
                w = np.flatnonzero(ok)[np.nanargmax(a.ratio[ok])]
                notes.append("%s within the requirement; worst %.3g Hz at %.3g x limit"
                             % (a.signal, a.center[w], a.ratio[w]))
        if a.mean_ug is not None and a.requirement_name == "iss":
            qs = float(np.sqrt(np.nansum(a.mean_ug ** 2)))
            if qs > QUASI_STEADY_LIMIT_UG:
                notes.append("%s quasi-steady |mean| %.3g ug EXCEEDS the %g ug quasi-steady limit"
                             % (a.signal, qs, QUASI_STEADY_LIMIT_UG))
    if np.isfinite(req_min):  # numerical-noise levels far below the limit are cut off
        ax.set_ylim(bottom=max(ax.get_ylim()[0], 1e-4 * req_min))
    ax.set_xlabel("frequency [Hz] (1/3-octave bands, centres 10^(n/10) Hz)")
    ax.set_ylabel("band RMS [ug]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    for k, n in enumerate(notes):  # one line each, red when it reports an exceedance
        bad = "EXCEED" in n
        ax.text(0.01, 0.99 - 0.045 * k, n, transform=ax.transAxes, va="top", ha="left", fontsize=7.5,
                color=EXCEED_COLOR if bad else "black", fontweight="bold" if bad else None,
                bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="none", alpha=0.8))
    _suptitle(fig, name, "1/3-octave band RMS against the vibratory requirement")
    fig.arisim_notes = notes
    return _finish(fig)


# ------------------------------------------------------------------ frequency response


def _read_freqresp_csv(path):
    meta, rows, header = {}, [], None
    with _builtin_open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                m = re.match(r"#\s*input:\s*(\S+),\s*output:\s*(\S+)", line)
                if m:
                    meta["input"], meta["output"] = m.group(1), m.group(2)
                m = re.match(r"#\s*scenario:\s*(\S+)", line)
                if m:
                    meta["scenario"] = m.group(1)
                continue
            if header is None:
                header = line
                m = re.search(r"magnitude \[([^\]]*)\]", line)
                if m:
                    meta["units"] = m.group(1)
                continue
            rows.append([float(x) for x in line.split(",")])
    a = np.array(rows)
    if a.ndim != 2 or a.shape[1] < 4:
        raise InputError("%s: expected 4 numeric columns after the header" % path)
    return dict(frequency_hz=a[:, 0], magnitude=a[:, 1], magnitude_db=a[:, 2], phase_deg=a[:, 3], **meta)


def _freqresp_data(x):
    """A frequency response as a dict (frequency_hz, magnitude_db, phase_deg, input, output, units)."""
    if isinstance(x, dict):
        d = dict(x)
    elif isinstance(x, (str, os.PathLike)):
        p = str(x)
        with _builtin_open(p, "rb") as f:
            head = f.read(8)
        if head.startswith(b"\x89HDF"):
            with H5Result(p) as r:
                at = r.attrs()
                d = dict(frequency_hz=r["frequency_hz"], magnitude_db=r["magnitude_db"], phase_deg=r["phase_deg"],
                         input=at.get("input", "?"), output=at.get("output", "?"), units=at.get("units", ""),
                         model=at.get("model", ""), scenario=scenario_name(r))
        elif _builtin_open(p).read(1) == "{":
            d = _json(p)
        else:
            d = _read_freqresp_csv(p)
        d.setdefault("file", p)
    else:
        raise InputError("a frequency response is a path or a dict, not %s" % type(x).__name__)
    for k in ("frequency_hz", "magnitude_db", "phase_deg"):
        if k not in d:
            raise InputError("%s: no '%s' (not `arisim freqresp` output?)" % (d.get("file", "freqresp"), k))
        d[k] = _arr(d[k])
    return d


def bode(responses, labels=None, title=None, magnitude_only=False, phase_only=False, hlines=(), fmin=None,
         fmax=None, ylabel=None):
    """Bode magnitude [dB] and phase [deg] of one or several frequency responses (paths or dicts)."""
    if isinstance(responses, (str, os.PathLike, dict)):
        responses = [responses]
    data = [_freqresp_data(x) for x in responses]
    labels = list(labels or [])
    nrows = 1 if (magnitude_only or phase_only) else 2
    fig, axes = plt.subplots(nrows, 1, sharex=True, figsize=(8, 6.8 if nrows == 2 else 4.4), squeeze=False)
    axes = axes[:, 0]
    styles = ["-", "--", "-.", ":"]
    for k, d in enumerate(data):
        label = labels[k] if k < len(labels) and labels[k] else "%s -> %s%s" % (
            d.get("input", "?"), d.get("output", "?"), (" (%s)" % d["model"]) if d.get("model") else "")
        ls = "--" if d.get("model") == "full" or "full" in label else styles[(k // 10) % len(styles)]
        if not phase_only:
            axes[0].semilogx(d["frequency_hz"], d["magnitude_db"], ls, label=label)
        if not magnitude_only:
            axes[-1].semilogx(d["frequency_hz"], d["phase_deg"], ls, label=label)
    for h in hlines:
        v, _, lab = str(h).partition(":")
        if not phase_only:
            axes[0].axhline(float(v), color="k", lw=0.8, ls=":", label=lab or None)
    units = data[0].get("units", "")
    if phase_only:
        axes[0].set_ylabel("phase [deg]")
    else:
        axes[0].set_ylabel(ylabel or ("magnitude [dB re 1 %s]" % units if units and units != "1" else "magnitude [dB]"))
    if nrows == 2:
        axes[1].set_ylabel("phase [deg]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("frequency [Hz]")
    if fmin or fmax:
        axes[-1].set_xlim(fmin, fmax)
    names = sorted({_freq_name(d) for d in data})
    _suptitle(fig, ", ".join(names), title or "frequency response")
    return _finish(fig)


def _freq_name(d):
    if d.get("scenario"):
        return _stem(d["scenario"])
    return _stem(d.get("file", "freqresp"))


# ------------------------------------------------------------------ terms, rme


def _load_json(x, kind):
    if isinstance(x, dict):
        return x, "result"
    d = _json(str(x))
    k = _json_kind(d, str(x))
    if k != kind:
        raise InputError("%s: %s output, not %s" % (x, k, kind))
    return d, str(x)


def terms(study, signal=None, nbands=8, title=None):
    """Term chart: per term, the band RMS of its difference over the requirement (log), 1 = the limit."""
    d, path = _load_json(study, "terms")
    rows = d["terms"]
    if not rows:
        raise InputError("%s: no terms" % path)
    signal = signal or rows[0]["signal"]
    rows = [r for r in rows if r["signal"] == signal]
    if not rows:
        raise InputError("%s: no term rows for signal %s" % (path, signal))
    centers = sorted({c for r in rows for c in r["band_center_hz"]})

    def ratio(r, c):
        if c not in r["band_center_hz"]:
            return 0.0
        v = r["band_ratio"][r["band_center_hz"].index(c)]
        return 0.0 if v is None else float(v)

    worst = {c: max(ratio(r, c) for r in rows) for c in centers}
    shown = sorted(sorted(centers, key=lambda c: -worst[c])[:nbands])
    fig, ax = plt.subplots(figsize=(max(8.0, 1.6 * len(rows) + 3.0), 5.8))
    width = 0.8 / max(1, len(shown))
    cmap = plt.get_cmap("viridis")
    x = np.arange(len(rows))
    for j, c in enumerate(shown):
        vals = np.array([ratio(r, c) if ratio(r, c) > 0 else np.nan for r in rows])  # exactly 0: no bar
        bars = ax.bar(x + (j - len(shown) / 2 + 0.5) * width, vals, width, color=cmap(j / max(1, len(shown) - 1)),
                      label="%.3g Hz" % c)
        for b, v in zip(bars, vals):
            if v > 1.0:
                b.set_edgecolor(EXCEED_COLOR)
                b.set_linewidth(1.8)
    ax.set_yscale("log")
    ax.set_xticks(x)
    ax.set_xticklabels(["%s\n%s" % (r["name"], "\n".join(textwrap.wrap(str(r.get("verdict", "")), 20)))
                        for r in rows], fontsize=7)
    ax.axhline(1.0, color=EXCEED_COLOR, lw=1, ls="--", label="requirement")
    for i, r in enumerate(rows):
        if all(ratio(r, c) <= 0 for c in shown):
            ax.annotate("no difference", (i, 0.02), xycoords=("data", "axes fraction"), ha="center", fontsize=7,
                        color="0.4")
        wr = r.get("worst_band_ratio")
        if wr is not None and wr > 1.0:
            ax.annotate("EXCEEDS\n%.3g x" % wr, (i, wr), ha="center", va="bottom", fontsize=7, color=EXCEED_COLOR)
    ax.set_ylabel("band RMS of (term off - all on) / %s requirement" % d.get("requirement", "iss"))
    ax.legend(fontsize=8, title="1/3-octave band", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(True, which="both", axis="y", alpha=0.3)
    window = "first %g s discarded" % d.get("discard_s", 0)
    if d.get("from_s") is not None:
        window = "from %g s" % d["from_s"]
    name = title or str(d.get("scenario") and _stem(d["scenario"]) or _stem(path))
    _suptitle(fig, name, "term significance, %s" % signal, window)
    return _finish(fig)


def rme(result, title=None):
    """RME: band-averaged SISO isolation per axis, models against the STS-79 flight data."""
    d, path = _load_json(result, "rme")
    bands_ = d["bands"]
    f = np.array([b["center_hz"] for b in bands_], dtype=float)
    axes_names = list(bands_[0]["flight_db"].keys())
    fig, axs = plt.subplots(1, len(axes_names), figsize=(4.3 * len(axes_names), 4.6), sharey=True, squeeze=False)
    axs = axs[0]
    series = [("flight_db", "flight (STS-79)", "ko"), ("thesis_db", "thesis model", "b*-"),
              ("full_db", "full model", "gs--"), ("amplitude_thesis_db", "amplitude-dep., thesis", "r^-"),
              ("amplitude_full_db", "amplitude-dep., full", "mv--")]
    rms = d.get("rms", {})

    def col(key, axis):
        return np.array([np.nan if b.get(key, {}).get(axis) is None else b[key][axis] for b in bands_], dtype=float)

    for ax, name in zip(axs, axes_names):
        for key, label, st in series:
            if key not in bands_[0]:
                continue
            y = col(key, name)
            if np.all(np.isnan(y)):
                continue
            r = rms.get(key[:-3], {}).get(name)
            lab = label + (" (RMS %.1f dB)" % r if r is not None and key != "flight_db" else "")
            ax.semilogx(f, y, st, ms=5, lw=1, label=lab, mfc="none" if key == "flight_db" else None)
        ax.set_title("%s -> %s SISO isolation" % (name, name), fontsize=10)
        ax.set_xlabel("band centre [Hz]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axs[0].set_ylabel("band-averaged isolation [dB of (m/s^2)/(m/s^2)]")
    name = title or (_stem(d["scenario"]) if d.get("scenario") else _stem(path))
    _suptitle(fig, name, "RME isolation against flight (STS-79)")
    return _finish(fig)


# ------------------------------------------------------------------ sweep


def _sweep_table(x):
    r, own = _as_result(x)
    try:
        names = _names(r)
        if "cases/status" not in names:
            raise InputError("%s: no /cases/status (not an `arisim sweep` table)" % _file_of(x))
        t = {"file": _file_of(x), "attrs": r.attrs("cases")}
        t["status"] = np.array([_text(s) for s in np.ravel(r["cases/status"])], dtype=object)
        t["name"] = np.array([_text(s) for s in np.ravel(r["cases/name"])], dtype=object) \
            if "cases/name" in names else np.array(["case_%04d" % i for i in range(len(t["status"]))], dtype=object)
        t["param"] = {n[len("cases/param/"):]: np.asarray(r[n], dtype=float).reshape(len(t["status"]), -1)
                      for n in sorted(names) if n.startswith("cases/param/")}
        t["param_units"] = {k: r.units("cases/param/" + k) for k in t["param"]}
        t["summary"] = {n[len("cases/summary/"):]: np.asarray(r[n], dtype=float)
                        for n in sorted(names) if n.startswith("cases/summary/") and r[n].dtype.kind == "f"}
        t["summary_units"] = {k: r.units("cases/summary/" + k) for k in t["summary"]}
        return t
    finally:
        if own:
            r.close()


def _param_values(t, key):
    """Scalar values of a parameter column (a vector column: its norm if it varies, labelled as such)."""
    v = t["param"][key]
    if v.shape[1] == 1:
        return v[:, 0], False
    return v, True


def _clean_unit(unit):
    """A table's units attribute as an axis label wants it ('' for dimensionless)."""
    u = str(unit or "").split("(")[0].strip()
    return "" if u in ("", "1", "SI", "-") else u


def _display(key, values, unit):
    """Values and label for a parameter: rad/s shown in Hz, others in their SI unit."""
    unit = _clean_unit(unit)
    if unit in ("rad/s", "rad s^-1"):
        return values / (2 * math.pi), "%s [Hz]" % key
    if unit in ("m/s^2", "m s^-2"):
        return values / MICRO_G, "%s [ug]" % key
    return values, "%s [%s]" % (key, unit) if unit else key


def _varying(t, ok):
    out = []
    for k, v in t["param"].items():
        vv = v[ok]
        if vv.size == 0 or np.all(np.isnan(vv)):
            continue
        uniq = {tuple(np.round(row, 12)) for row in vv}
        if len(uniq) > 1:
            out.append(k)
    return out


def sweep(table, metric=None, x=None, signals=None, title=None):
    """Worst band ratio (or another summary) over the sweep's parameters.

    x: the parameter on the horizontal axis (default: the varying scalar parameter with the most
    distinct values); every other varying parameter makes one curve per combination.  With two
    scalar parameters on a full grid and one curve each, a map (colour = the metric) is drawn too."""
    t = _sweep_table(table)
    ok = t["status"] == "ok"
    if not ok.any():
        raise InputError("%s: no case finished ('ok') in the table" % t["file"])
    varying = _varying(t, ok)
    if not varying:
        raise InputError("%s: no parameter varies between the finished cases" % t["file"])
    scalar = [k for k in varying if t["param"][k].shape[1] == 1]
    if x is None:
        cand = scalar or varying
        x = max(cand, key=lambda k: (len({tuple(r) for r in t["param"][k][ok]}), -varying.index(k)))
    if x not in t["param"]:
        raise InputError("%s: no parameter column '%s' (columns: %s)" % (t["file"], x, ", ".join(t["param"])))
    if t["param"][x].shape[1] != 1:
        raise InputError("%s: parameter '%s' is a vector; choose a scalar one for the x axis" % (t["file"], x))
    sig_names = sorted({k.split("/")[0] for k in t["summary"] if k.endswith("/worst_band_ratio")})
    if signals:
        want = [s.strip("/").replace("/", "_") for s in signals]
        sig_names = [s for s in sig_names if s in want]
    metrics = [metric] if metric else ["%s/worst_band_ratio" % s for s in sig_names]
    if not metrics:
        raise InputError("%s: no /cases/summary/SIG/worst_band_ratio" % t["file"])
    for m in metrics:
        if m not in t["summary"]:
            raise InputError("%s: no summary '%s' (have: %s)" % (t["file"], m, ", ".join(t["summary"])))
    groups_by = [k for k in varying if k != x]
    xv, xlabel = _display(x, t["param"][x][:, 0], t["param_units"].get(x, ""))
    combos = sorted({tuple(tuple(np.round(t["param"][k][i], 9)) for k in groups_by) for i in np.flatnonzero(ok)})
    # with two or more grouping parameters: the first sets the line style, the others the colour
    first_vals = sorted({c[0] for c in combos}) if len(groups_by) > 1 else []
    rest_vals = sorted({c[1:] for c in combos}) if len(groups_by) > 1 else []
    styles = ["--s", "-o", "-.^", ":v", "--D", "-P"]
    req = t["attrs"].get("requirement", "")
    fig, axs = plt.subplots(1, len(metrics), figsize=(6.2 * len(metrics), 5.2), sharey=True, squeeze=False)
    axs = axs[0]
    pos = xv[ok]
    logx = np.all(pos > 0) and np.nanmax(pos) / np.nanmin(pos) > 5
    for ax, m in zip(axs, metrics):
        y = t["summary"][m].reshape(len(ok), -1)[:, 0]
        is_ratio = m.endswith("_ratio") or "/term_ratio/" in m
        for ci, combo in enumerate(combos):
            sel = ok.copy()
            for k, val in zip(groups_by, combo):
                sel &= np.all(np.isclose(t["param"][k], np.array(val), atol=1e-9, rtol=1e-7), axis=1)
            if not sel.any():
                continue
            order = np.argsort(xv[sel])
            lab = ", ".join("%s=%s" % (k, _fmt_val(np.array(v), t["param_units"].get(k, "")))
                            for k, v in zip(groups_by, combo)) or "cases"
            if first_vals:
                st, col = styles[first_vals.index(combo[0]) % len(styles)], rest_vals.index(combo[1:]) % 10
            else:
                st, col = "-o", ci % 10
            ax.plot(xv[sel][order], y[sel][order], st, ms=4, color="C%d" % col, label=lab)
            if is_ratio:
                ex = sel & (y > 1.0)
                if ex.any():
                    ax.plot(xv[ex], y[ex], "o", ms=9, mfc="none", mec=EXCEED_COLOR, mew=1.6)
        if is_ratio:
            ax.axhline(1.0, color=EXCEED_COLOR, ls="--", lw=1, label="requirement (%s)" % req if req else "limit")
            nex = int(np.sum(ok & (y > 1.0)))
            if nex:
                ax.text(0.01, 0.99, "%d of %d cases EXCEED (red circles)" % (nex, int(ok.sum())),
                        transform=ax.transAxes, va="top", fontsize=8, color=EXCEED_COLOR)
            if np.nanmin(y[ok]) > 0:
                ax.set_yscale("log")
        if logx:
            ax.set_xscale("log")
        ax.set_title("%s [%s]" % (m, t["summary_units"].get(m, "") or "1"), fontsize=9)
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6.5)
    axs[0].set_ylabel("worst 1/3-octave band RMS / requirement" if metric is None else metric)
    fig.arisim_notes = ["x axis: %s; one curve per %s" % (xlabel, ", ".join(groups_by) or "table")]
    for m in metrics:
        y = t["summary"][m].reshape(len(ok), -1)[:, 0]
        if m.endswith("_ratio") or "/term_ratio/" in m:
            bad = np.flatnonzero(ok & (y > 1.0))
            fig.arisim_notes.append("%s: %d of %d cases EXCEED the requirement%s" % (
                m, len(bad), int(ok.sum()), (" (" + ", ".join(str(t["name"][i]) for i in bad[:8]) +
                                             (", ..." if len(bad) > 8 else "") + ")") if len(bad) else ""))
    nfail = int(np.sum(t["status"] != "ok"))
    base = t["attrs"].get("base_scenario", "")
    name = title or (_stem(base) if base else _stem(t["file"]))
    _suptitle(fig, name, "sweep over %s" % ", ".join(varying),
              "%d cases, %d not ok" % (len(ok), nfail) if nfail else "%d cases" % len(ok))
    return _finish(fig)


def sweep_map(table, metric, x, y, title=None):
    """Colour map of a summary over two scalar parameters (cases of other parameters: their maximum)."""
    t = _sweep_table(table)
    ok = t["status"] == "ok"
    for k in (x, y):
        if k not in t["param"] or t["param"][k].shape[1] != 1:
            raise InputError("%s: no scalar parameter column '%s'" % (t["file"], k))
    xv, xl = _display(x, t["param"][x][:, 0], t["param_units"].get(x, ""))
    yv, yl = _display(y, t["param"][y][:, 0], t["param_units"].get(y, ""))
    z = t["summary"][metric].reshape(len(ok), -1)[:, 0]
    xs, ys = np.unique(xv[ok]), np.unique(yv[ok])
    grid = np.full((len(ys), len(xs)), np.nan)
    for i in np.flatnonzero(ok):
        a, b = np.searchsorted(ys, yv[i]), np.searchsorted(xs, xv[i])
        grid[a, b] = np.nanmax([grid[a, b], z[i]])
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    is_ratio = metric.endswith("_ratio")
    from matplotlib.colors import LogNorm

    norm = LogNorm() if np.nanmin(grid) > 0 else None
    im = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5, grid, norm=norm, shading="flat")
    fig.colorbar(im, ax=ax, label=metric)
    for a in range(len(ys)):
        for b in range(len(xs)):
            v = grid[a, b]
            if np.isfinite(v):
                bad = is_ratio and v > 1
                ax.text(b, a, "%.3g" % v, ha="center", va="center", fontsize=7.5,
                        color=EXCEED_COLOR if bad else "white", fontweight="bold" if bad else None,
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none") if bad else None)
                if bad:
                    ax.add_patch(plt.Rectangle((b - 0.5, a - 0.5), 1, 1, fill=False, ec=EXCEED_COLOR, lw=2))
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels(["%.3g" % v for v in xs], rotation=45)
    ax.set_yticks(range(len(ys)))
    ax.set_yticklabels(["%.3g" % v for v in ys])
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    base = t["attrs"].get("base_scenario", "")
    _suptitle(fig, title or (_stem(base) if base else _stem(t["file"])), "sweep map",
              "red: above the requirement" if is_ratio else "")
    return _finish(fig)


def _fmt_val(v, unit):
    v = np.ravel(v)
    unit = _clean_unit(unit)
    if unit in ("rad/s",):
        v = v / (2 * math.pi)
        unit = "Hz"
    elif unit in ("m/s^2", "m s^-2"):
        v = v / MICRO_G
        unit = "ug"
    s = "%.3g" % v[0] if v.size == 1 else "(" + ", ".join("%.3g" % e for e in v) + ")"
    return s + (" " + unit if unit and unit != "1" else "")


# ------------------------------------------------------------------ work precision


def work_precision(csv_path, title=None):
    """cpu time against error per integrator, from benchmarks/work_precision.sh's CSV."""
    with _builtin_open(csv_path) as fh:
        rows = list(csv.DictReader(fh))
    ok = [r for r in rows if r.get("wall_s") and r.get("error_ug") not in ("", "time-mismatch", None)]
    if not ok:
        raise InputError("%s: no successful runs" % csv_path)
    fig, ax = plt.subplots(figsize=(7.5, 5.4))
    for m in dict.fromkeys(r["method"] for r in ok):
        pts = sorted((float(r["cpu_s"]), max(float(r["error_ug"]), 1e-12), r["accuracy"]) for r in ok
                     if r["method"] == m)
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=m)
        for w, e, a in pts:
            ax.annotate(a, (w, e), fontsize=6, alpha=0.6, xytext=(2, 2), textcoords="offset points")
    ax.axhline(1e-4, color="k", ls="--", lw=0.8, label="1e-4 ug")
    ax.set_xlabel("cpu time [s] (user + sys of the whole arisim run)")
    ax.set_ylabel("max |f_rack_cm - f_ref| [ug]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    _suptitle(fig, title or ok[0].get("scenario", _stem(csv_path)), "work-precision",
              "labels: integrator.accuracy")
    return _finish(fig)


# ------------------------------------------------------------------ files -> PNGs


def _save(fig, path, dpi):
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    print("wrote %s" % path)
    for n in getattr(fig, "arisim_notes", []):  # what the figure marks, for a reader of the terminal
        print("  %s" % n)
    return path


def plot_file(paths, outdir=".", name=None, signals=None, analysis=None, labels=None, title=None, dpi=120,
              magnitude_only=False, phase_only=False, hlines=(), fmin=None, fmax=None, x=None, y=None,
              metric=None):
    """Writes every figure the file(s) support as PNG into outdir; returns the paths written.

    Files are named NAME_FIGURE.png (NAME: `name`, default the first file's stem); with `name`
    and a single figure, NAME.png.  Several freqresp files are overlaid on one Bode figure."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [str(p) for p in paths]
    kinds = [detect(p) for p in paths]
    if len(set(kinds)) > 1 or (len(paths) > 1 and kinds[0] != "freqresp"):
        raise InputError("several files go on one figure only for freqresp outputs (got: %s)"
                         % ", ".join("%s (%s)" % (p, k) for p, k in zip(paths, kinds)))
    kind = kinds[0]
    os.makedirs(outdir, exist_ok=True)
    stem = name or _stem(paths[0])
    figs = []  # (figure name, thunk)
    p0 = paths[0]
    if kind == "run":
        figs.append(("time", lambda: time_history(p0, signals, title)))
        src = analysis or p0
        an = analyses(src, signals)
        if an:
            figs.append(("bands", lambda: bands(p0, signals, title, analysis=src)))
            if any(a.frequency is not None and a.psd_g2 is not None for a in an):
                figs.append(("psd", lambda: psd(p0, signals, title, analysis=src)))
        else:
            sys.stderr.write("arisim plot: note: %s has no /analysis: only the time history is drawn "
                             "(`arisim analyze %s` adds the band RMS and PSD)\n" % (p0, p0))
    elif kind == "analyze":
        figs.append(("bands", lambda: bands(p0, signals, title)))
    elif kind == "freqresp":
        figs.append(("bode", lambda: bode(paths, labels, title, magnitude_only, phase_only, hlines, fmin, fmax)))
    elif kind == "terms":
        figs.append(("terms", lambda: terms(p0, signals[0] if signals else None, title=title)))
    elif kind == "rme":
        figs.append(("rme", lambda: rme(p0, title)))
    elif kind == "sweep":
        figs.append(("sweep", lambda: sweep(p0, metric, x, signals, title)))
        if y:
            m = metric or next(k for k in _sweep_table(p0)["summary"] if k.endswith("/worst_band_ratio"))
            xx = x or _default_x(p0)
            figs.append(("map", lambda: sweep_map(p0, m, xx, y, title)))
    elif kind == "work-precision":
        figs.append(("work_precision", lambda: work_precision(p0, title)))
    out = []
    for fname, make in figs:
        png = os.path.join(outdir, (stem if (name and len(figs) == 1) else "%s_%s" % (stem, fname)) + ".png")
        out.append(_save(make(), png, dpi))
    return out


def _default_x(p):
    t = _sweep_table(p)
    ok = t["status"] == "ok"
    scalar = [k for k in _varying(t, ok) if t["param"][k].shape[1] == 1]
    return max(scalar, key=lambda k: len(set(t["param"][k][ok, 0])))


def _split_label(arg):
    """"file.json:label" (a ':' after an existing file name) -> (file, label)."""
    if os.path.exists(arg):
        return arg, None
    i = arg.find(":")
    while i >= 0:
        if os.path.exists(arg[:i]):
            return arg[:i], arg[i + 1:]
        i = arg.find(":", i + 1)
    return arg, None


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="arisim plot", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="PNG figures of arisim outputs (the kind of each file is detected).",
        epilog=__doc__.split("Inputs and figures:", 1)[1])
    ap.add_argument("files", nargs="+", help="output file(s); freqresp files may be FILE:LABEL and overlay")
    ap.add_argument("-o", "--outdir", default=".", help="directory for the PNGs (default: .)")
    ap.add_argument("--name", help="file name stem (default: the first file's stem)")
    ap.add_argument("--signal", action="append", default=[], help="signal path (run, analyze, terms, sweep)")
    ap.add_argument("--analysis", help="HDF5 file whose /analysis supplements a run's")
    ap.add_argument("--title", help="figure title after the scenario name (freqresp) or in its place")
    ap.add_argument("--dpi", type=int, default=120)
    ap.add_argument("--magnitude-only", action="store_true")
    ap.add_argument("--phase-only", action="store_true")
    ap.add_argument("--hline", action="append", default=[], help="Bode reference line DB[:LABEL]")
    ap.add_argument("--fmin", type=float)
    ap.add_argument("--fmax", type=float)
    ap.add_argument("--x", help="sweep: parameter on the horizontal axis")
    ap.add_argument("--y", help="sweep: second parameter, adds a map")
    ap.add_argument("--metric", help="sweep: summary column (default SIG/worst_band_ratio for every signal)")
    a = ap.parse_args(argv)
    files, labels = [], []
    for f in a.files:
        p, lab = _split_label(f)
        files.append(p)
        labels.append(lab)
    try:
        plot_file(files, a.outdir, a.name, a.signal or None, a.analysis, labels, a.title, a.dpi, a.magnitude_only,
                  a.phase_only, a.hline, a.fmin, a.fmax, a.x, a.y, a.metric)
    except (InputError, KeyError) as e:
        sys.stderr.write("arisim plot: error: %s\n" % (e.args[0] if e.args else e))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
