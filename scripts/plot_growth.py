#!/usr/bin/python3
"""Plots of a pum crack-growth run (`pum grow`, lib/io/growth_runner.hpp).

path.png:      the domain outline and its holes, the initial cracks (grey), the path of every tip
               (one marker per step, coloured by tip) and the reference path of the problem
               (growth.reference_path, dashed) when it gives one.
k_history.png: K_I, K_II and K_eq of every tip against the crack length a, and with Paris' law
               beside it the cycle count N against a.

Usage: /usr/bin/python3 scripts/plot_growth.py OUT_DIR
Reads OUT_DIR/path.csv and OUT_DIR/growth.json, writes OUT_DIR/path.png and OUT_DIR/k_history.png.
About a second (matplotlib).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "growth.json")) as f:
        meta = json.load(f)
    tips = {}
    with open(os.path.join(out, "path.csv")) as f:
        for row in csv.DictReader(f):
            tips.setdefault((int(row["crack"]), row["end"]), []).append({k: float(v) if k != "end" else v for k, v in row.items()})

    fig, ax = plt.subplots(figsize=(6, 6))
    for k, ring in enumerate(meta["rings"]):
        xs = [p[0] for p in ring] + [ring[0][0]]
        ys = [p[1] for p in ring] + [ring[0][1]]
        ax.plot(xs, ys, "k-", lw=1.0)
        if k > 0:
            ax.fill(xs, ys, color="0.85")
    for c in meta["initial_cracks"]:
        ax.plot([p[0] for p in c], [p[1] for p in c], "-", color="0.5", lw=2.5, label="initial crack")
    for (crack, end), rows in sorted(tips.items()):
        ax.plot([r["x"] for r in rows], [r["y"] for r in rows], ".-", lw=1.2, ms=4, label=f"crack {crack} {end}")
    if "reference_path" in meta:
        ref = meta["reference_path"]
        ax.plot([p[0] for p in ref], [p[1] for p in ref], "k--", lw=1.0, label="reference")
    # A path small against the domain (a centre crack in a large plate): zoom to the cracks.
    pts = [p for c in meta["initial_cracks"] for p in c] + [(r["x"], r["y"]) for rows in tips.values() for r in rows]
    outer = meta["rings"][0]
    span = max(max(p[0] for p in outer) - min(p[0] for p in outer), max(p[1] for p in outer) - min(p[1] for p in outer))
    x0, x1 = min(p[0] for p in pts), max(p[0] for p in pts)
    y0, y1 = min(p[1] for p in pts), max(p[1] for p in pts)
    size = max(x1 - x0, y1 - y0)
    zoomed = size < 0.3 * span
    if zoomed:
        pad = 0.2 * size
        cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        ax.set_xlim(cx - 0.5 * size - pad, cx + 0.5 * size + pad)
        ax.set_ylim(cy - 0.5 * size - pad, cy + 0.5 * size + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=8)
    ax.set_title(f"{meta['description']}\n{meta['criterion']}, stop: {meta['stop']}" + (" (zoomed to the cracks)" if zoomed else ""),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path.png"), dpi=120)
    plt.close(fig)

    paris = meta.get("paris", False)
    fig, axes = plt.subplots(1, 2 if paris else 1, figsize=(11 if paris else 6, 4.5), squeeze=False)
    ax = axes[0][0]
    for (crack, end), rows in sorted(tips.items()):
        a = [r["a"] for r in rows]
        line, = ax.plot(a, [r["K_I"] for r in rows], "o-", ms=3, label=f"K_I crack {crack} {end}")
        ax.plot(a, [r["K_II"] for r in rows], "s--", ms=3, color=line.get_color(), label=f"K_II crack {crack} {end}")
        ax.plot(a, [r["K_eq"] for r in rows], ":", color=line.get_color(), label=f"K_eq crack {crack} {end}")
    ax.set_xlabel("crack length a")
    ax.set_ylabel("K")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(meta["description"], fontsize=9)
    if paris:
        ax = axes[0][1]
        for (crack, end), rows in sorted(tips.items()):
            ax.plot([r["cycles"] for r in rows], [r["a"] for r in rows], "o-", ms=3, label=f"crack {crack} {end}")
        ax.set_xlabel("cycles N")
        ax.set_ylabel("crack length a")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "k_history.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
