#!/usr/bin/python3
"""The solution of a crack problem as a colour plot with the cracks drawn (issue 11).

Reads OUT_DIR/solution.vtu and OUT_DIR/result.json (`pum run FILE --out OUT_DIR`): the quads of
the VTU and the per-face polygons that the writer makes where a crack cuts a quad (its points on
the crack appear once per face, lib/io/vtu_writer.hpp), split into triangles, so the colours jump
across the crack instead of being smeared over a quad; the cracks' polylines (result.json's
resolved problem) in black, their tips as dots. Left: u_h; right, when the VTU has the exact field,
the error u − u_h.

Usage: /usr/bin/python3 scripts/plot_crack_solution.py OUT_DIR [PNG]
Writes PNG (default OUT_DIR/solution.png). About a second for a 101 × 101 VTU.
"""
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402


def data_array(text, name):
    m = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % re.escape(name), text, re.S)
    if not m:
        return None
    return [float(v) for v in m.group(1).split()]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    out = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) == 3 else os.path.join(out, "solution.png")
    text = open(os.path.join(out, "solution.vtu")).read()
    result = json.load(open(os.path.join(out, "result.json")))
    xyz = data_array(text, "coordinates")
    x, y = xyz[0::3], xyz[1::3]
    connectivity = [int(v) for v in data_array(text, "connectivity")]
    offsets = [int(v) for v in data_array(text, "offsets")]
    triangles, start = [], 0
    for end in offsets:  # quads and convex polygons: fans from their first point
        cell = connectivity[start:end]
        triangles += [[cell[0], cell[k], cell[k + 1]] for k in range(1, len(cell) - 1)]
        start = end
    grid = mtri.Triangulation(x, y, triangles)
    fields = [("u_h", data_array(text, "u_h"))]
    error = data_array(text, "error")
    if error is not None:
        fields.append(("error u − u_h", error))
    fig, axes = plt.subplots(1, len(fields), figsize=(5.2 * len(fields), 4.4), squeeze=False)
    cracks = result["problem"].get("cracks", [])
    for ax, (title, values) in zip(axes[0], fields):
        if title == "u_h":
            shading = ax.tripcolor(grid, values, shading="gouraud", cmap="viridis")
        else:  # symmetric about 0
            bound = max(abs(v) for v in values) or 1.0
            shading = ax.tripcolor(grid, values, shading="gouraud", cmap="RdBu_r", vmin=-bound, vmax=bound)
        fig.colorbar(shading, ax=ax, shrink=0.85)
        for crack in cracks:
            px = [p[0] for p in crack["points"]]
            py = [p[1] for p in crack["points"]]
            ax.plot(px, py, color="black", linewidth=1.6)
        for tip in result.get("stress_intensity", []):
            ax.plot(tip["point"][0], tip["point"][1], "o", color="black", markersize=4)
        ax.set_aspect("equal")
        ax.set_title(title)
    errors = result.get("errors") or {}
    label = result.get("pu", "")
    if errors:
        label += ", energy error %.2e" % errors["energy"]
    fig.suptitle(label, fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)


if __name__ == "__main__":
    main()
