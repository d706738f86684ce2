"""The cases of a sweep file as a Python benchmark drives them: the base
scenario with the file's common overrides applied, and each grid point as a
list of (key, --set text) pairs, first grid key slowest (the order
`arisim sweep` runs them in)."""
import itertools
import json
import os

import yaml

import arisim


def yaml_value(v):
    """A sweep value as --set text: "30 slug", true, [1 ft, 2 ft, 3 ft]."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    return str(v)


def load(sweep_path, max_cases=None):
    """(base Scenario, cases) of the sweep file at sweep_path."""
    spec = yaml.safe_load(open(sweep_path))
    base = arisim.Scenario.load(os.path.join(os.path.dirname(os.path.abspath(sweep_path)), spec["base"]))
    for o in spec.get("overrides", []):
        for k, v in ([o.split("=", 1)] if isinstance(o, str) else [(k, json.dumps(v)) for k, v in o.items()]):
            base.set(k, v)
    base.set("duration", str(spec["duration"]))
    grid = spec["study"]["grid"]
    keys = list(grid)
    cases = [list(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]
    return base, cases[:max_cases]
