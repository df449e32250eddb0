#!/usr/bin/python3
"""Cost and accuracy of the crack-tip rules (docs/results-growth.md, "Where the points of a cracked
problem are"): runs `pum run` (one thread) on the mode-I, mixed-mode and antiplane crack problems
and the first configuration of the growth plate (band 0.005, 8961 DOFs) with the almost-polar
rule's counts (integration.crack_tip_points, tip and near-tip cells) and
integration.crack_near_tip_distance varied, and prints one table row per case and rule: quadrature
points (all, tip cells, near-tip cells, other cut cells), pu_eval and assembly seconds (the smaller
of REPEAT runs), the relative energy error and K_I, K_II.

Usage: /usr/bin/python3 scripts/tip_rule_study.py build/drivers/pum [WORK_DIR] [--repeat N]
About 5 minutes on 2 cores (REPEAT 2).
"""
import copy
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(name):
    with open(os.path.join(ROOT, "problems", name)) as f:
        return json.loads(re.sub(r"^\s*//.*$", "", f.read(), flags=re.M))


def merge(a, b):
    for k, v in b.items():
        if isinstance(v, dict) and isinstance(a.get(k), dict):
            merge(a[k], v)
        else:
            a[k] = v
    return a


def series(study, label, n=40):
    """The study's series `label` on n × n nodes (its finest level) as one problem."""
    s = load(study)
    p = copy.deepcopy(s["base"])
    for x in s["series"]:
        if x["label"] == label:
            merge(p, copy.deepcopy(x.get("set", {})))
    p["nodes"] = merge(p.get("nodes", {}), {"n": [n, n]})
    return p


def growth_plate():
    """Benchmark 1's plate with the band graded to 0.005 (the cost-per-step runs), initial crack."""
    p = load("growth_edge_crack.json")
    for r in p["pu"]["mesh"]["refine_near"]:
        r["size"] = 0.005
    del p["growth"]
    return p


CASES = {
    "mode I, FE P1 geometric": lambda: load("elastic_mode_i.json"),
    "mode I, FE P1 topological": lambda: series("elastic_mode_i_study.json", "FE P1, topological tip"),
    "mode I, MLS 1 geometric": lambda: series("elastic_mode_i_study.json", "MLS 1, geometric tip r = 0.1"),
    "mixed, FE P1": lambda: series("elastic_mixed_mode_study.json", "K_I = K_II = 1, FE P1, geometric r = 0.1"),
    "mixed turned 30°, FE P1": lambda: series(
        "elastic_mixed_mode_study.json", "K_I = K_II = 1, turned 30°, tip inside a cell, FE P1, geometric r = 0.1"),
    "mixed turned 30°, MLS 1": lambda: series("elastic_mixed_mode_study.json",
                                              "K_I = K_II = 1, turned 30°, MLS 1, geometric r = 0.1"),
    "antiplane edge": lambda: load("crack_antiplane_edge.json"),
    "growth plate, band 0.005": growth_plate,
}

# Degree 6 in every case: the default counts are radial 8 × angular 10.
RULES = {
    "default (8 × 10, distance 1)": {},
    "8 × 6": {"crack_tip_points": [8, 6]},
    "8 × 4": {"crack_tip_points": [8, 4]},
    "6 × 6": {"crack_tip_points": [6, 6]},
    "distance 0.5": {"crack_near_tip_distance": 0.5},
    "distance 0": {"crack_near_tip_distance": 0},
    "12 × 16": {"crack_tip_points": [12, 16]},
    "20 × 30, distance 3": {"crack_tip_points": [20, 30], "crack_near_tip_distance": 3},
    "degree 2 (no tip rule needs)": {"degree": 2},
}


def run(pum, work, case, tag, integration, repeat):
    p = CASES[case]()
    p.setdefault("integration", {}).update(integration)
    p.setdefault("output", {})["vtu"] = False
    name = re.sub(r"[^A-Za-z0-9]+", "_", case + "_" + tag)
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    with open(d + ".json", "w") as f:
        json.dump(p, f)
    best = None
    for _ in range(repeat):
        subprocess.run([pum, "run", d + ".json", "--out", d, "--threads", "1"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        r = json.load(open(os.path.join(d, "result.json")))
        t = r["timings"]
        best = (t["pu_eval"], t["assembly"]) if best is None else (min(best[0], t["pu_eval"]), min(best[1], t["assembly"]))
    c = r["crack_quadrature"]
    k = (r.get("stress_intensity") or [{}])[0]
    return {"points": r["quadrature_points"], "tip": c["tip_points"], "near": c["near_tip_points"], "cut": c["cut_points"],
            "pu_eval": best[0], "assembly": best[1], "energy": (r["errors"] or {}).get("energy"),
            "k_i": k.get("k_i", k.get("k_iii")), "k_ii": k.get("k_ii"), "dofs": r["dofs"]}


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 2
    if "--repeat" in sys.argv:
        args.remove(str(repeat))
    pum = args[0] if args else os.path.join(ROOT, "build", "drivers", "pum")
    work = args[1] if len(args) > 1 else "/tmp/tip_rule_study"
    print("| case | rule | points | tip | near-tip | other cut | pu_eval s | assembly s | energy error | K_I (K_III) | K_II |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for case in CASES:
        for tag, integration in RULES.items():
            x = run(pum, work, case, tag, integration, repeat)
            e = f"{x['energy']:.6e}" if x["energy"] is not None else "–"
            kii = "–" if x["k_ii"] is None else f"{x['k_ii']:.7f}" if abs(x["k_ii"]) > 0.01 else f"{x['k_ii']:.3e}"
            print(f"| {case} | {tag} | {x['points']} | {x['tip']} | {x['near']} | {x['cut']} | {x['pu_eval']:.3f} | "
                  f"{x['assembly']:.3f} | {e} | {x['k_i']:.7f} | {kii} |", flush=True)


if __name__ == "__main__":
    main()
