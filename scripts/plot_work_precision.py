#!/usr/bin/python3
"""Work-precision figure from benchmarks/work_precision.sh's CSV.

usage: /usr/bin/python3 scripts/plot_work_precision.py WORK/work_precision_SCENARIO.csv [OUT.png]
(default OUT: docs/figures/work_precision_SCENARIO.png)"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    rows = list(csv.DictReader(open(sys.argv[1])))
    ok = [r for r in rows if r["wall_s"] and r["error_ug"] not in ("", "time-mismatch")]
    if not ok:
        print("no successful runs in", sys.argv[1])
        return 1
    scen = ok[0]["scenario"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "docs", "figures", f"work_precision_{scen}.png")
    fig, ax = plt.subplots(figsize=(7, 5))
    for m in dict.fromkeys(r["method"] for r in ok):
        pts = sorted((float(r["cpu_s"]), max(float(r["error_ug"]), 1e-12), r["accuracy"]) for r in ok if r["method"] == m)
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=m)
        for w, e, a in pts:
            ax.annotate(a, (w, e), fontsize=6, alpha=0.6, xytext=(2, 2), textcoords="offset points")
    ax.axhline(1e-4, color="k", ls="--", lw=0.8, label="1e-4 ug")
    ax.set_xlabel("cpu time [s] (user + sys of the whole arisim run; steadier than wall on a shared machine)")
    ax.set_ylabel("max |f_rack_cm - f_ref| [ug]")
    ax.set_title(f"work-precision, {scen} (labels: integrator.accuracy)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
