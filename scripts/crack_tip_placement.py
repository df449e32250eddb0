#!/usr/bin/python3
"""Benchmark 2 of docs/results-cracks.md: the antiplane edge crack on FE P1 with the tip inside a
cell, on a node, on a cell edge, 1e-8 of a cell beyond it, and rotated by 30 degrees; topological
and geometric (radius 0.3) tip enrichment. Prints the Markdown table.

Usage: /usr/bin/python3 scripts/crack_tip_placement.py build/drivers/pum
"""
import json
import math
import subprocess
import sys
import tempfile


def main(pum):
    h = 2 / 39
    cases = [("tip inside a cell (benchmark 1)", 40, (0.0, 0.0), 0.0),
             ("tip on a node", 41, (0.0, 0.0), 0.0),
             ("tip on a cell edge", 40, (-1 + 20 * h, 0.0), 0.0),
             ("tip 1e-8 of a cell from an edge", 40, (-1 + 20 * h + 1e-8 * h, 0.0), 0.0),
             ("rotated by 30° about the tip", 40, (0.0, 0.0), math.pi / 6)]
    print("| configuration | nodes | selection | DOFs | energy error | K_III error | ring spread | warnings |")
    print("|---|---:|---|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for label, n, tip, angle in cases:
            for radius in (0.0, 0.3):
                start = [-1.0, tip[1] - (tip[0] + 1.0) * math.tan(angle)]
                crack = {"points": [start, list(tip)]}
                if radius > 0:
                    crack["tip_radius"] = radius
                problem = {"domain": {"kind": "rectangle", "box": [[-1, -1], [1, 1]]}, "nodes": {"n": [n, n]},
                           "pu": {"kind": "fe_hats"}, "cracks": [crack],
                           "exact": {"kind": "crack_antiplane", "tip": list(tip), "direction": angle,
                                     "k_iii": 1, "mu": 1},
                           "output": {"vtu": False}}
                with open(f"{tmp}/p.json", "w") as f:
                    json.dump(problem, f)
                subprocess.run([pum, "run", f"{tmp}/p.json", "--out", f"{tmp}/out"], check=True, capture_output=True)
                with open(f"{tmp}/out/result.json") as f:
                    r = json.load(f)
                t = r["stress_intensity"][0]
                selection = "geometric 0.3" if radius else "topological"
                print(f"| {label} | {n}² | {selection} | {r['dofs']} | {r['errors']['energy']:.3e} | "
                      f"{t['relative_error']:.1e} | {t['ring_spread']:.1e} | {len(r['warnings'])} |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
