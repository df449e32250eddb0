#!/usr/bin/env python3
"""Issue 12 benchmarks (docs/results-fracture.md): K_I and K_II against their reference values.

  1, 2. The near-tip studies problems/elastic_mode_i_study.json and elastic_mixed_mode_study.json,
     each series at 20², 40² and 80² nodes, plus FE P1 with the cut-off blending: energy error,
     K_I and K_II against the Williams field's.

  3. Edge crack, plate W = 1 × height 2, uniform tension σ = 1 on top and bottom, a/W = 0.2 … 0.6:
     K_I = σ√(πa)·F(a/W), Tada's F(r) = 1.12 − 0.231r + 10.55r² − 21.72r³ + 30.39r⁴ (±0.5 % for
     r ≤ 0.6; post/fracture_references.hpp has the same formula for the tests).
  4. Inclined centre crack, half-length a = 1 at β = 20°, 45° from the x-axis, 40 × 40 plate
     under σ_yy = 1: K_I = σ√(πa)cos²β, K_II = σ√(πa)sinβcosβ (the finite plate leaves ≈ 0.15 %).

The plates are free on their sides. To remove the rigid-body motions without a pure-traction
problem, both displacement components are fixed on a short segment (length 0.02 for the edge
crack, 0.2 for the centre crack) in the middle of the right side, far from the crack; the
constraint is St Venant-local.

  fracture_benchmarks.py PUM [--out DIR]

Prints a markdown table (DOFs, seconds, K, reference, relative errors).

  fracture_benchmarks.py PUM --energy

Benchmark 1's energy target (energy error ≤ 1 % at ≤ 10⁴ unknowns): FE P1 with larger tip zones,
the cut-off, a CGAL mesh graded to the tip, MLS 1 and MLS 2 (geometric and cut-off), each row with
unknowns, seconds, κ, ‖c‖/‖u_h‖, the energy error and the K errors (about 10 min on 2 cores).

  fracture_benchmarks.py PUM --pressure

A pressurised centre crack (half-length 1, pressure 1 on both faces, 40 × 40 plate, free sides):
K_I against p√(πa)·√sec(πa/W) (Feddersen's width correction, 0.15 %).

  fracture_benchmarks.py PUM --p-enrichment

Benchmark 1's energy table (as --energy) for FE P1 hats × linear Legendre polynomials (p-enrichment)
with the Heaviside jump and the elastic tip functions: geometric tip zone r = 0.1, and the cut-off
[0, 0.4]; then benchmark 2's two FE P1 fields with the cut-off at 30² (about 40 s).

  fracture_benchmarks.py PUM --stages [--bench DIR]

Benchmarks 3 and 4 with every stage's seconds, κ and ‖c‖/‖u_h‖ per run, one row per tip: the
edge cracks and inclined cracks of the main table, then both on the meshes with a uniform fine
disc about each tip (`refine_near` with `inner_radius`, the problem files
bench/fracture/edge_*.json and inclined_*.json; --bench DIR reads them from DIR instead).

  fracture_benchmarks.py --write-bench DIR

Writes those disc-mesh problem files into DIR, and benchmark 1's FE P1 × linear cut-off run at
30² (mode_i_p1_linear_cutoff.json): how bench/fracture/ was made.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def tada(r):
    return 1.12 - 0.231 * r + 10.55 * r**2 - 21.72 * r**3 + 30.39 * r**4


def plate(description, outer, mesh, cracks):
    """A plate under σ_yy = 1 on edge 0 (bottom) and edge 4 (top), free sides, both displacement
    components fixed on edge 2 (the short segment in the middle of the right side)."""
    return {
        "description": description,
        "domain": {"kind": "polygon", "outer": outer},
        "pu": {"kind": "fe_hats", "mesh": dict(kind="generated", **mesh)},
        "pde": {"kind": "elasticity"},
        "cracks": cracks,
        "exact": None,
        "source": 0,
        "boundary": [{"part": "edge:2", "kind": "dirichlet", "value": 0},
                     {"part": "edge:0", "kind": "neumann", "value": [0, -1]},
                     {"part": "edge:4", "kind": "neumann", "value": [0, 1]}],
        "essential": {"method": "nitsche"},
        "output": {"vtu": False, "stress_intensity": True},
    }


def edge_crack(a, size, tip_size, tip_radius):
    e = 0.01
    return plate(f"edge crack a/W = {a:g}", [[0, -1], [1, -1], [1, -e], [1, e], [1, 1], [0, 1]],
                 {"size": size, "refine_near": [{"point": [a, 0], "size": tip_size, "radius": 0.3}]},
                 [{"points": [[0, 0], [a, 0]], "tip_radius": tip_radius}])


def inclined_crack(beta_deg, size, tip_size, tip_radius):
    b = math.radians(beta_deg)
    c, s = math.cos(b), math.sin(b)
    e = 0.1
    tips = [[-c, -s], [c, s]]
    return plate(f"inclined centre crack β = {beta_deg:g}°",
                 [[-20, -20], [20, -20], [20, -e], [20, e], [20, 20], [-20, 20]],
                 {"size": size, "refine_near": [{"point": t, "size": tip_size, "radius": 3.0} for t in tips]},
                 [{"points": tips, "tip_radius": tip_radius}])


def edge_disc_crack(a, size=0.05, disc_size=0.01, disc_radius=0.16, growth=0.3, tip_radius=0.1):
    """Benchmark 3 on a mesh of `disc_size` within `disc_radius` of the tip (refine_near's
    inner_radius), growing by `growth` per unit length to `size`."""
    p = edge_crack(a, size, disc_size, tip_radius)
    p["pu"]["mesh"]["refine_near"] = [{"point": [a, 0], "size": disc_size, "inner_radius": disc_radius,
                                       "radius": round(disc_radius + (size - disc_size) / growth, 6)}]
    p["description"] += (f", FE P1 mesh {disc_size:g} within {disc_radius:g} of the tip, growing {growth:g}/length to "
                         f"{size:g}, geometric r = {tip_radius:g}")
    return p


def inclined_disc_crack(beta_deg, size, disc_size, disc_radius, growth, tip_radius, tip_size=None, radii=None):
    """Benchmark 4 on a mesh of size `disc_size` within `disc_radius` of each tip, growing by
    `growth` per unit length outside (refine_near's inner_radius) to the global `size`; optionally
    `tip_size` within 0.3 of each tip, and explicit SIF ring radii."""
    p = inclined_crack(beta_deg, size, disc_size, tip_radius)
    tips = p["cracks"][0]["points"]
    outer = disc_radius + (size - disc_size) / growth
    refine = [{"point": t, "size": disc_size, "radius": round(outer, 6), "inner_radius": disc_radius} for t in tips]
    if tip_size:
        refine += [{"point": t, "size": tip_size, "radius": 0.3} for t in tips]
    p["pu"]["mesh"]["refine_near"] = refine
    p["description"] += (f", FE P1 mesh {disc_size:g} within {disc_radius:g} of the tips, growing {growth:g}/length to "
                         f"{size:g}, geometric r = {tip_radius:g}")
    if radii:
        p["output"]["stress_intensity"] = {"radii": radii}
    return p


# Benchmark 4 on the disc meshes: (file stem, β, global size, disc size, disc radius, growth, tip zone, tip size, radii).
# "disc": the ≤ 2·10⁴-unknown configuration of docs/results-fracture.md; "disc_fast": the same with
# faster growth outside the discs; "reference": ~10⁵ unknowns, the finite plate's converged K.
DISC_CASES = [(f"{beta}_{stem}", beta, *rest) for beta in (20, 45) for stem, *rest in (
    ("disc", 2.0, 0.1, 1.6, 0.2, 0.25, None, None),
    ("disc_fast", 2.0, 0.1, 1.6, 0.5, 0.25, None, None),
    ("reference", 0.5, 0.04, 1.6, 0.1, 0.25, None, None))]


def study_cases(path, sizes):
    """(label, problem) for every series of a study file at every size: base + set, nodes.n."""
    with open(path) as f:
        study = json.loads("".join(line for line in f if not line.lstrip().startswith("//")))
    for series in study["series"]:
        for n in sizes:
            problem = json.loads(json.dumps(study["base"]))
            problem.update(series.get("set", {}))
            problem["nodes"] = dict(problem.get("nodes", {}), n=[n, n])
            problem.setdefault("output", {})["stress_intensity"] = True
            yield f"{series['label']}, {n}²", problem


def with_cutoff(problem, radii):
    """The FE P1 problem's crack with the cut-off blending instead of its geometric tip zone."""
    p = json.loads(json.dumps(problem))
    p["cracks"] = [{"points": p["cracks"][0]["points"], "enrichment": "none"}]
    p["enrichment"] = {"functions": [{"kind": "heaviside", "crack": 0},
                                     {"kind": "crack_tip", "crack": 0, "blending": "cutoff", "cutoff_radii": radii}]}
    return p


def mode_i(n, pu=None, radius=0.1, cutoff=None, mesh=None, local_dependencies=False, cells=None):
    """Benchmark 1 (problems/elastic_mode_i.json) on n × n nodes or a generated mesh: geometric
    tip zone `radius`, or the cut-off [r0, r1]; `local_dependencies`: only the per-node dependency
    check (the global SPQR check costs most of an MLS cut-off run and finds nothing there)."""
    p = {"description": "mode-I near-tip field",
         "domain": {"kind": "rectangle", "box": [[-0.5, -0.5], [0.5, 0.5]]},
         "nodes": {"kind": "grid", "n": [n, n]}, "pu": pu or {"kind": "fe_hats"},
         "cracks": [{"points": [[-0.5, 0.0], [0.0, 0.0]], "tip_radius": radius}],
         "pde": {"kind": "elasticity"},
         "exact": {"kind": "williams", "tip": [0, 0], "direction": 0, "k_i": 1, "k_ii": 0},
         "source": 0, "boundary": [{"part": "all", "kind": "dirichlet", "value": "exact"}],
         "essential": {"method": "nitsche"}, "output": {"vtu": False, "stress_intensity": True}}
    if mesh:
        p["pu"] = {"kind": "fe_hats", "mesh": mesh}
        del p["nodes"]
    if cutoff:
        p = with_cutoff(p, cutoff)
    if local_dependencies:
        p.setdefault("enrichment", {})["dependencies"] = {"detect": "local"}
    if cells:
        p["integration"] = {"cells": [cells, cells]}
    return p


def with_linear(problem):
    """p-enrichment: every node's PU function also times the linear Legendre polynomials (FE P1 hats ×
    {1, ξ, η}), on top of the problem's crack functions (written out as enrichment entries)."""
    p = json.loads(json.dumps(problem))
    if "enrichment" not in p or "functions" not in p["enrichment"]:
        crack = p["cracks"][0]
        p["cracks"] = [{"points": crack["points"], "enrichment": "none"}]
        p.setdefault("enrichment", {})["functions"] = [
            {"kind": "heaviside", "crack": 0}, {"kind": "crack_tip", "crack": 0, "radius": crack["tip_radius"]}]
    for f in p["enrichment"]["functions"]:
        if f["kind"] == "crack_tip":
            f["functions"] = "elastic"
    p["enrichment"]["functions"].insert(0, {"kind": "polynomial", "degree": 1})
    return p


def p_enrichment_cases():
    """Benchmark 1 with FE P1 × linear polynomials: geometric tip r = 0.1, and the cut-off [0, 0.4]."""
    cases = [(f"FE P1 × linear, geometric r = 0.1, {n}²", with_linear(mode_i(n))) for n in (20, 30, 40)]
    cases += [(f"FE P1 × linear, cut-off [0, 0.4], {n}²", with_linear(mode_i(n, cutoff=[0.0, 0.4])))
              for n in (20, 26, 30, 40)]
    source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for label, p in study_cases(os.path.join(source, "problems", "elastic_mixed_mode_study.json"), (30,)):
        if "FE P1" in label:  # benchmark 2, K_I = K_II = 1: the K_II column is K_II − 1
            cases.append((label.replace("FE P1, geometric r = 0.1", "FE P1 × linear, cut-off [0, 0.4]"),
                          with_linear(with_cutoff(p, [0.0, 0.4]))))
    return cases


def energy_table(pum, work, cases=None):
    print("| case | unknowns | s | κ | ‖c‖/‖u_h‖ | energy error | K_I error | K_II/K_I | ring spread |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|", flush=True)
    if cases is not None:
        table_rows(pum, work, cases)
        return
    mls1, mls2 = {"kind": "mls", "order": 1}, {"kind": "mls", "order": 2}
    graded = {"kind": "generated", "size": 0.025, "refine_near": [{"point": [0, 0], "size": 0.004, "radius": 0.3}]}
    cases = [(f"FE P1, geometric r = {r:g}, 40²", mode_i(40, radius=r)) for r in (0.1, 0.2, 0.3)]
    cases += [("FE P1, cut-off [0.1, 0.4], 20²", mode_i(20, cutoff=[0.1, 0.4])),
              ("FE P1, CGAL mesh 0.025, 0.004 at the tip, geometric r = 0.1", mode_i(0, mesh=graded))]
    cases += [(f"MLS 1, geometric r = {r:g}, 20²", mode_i(20, mls1, radius=r)) for r in (0.1, 0.2)]
    cases += [(f"MLS 1, cut-off [0.05, 0.3], {n}²", mode_i(n, mls1, cutoff=[0.05, 0.3], local_dependencies=n > 20))
              for n in (10, 20, 30, 40)]
    cases += [(f"MLS 1, cut-off [0.05, 0.3], cells 2(n − 1)², {n}²",
               mode_i(n, mls1, cutoff=[0.05, 0.3], local_dependencies=True, cells=2 * (n - 1))) for n in (20, 30, 40)]
    cases += [(f"MLS 2, geometric r = 0.1, {n}²", mode_i(n, mls2)) for n in (10, 20, 30)]
    cases += [("MLS 2, geometric r = 0.2, 20²", mode_i(20, mls2, radius=0.2)),
              ("MLS 2, cut-off [0.05, 0.3], 20²", mode_i(20, mls2, cutoff=[0.05, 0.3], local_dependencies=True))]
    table_rows(pum, work, cases)


def table_rows(pum, work, cases):
    for label, problem in cases:
        r = run(pum, problem, work)
        tip = r["stress_intensity"][0]
        k_ii = tip.get("reference", {}).get("k_ii", 0.0)  # K_I = 1 in benchmarks 1 and 2: K_II − reference
        print(f"| {label} | {r['unknowns']} | {r['timings']['total']:.1f} | {r.get('condition', float('nan')):.1e} | "
              f"{r.get('coefficient_ratio', float('nan')):.1f} | {r['errors']['energy']:.2e} | {tip['k_i'] - 1:+.1e} | "
              f"{tip['k_ii'] - k_ii:+.1e} | {tip['ring_spread']:.1e} |", flush=True)


def pressurised(pum, work):
    rows = Rows()
    k = math.sqrt(math.pi) * math.sqrt(1.0 / math.cos(math.pi / 40.0))
    for tip_size in (0.02, 0.01):
        p = inclined_crack(0, 1.0, tip_size, 0.25)
        p["description"] = "pressurised centre crack"
        p["boundary"] = [{"part": "edge:2", "kind": "dirichlet", "value": 0},
                         {"part": "crack:0", "kind": "neumann", "pressure": 1}]
        r = run(pum, p, work)
        for tip in r["stress_intensity"]:
            rows.append((f"pressurised centre crack, tip {tip['end']}, mesh size 1, {tip_size:g} at the tips, geometric r = 0.25",
                         r["unknowns"], r["timings"]["total"], tip["k_i"], k, tip["k_ii"], 0.0, tip["ring_spread"]))


def stage_table(pum, work, bench):
    """Benchmarks 3 and 4, a row per tip: unknowns, seconds per stage, κ, ‖c‖/‖u_h‖, K errors, ring spread."""
    stages = ("setup", "assembly", "dependencies", "solve", "condition", "stress_intensity")
    print("| case | tip | unknowns | s: " + " / ".join(stages) + " / rest / total | κ | ‖c‖/‖u_h‖ | K_I error | K_II error | ring spread |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|", flush=True)

    def rows(label, r, k_i, k_ii):
        t = r["timings"]
        seconds = [t.get(k, 0.0) for k in stages]
        seconds += [t["total"] - sum(seconds), t["total"]]  # rest: the Nitsche β, post-processing, output
        for tip in r["stress_intensity"]:
            e2 = (tip["k_ii"] - k_ii) / k_ii if k_ii else tip["k_ii"] / k_i
            print(f"| {label} | {tip['end']} | {r['unknowns']} | " + " / ".join(f"{x:.2f}" for x in seconds) +
                  f" | {r.get('condition') or float('nan'):.1e} | {r.get('coefficient_ratio', float('nan')):.2f} | "
                  f"{(tip['k_i'] - k_i) / k_i:+.2e} | {e2:+.2e} | {tip['ring_spread']:.1e} |", flush=True)

    for ratio in (0.2, 0.3, 0.4, 0.5, 0.6):
        for size, tip_size in ((0.05, 0.01), (0.025, 0.005)):
            r = run(pum, edge_crack(ratio, size, tip_size, 0.1), work)
            rows(f"edge crack a/W = {ratio:g}, mesh {size:g}, {tip_size:g} at the tip", r,
                 math.sqrt(math.pi * ratio) * tada(ratio), 0.0)
    cases = [(f"inclined β = {beta}°, mesh 1, {tip_size:g} at the tips (radius 3)", beta,
              inclined_crack(beta, 1.0, tip_size, 0.25)) for beta in (20, 45) for tip_size in (0.02, 0.01)]
    for name in sorted(os.listdir(bench)):
        if name.startswith("edge_") and name.endswith(".json"):  # edge_<a/W>_disc.json
            with open(os.path.join(bench, name)) as f:
                p = json.load(f)
            ratio = p["cracks"][0]["points"][1][0]
            rows(name, run(pum, p, work), math.sqrt(math.pi * ratio) * tada(ratio), 0.0)
    for name in sorted(os.listdir(bench)):
        if name.startswith("inclined_") and name.endswith(".json"):
            with open(os.path.join(bench, name)) as f:
                p = json.load(f)
            cases.append((name, int(name.split("_")[1]), p))  # inclined_<β>_<variant>.json
    for label, beta, p in cases:
        b = math.radians(beta)
        rows(label, run(pum, p, work), math.sqrt(math.pi) * math.cos(b)**2, math.sqrt(math.pi) * math.sin(b) * math.cos(b))


def write_bench(directory):
    os.makedirs(directory, exist_ok=True)
    for stem, beta, size, disc_size, disc_radius, growth, tip_radius, tip_size, radii in DISC_CASES:
        with open(os.path.join(directory, f"inclined_{stem}.json"), "w") as f:
            json.dump(inclined_disc_crack(beta, size, disc_size, disc_radius, growth, tip_radius, tip_size, radii), f,
                      indent=1, ensure_ascii=False)
            f.write("\n")
    for ratio in (0.2, 0.3, 0.4, 0.5, 0.6):
        with open(os.path.join(directory, f"edge_{ratio:g}_disc.json"), "w") as f:
            json.dump(edge_disc_crack(ratio), f, indent=1, ensure_ascii=False)
            f.write("\n")
    p = with_linear(mode_i(30, cutoff=[0.0, 0.4]))
    p["description"] = "mode-I near-tip field, FE P1 × linear polynomials, cut-off [0, 0.4], 30²"
    with open(os.path.join(directory, "mode_i_p1_linear_cutoff.json"), "w") as f:
        json.dump(p, f, indent=1, ensure_ascii=False)
        f.write("\n")


def run(pum, problem, work):
    path = os.path.join(work, "case.json")
    with open(path, "w") as f:
        json.dump(problem, f)
    out = os.path.join(work, "out")
    p = subprocess.run([pum, "run", path, "--out", out], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"{problem['description']}: exit {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "result.json")) as f:
        return json.load(f)


class Rows(list):
    """Prints each row as it is added (a long run shows its progress, and a failure keeps the rows)."""

    def __init__(self):
        super().__init__()
        print("| case | unknowns | s | K_I | reference | error | K_II | reference | error | ring spread |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|", flush=True)

    def append(self, row):
        super().append(row)
        case, dofs, seconds, ki, ki_ref, kii, kii_ref, spread = row
        e1 = (ki - ki_ref) / ki_ref
        e2 = (kii - kii_ref) / kii_ref if kii_ref else kii / ki_ref
        print(f"| {case} | {dofs} | {seconds:.2f} | {ki:.5f} | {ki_ref:.5f} | {e1:+.2e} | {kii:.5f} | {kii_ref:.5f} | "
              f"{e2:+.2e} | {spread:.1e} |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("pum", nargs="?")
    ap.add_argument("--energy", action="store_true", help="benchmark 1's energy table only")
    ap.add_argument("--pressure", action="store_true", help="the pressurised centre crack only")
    ap.add_argument("--p-enrichment", action="store_true", help="benchmark 1's energy table for FE P1 × linear polynomials")
    ap.add_argument("--stages", action="store_true", help="benchmarks 3 and 4 with seconds per stage, κ, ‖c‖/‖u_h‖")
    source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--bench", default=os.path.join(source, "bench", "fracture"), help="with --stages: the disc meshes' problem files")
    ap.add_argument("--write-bench", metavar="DIR", help="write the benchmark-4 disc-mesh problem files into DIR")
    a = ap.parse_args()
    if a.write_bench:
        write_bench(a.write_bench)
        return 0
    if not a.pum:
        ap.error("PUM (the pum driver) is required")
    pum = os.path.abspath(a.pum)
    if a.energy or a.pressure or a.stages or a.p_enrichment:
        with tempfile.TemporaryDirectory() as work:
            if a.stages:
                stage_table(pum, work, a.bench)
            elif a.p_enrichment:
                energy_table(pum, work, p_enrichment_cases())
            else:
                energy_table(pum, work) if a.energy else pressurised(pum, work)
        return 0
    rows = Rows()
    with tempfile.TemporaryDirectory() as work:
        for study in ("elastic_mode_i_study.json", "elastic_mixed_mode_study.json"):
            cases = list(study_cases(os.path.join(source, "problems", study), (20, 40, 80)))
            cases += [(label.replace("geometric tip r = 0.1", "cut-off [0.05, 0.3]").replace("geometric r = 0.1", "cut-off [0.05, 0.3]"),
                       with_cutoff(p, [0.05, 0.3]))
                      for label, p in cases if label.startswith("FE P1, geometric") or label.startswith("K_I = K_II = 1, turned 30°, tip inside a cell, FE P1")]
            for label, problem in cases:
                r = run(pum, problem, work)
                if not r.get("stress_intensity"):
                    continue
                tip = r["stress_intensity"][0]
                ref = tip.get("reference", {})
                rows.append((f"{label} (energy error {r['errors']['energy']:.2e})", r["unknowns"], r["timings"]["total"],
                             tip["k_i"], ref.get("k_i", float("nan")), tip["k_ii"], ref.get("k_ii", 0.0),
                             tip["ring_spread"]))
        for ratio in (0.2, 0.3, 0.4, 0.5, 0.6):
            for size, tip_size in ((0.05, 0.01), (0.025, 0.005)):
                r = run(pum, edge_crack(ratio, size, tip_size, 0.1), work)
                tip = r["stress_intensity"][0]
                ref = math.sqrt(math.pi * ratio) * tada(ratio)
                rows.append((f"edge crack a/W = {ratio:g}, FE P1 mesh {size:g}, {tip_size:g} at the tip, geometric r = 0.1",
                             r["unknowns"],
                             r["timings"]["total"], tip["k_i"], ref, tip["k_ii"], 0.0, tip["ring_spread"]))
        for beta in (20, 45):
            for size, tip_size in ((1.0, 0.02), (1.0, 0.01)):
                r = run(pum, inclined_crack(beta, size, tip_size, 0.25), work)
                b = math.radians(beta)
                k0 = math.sqrt(math.pi)
                for tip in r["stress_intensity"]:
                    rows.append((f"inclined crack β = {beta}°, tip {tip['end']}, mesh size {size:g}, "
                                 f"{tip_size:g} at the tips, geometric r = 0.25", r["unknowns"], r["timings"]["total"],
                                 tip["k_i"], k0 * math.cos(b)**2, tip["k_ii"], k0 * math.sin(b) * math.cos(b),
                                 tip["ring_spread"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
