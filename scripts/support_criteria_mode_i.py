#!/usr/bin/python3
"""Benchmark 2 of docs/results-support-criteria.md: the mode-I near-tip field of
docs/results-fracture.md benchmark 1 (plane-strain elasticity, E = 1, ν = 0.3, [−0.5, 0.5]², edge
crack y = 0, x ≤ 0, the Williams field with K_I = 1 as Nitsche data on ∂Ω) with MLS and the
support criteria, against the extrinsic Heaviside + tip enrichment on the same nodes, and the
criterion with the elastic tip functions only (no Heaviside). Runs every configuration with
`pum run` and prints a Markdown table (unknowns, seconds, κ, ‖c‖/‖u_h‖, energy error, K_I error,
K_II, ring spread) and the energy rate in h fitted over the node counts.

Usage: /usr/bin/python3 scripts/support_criteria_mode_i.py build/drivers/pum [--order 1]
           [--n 10 20 40 80] [--factor 2] [--cases all|criteria]
"""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from support_criteria_table import fit, print_rates, run_problem  # noqa: E402

TIP = {"kind": "crack_tip", "crack": 0, "functions": "elastic"}
# label, support criterion (None: none), enrichment functions (None: the cracks section's default),
# crack entry extras
CASES = [("visibility", {"kind": "visibility"}, None, {}),
         ("diffraction γ=1", {"kind": "diffraction", "gamma": 1}, None, {}),
         ("diffraction γ=2", {"kind": "diffraction", "gamma": 2}, None, {}),
         ("transparency γ=2", {"kind": "transparency", "gamma": 2}, None, {}),
         ("diffraction γ=2 + tip (topological)", {"kind": "diffraction", "gamma": 2}, [TIP], {}),
         ("diffraction γ=2 + tip (r = 0.1)", {"kind": "diffraction", "gamma": 2}, [dict(TIP, radius=0.1)], {}),
         ("Heaviside + tip (extrinsic, topological)", None, None, {}),
         ("Heaviside + tip (extrinsic, r = 0.1)", None, None, {"tip_radius": 0.1})]


def problem(n, order, factor, criterion, functions, crack):
    pu = {"kind": "mls", "order": order, "dilatation": {"factor": factor}}
    if criterion is not None:
        pu["support_criterion"] = criterion
    p = {"domain": {"kind": "rectangle", "box": [[-0.5, -0.5], [0.5, 0.5]]}, "nodes": {"n": [n, n]}, "pu": pu,
         "cracks": [dict({"points": [[-0.5, 0.0], [0.0, 0.0]]}, **crack)],
         "pde": {"kind": "elasticity", "E": 1.0, "nu": 0.3, "plane": "strain"},
         "exact": {"kind": "williams", "tip": [0, 0], "direction": 0, "k_i": 1, "k_ii": 0, "E": 1.0, "nu": 0.3,
                   "plane": "strain"},
         "boundary": [{"part": "all", "kind": "dirichlet", "value": "exact"}], "essential": {"method": "nitsche"},
         "output": {"vtu": False}}
    if functions is not None:
        p["enrichment"] = {"functions": functions}
    return p


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("pum")
    parser.add_argument("--order", type=int, default=1)
    parser.add_argument("--n", type=int, nargs="+", default=[10, 20, 40])
    parser.add_argument("--factor", type=float, default=2)
    parser.add_argument("--cases", nargs="+", help="labels to run (default: all)")
    args = parser.parse_args()
    print(f"\nMLS {args.order}, ρ/h = {args.factor:g}\n")
    print("| case | nodes | unknowns | s | κ | ‖c‖/‖u_h‖ | energy error | K_I error | K_II | ring spread |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|", flush=True)
    rates = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, criterion, functions, crack in CASES:
            if args.cases and label not in args.cases:
                continue
            hs, errors = [], []
            for n in args.n:
                r, failure = run_problem(args.pum, problem(n, args.order, args.factor, criterion, functions, crack), tmp)
                if r is None:
                    print(f"| {label} | {n}² | — | {failure} | | | | | | |")
                    continue
                k = r["stress_intensity"][0]
                e = r["errors"]["energy"]
                hs.append(1 / (n - 1))
                errors.append(e)
                print(f"| {label} | {n}² | {r['unknowns']} | {r['timings']['total']:.1f} | "
                      f"{r.get('condition') or float('nan'):.1e} | {r.get('coefficient_ratio', float('nan')):.2f} | "
                      f"{e:.3e} | {k['k_i'] - 1:+.1e} | {k['k_ii']:+.1e} | {k['ring_spread']:.1e} |", flush=True)
            if len(errors) >= 2:
                rates.append((label, fit(hs, errors), fit(hs[-2:], errors[-2:])))
    print_rates("case", rates)


if __name__ == "__main__":
    main()
