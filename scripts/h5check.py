#!/usr/bin/env python3
"""Checks an arisim HDF5 output file with h5py (independent of the C++ reader).

usage: h5check.py FILE [--complete 0|1] [--rows DATASET=N ...]

Checks that the file opens, that the root attributes are present and read as
str (complete as an integer), that every dataset carries str attributes
"units" and "frame", and the optional expectations.  Prints one line per
problem and exits 1 when there is any, 0 otherwise (2 when h5py is missing).
"""
import argparse
import sys

try:
    import h5py
except ImportError:  # pragma: no cover
    print("h5check: h5py is not available", file=sys.stderr)
    sys.exit(2)

ROOT_STR = ["program_version", "git_commit", "scenario_yaml", "scenario_json", "model", "created", "status"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--complete", type=int, choices=[0, 1])
    ap.add_argument("--rows", action="append", default=[], metavar="DATASET=N")
    args = ap.parse_args()

    problems = []
    with h5py.File(args.file, "r") as f:
        for name in ROOT_STR:
            if name not in f.attrs:
                problems.append(f"root attribute {name!r} missing")
            elif not isinstance(f.attrs[name], str):
                problems.append(f"root attribute {name!r} is {type(f.attrs[name]).__name__}, not str")
        if "complete" not in f.attrs:
            problems.append("root attribute 'complete' missing")
        else:
            complete = int(f.attrs["complete"])
            if args.complete is not None and complete != args.complete:
                problems.append(f"complete = {complete}, expected {args.complete}")

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                for a in ("units", "frame"):
                    if a not in obj.attrs:
                        problems.append(f"/{name}: attribute {a!r} missing")
                    elif not isinstance(obj.attrs[a], str):
                        problems.append(f"/{name}: attribute {a!r} is not str")
                obj[()]  # every stored sample must be readable

        f.visititems(visit)

        for spec in args.rows:
            path, _, n = spec.rpartition("=")
            if path not in f:
                problems.append(f"{path}: missing")
            elif f[path].shape[0] != int(n):
                problems.append(f"{path}: {f[path].shape[0]} rows, expected {n}")

    for p in problems:
        print(f"{args.file}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
