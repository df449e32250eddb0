#!/usr/bin/python3
"""Convergence plot of a pum study: error against DOFs (or h), log-log, one line per
series x norm, the fitted rate in the legend, the study's description as title.

Usage: /usr/bin/python3 scripts/plot_study.py OUT_DIR
Reads OUT_DIR/results.csv and OUT_DIR/study.json (both written by `pum study`, see
lib/io/study.hpp) and writes OUT_DIR/convergence.png. The rates are not refitted here: they
come from study.json, so plot and rates.md always agree. Takes about a second (matplotlib).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NORM_TITLES = {"l2": "L2", "h1": "H1", "energy": "energy"}
NORM_STYLES = {"l2": ("-", "o"), "h1": ("--", "s"), "energy": (":", "^")}


def main(out_dir):
    with open(os.path.join(out_dir, "study.json")) as f:
        meta = json.load(f)
    with open(os.path.join(out_dir, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]

    axis = meta["x"]  # "dofs" or "h"
    rates = {(r["series"], r["norm"]): r for r in meta["rates"]}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    lines = 0
    for s, label in enumerate(meta["series"]):
        series_rows = [r for r in rows if int(r["series"]) == s]
        for norm in meta["norms"]:
            points = [(float(r[axis]), float(r[norm])) for r in series_rows
                      if r[axis] and r[norm] and float(r[axis]) > 0 and float(r[norm]) > 0]
            if not points:
                continue
            points.sort()
            rate = rates.get((s, norm), {}).get("all")
            legend = f"{label}, {NORM_TITLES[norm]}"
            legend += f" (rate {rate:.2f})" if rate is not None else ""
            style, marker = NORM_STYLES[norm]
            ax.loglog([p[0] for p in points], [p[1] for p in points], linestyle=style,
                      marker=marker, color=colours[s % len(colours)], label=legend)
            lines += 1

    ax.set_xlabel("degrees of freedom" if axis == "dofs" else "h")
    ax.set_ylabel("relative error")
    if axis == "h":
        ax.invert_xaxis()  # refinement goes to the right either way
    ax.set_title(meta.get("description") or "convergence study")
    ax.grid(True, which="both", alpha=0.3)
    if lines:
        ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "convergence.png"), dpi=150)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
