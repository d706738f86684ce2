"""What the Python tests share: the repository, the build, the binary, the package.

ctest runs them with PYTHONPATH=build/python, ARISIM_SOURCE_DIR and ARISIM_BIN set
(tests/python/CMakeLists.txt); run by hand the same way:
    PYTHONPATH=build/python ARISIM_BIN=build/arisim /usr/bin/python3 -m unittest discover -s tests/python -v
"""
import os
import subprocess
import sys

ROOT = os.environ.get("ARISIM_SOURCE_DIR") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("ARISIM_BIN") or os.path.join(ROOT, "build", "arisim")


def scenario(name):
    return os.path.join(ROOT, "scenarios", name)


def cli(*args, cwd=None):
    """Runs the arisim binary; returns the CompletedProcess (raises on a non-zero exit)."""
    p = subprocess.run([BIN] + [str(a) for a in args], cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        raise AssertionError("arisim %s failed (%d):\n%s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p


def h5_datasets(path):
    """Every dataset of an HDF5 file: {name without '/': numpy array}."""
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu":
                out[name] = obj[()]
        f.visititems(visit)
    return out
