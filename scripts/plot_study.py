#!/usr/bin/python3
"""Convergence plot of a pum study: one line per series x norm, the fitted rate in the legend,
the study's description as title.

  x = "dofs" or "h": error against DOFs (or h), log-log.
  x = "sqrt_dofs":   error against √DOFs, semilog (exponential convergence is a straight
                     line), and beside it the condition estimate against the enrichment degree p
                     for every series in which p varies (p-enrichment studies).
  x = "seconds":     error against the total wall time of each run, log-log.

A second figure, front.png, whatever x: every series' runs as error (first norm) against total
seconds, log-log, with the speed–accuracy front of study.json (the runs no other run beats in
both time and error) ringed in black and joined by a step line.

Usage: /usr/bin/python3 scripts/plot_study.py OUT_DIR
Reads OUT_DIR/results.csv and OUT_DIR/study.json (both written by `pum study`, see
lib/io/study.hpp) and writes OUT_DIR/convergence.png and OUT_DIR/front.png. The rates are not refitted here: they
come from study.json, so plot and rates.md always agree. Takes about a second (matplotlib).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NORM_TITLES = {"l2": "L2", "h1": "H1", "energy": "energy"}
NORM_STYLES = {"l2": ("-", "o"), "h1": ("--", "s"), "energy": (":", "^")}


def number(row, key):
    value = row.get(key, "")
    return float(value) if value not in ("", None) else None


def main(out_dir):
    with open(os.path.join(out_dir, "study.json")) as f:
        meta = json.load(f)
    with open(os.path.join(out_dir, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]

    axis = meta["x"]  # "dofs", "h" or "sqrt_dofs"
    column = {"sqrt_dofs": "dofs", "seconds": "total"}.get(axis, axis)
    rates = {(r["series"], r["norm"]): r for r in meta["rates"]}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    p_study = axis == "sqrt_dofs"
    fig, axes = plt.subplots(1, 2 if p_study else 1, figsize=(13 if p_study else 7.5, 5.5))
    ax = axes[0] if p_study else axes
    lines = 0
    for s, label in enumerate(meta["series"]):
        series_rows = [r for r in rows if int(r["series"]) == s]
        for norm in meta["norms"]:
            points = [(number(r, column), number(r, norm)) for r in series_rows]
            points = sorted(p for p in points if p[0] and p[1] and p[0] > 0 and p[1] > 0)
            if not points:
                continue
            if p_study:
                points = [(math.sqrt(x), y) for x, y in points]
            rate = rates.get((s, norm), {}).get("all")
            legend = f"{label}, {NORM_TITLES[norm]}"
            if rate is not None:
                legend += f" (b = {rate:.2f})" if p_study else f" (rate {rate:.2f})"
            style, marker = NORM_STYLES[norm]
            plot = ax.semilogy if p_study else ax.loglog
            plot([p[0] for p in points], [p[1] for p in points], linestyle=style,
                 marker=marker, color=colours[s % len(colours)], label=legend)
            lines += 1

    ax.set_xlabel({"dofs": "degrees of freedom", "h": "h", "sqrt_dofs": "√(degrees of freedom)",
                   "seconds": "wall time of the run (s)"}[axis])
    ax.set_ylabel("relative error")
    if axis == "h":
        ax.invert_xaxis()  # refinement goes to the right either way
    ax.set_title(meta.get("description") or "convergence study")
    ax.grid(True, which="both", alpha=0.3)
    if lines:
        ax.legend(fontsize="small")

    if p_study:
        cond_ax = axes[1]
        drawn = 0
        for s, label in enumerate(meta["series"]):
            points = sorted((number(r, "degree"), number(r, "condition")) for r in rows if int(r["series"]) == s
                            and number(r, "degree") is not None and number(r, "condition"))
            if len({p for p, _ in points}) < 2:
                continue  # p fixed (an h-refinement series)
            # κ = ∞ (numerically singular: λ_min at round-off) is drawn at 1/eps, hollow.
            finite = [(p, c) for p, c in points if math.isfinite(c)]
            singular = [p for p, c in points if not math.isfinite(c)]
            colour = colours[s % len(colours)]
            cond_ax.semilogy([p for p, _ in finite], [c for _, c in finite], marker="o", color=colour, label=label)
            if singular:
                cond_ax.semilogy(singular, [1.0 / 2.2e-16] * len(singular), linestyle="none", marker="o",
                                 markerfacecolor="none", color=colour, label=f"{label}: ≥ 1/eps (singular)")
            drawn += 1
        cond_ax.set_xlabel("enrichment degree p")
        cond_ax.set_ylabel("condition estimate of D^-1/2 K D^-1/2")
        cond_ax.set_title("conditioning against p")
        cond_ax.grid(True, which="both", alpha=0.3)
        if drawn:
            cond_ax.legend(fontsize="small")

    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "convergence.png"), dpi=150)
    plt.close(fig)
    plot_front(out_dir, meta, rows, colours)
    return 0


def plot_front(out_dir, meta, rows, colours):
    norm = meta["norms"][0]
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for s, label in enumerate(meta["series"]):
        points = sorted((number(r, "total"), number(r, norm)) for r in rows if int(r["series"]) == s
                        and number(r, "total") and number(r, norm))
        points = [p for p in points if p[0] > 0 and p[1] > 0]
        if points:
            ax.loglog([p[0] for p in points], [p[1] for p in points], linestyle="none", marker="o",
                      color=colours[s % len(colours)], label=label)
    front = [f for f in meta.get("front", []) if f["seconds"] > 0 and f["error"] > 0]
    if front:
        ax.step([f["seconds"] for f in front], [f["error"] for f in front], where="post", color="black",
                linewidth=1, label="front")
        ax.loglog([f["seconds"] for f in front], [f["error"] for f in front], linestyle="none", marker="o",
                  markersize=11, markerfacecolor="none", markeredgecolor="black", markeredgewidth=1.5)
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel(f"relative {NORM_TITLES[norm]} error")
    ax.set_title((meta.get("description") or "study") + ": speed–accuracy front", fontsize="medium")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "front.png"), dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
