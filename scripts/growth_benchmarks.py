#!/usr/bin/python3
"""Crack-growth benchmarks of issue 14 (docs/results-growth.md): runs `pum grow` on variants of
problems/growth_edge_crack.json and problems/growth_inclined.json and prints the tables.

  1. mode-I edge crack: |θ| every step (< 0.1°), K_I against Tada at every a.
  2. inclined centre crack β = 20, 30, 45, 60°: the first kink against θ_c from the analytic K.
  3. Paris fatigue of the edge crack, a/W 0.2 → 0.5: N(a) against the Gauss–Legendre integral of
     da/dN = C(F(a/W)σ√(πa))^m (Tada's F), for Δa = 0.02 and 0.01.
  4. path convergence: the inclined crack β = 45° grown by 0.8 with Δa = 0.4, 0.2, 0.1, 0.05: the
     distance between the paths of Δa and Δa/2 (vertex to path, Hausdorff, at the same arc length,
     Hausdorff to the finest path) and the second kink against √Δa; 4h: Δa and the tip size
     halved together (0.4/0.04, 0.2/0.02, 0.1/0.01, 0.05/0.005); 4s: the same with the
     local-symmetry criterion (K_II = 0 by two inner solves per step), down to Δa = 0.025
     (about 25 minutes, 18 of them for Δa = 0.025).
  5. cost per step: setup (build) of the first configuration against the rebuilds, with and without
     the reuse of the PU and the uncut rules (growth.reuse).
  6. benchmark 4, a crack drawn towards a hole (problems/growth_hole.json), extension 0.48:
     Δa = 0.08 and 0.04 at h = 0.01 (the band's size), 0.04 and 0.02 at h = 0.005, and h and h/2
     at Δa = 0.04; the distances between the paths.
  7. benchmark 4a, the double cantilever beam with a kinked initial crack (problems/growth_dcb.json,
     Belytschko & Black 1999), extension 1.8: Δa = 0.3, 0.15, 0.075, 0.0375 at h = 0.0125, h = 0.025
     and 0.0125 at Δa = 0.15, and Δa = 0.21 (MOOSE's test increment) against MOOSE's tip; the
     distances between the paths and the height y of each path at x = 4.8, 5.0, 5.2; 7s: Δa = 0.3,
     0.15, 0.075 with the local-symmetry criterion at h = 0.025, 2 and 4 inner solves per step.
  8. path convergence by step rule (growth.step_rule explicit against predictor_corrector; --only=8
     runs all three): 8h the hole (Δa = 0.08, 0.04, 0.02 at h = 0.005, about 8 minutes), 8d the
     DCB (Δa = 0.3, 0.15, 0.075 at h = 0.0125, about 35 minutes), 8i the inclined crack β = 45°
     (Δa = 0.4, 0.2, 0.1 on the mesh of benchmark 2, about 5 minutes): Hausdorff distances to
     Δa/2, ratios, solves per step.

Usage: /usr/bin/python3 scripts/growth_benchmarks.py build/drivers/pum [WORK_DIR] [--only 1,2,...]
About 15 minutes on 2 cores. Copies path.png/k_history.png of the main runs to docs/results/growth/.
"""
import copy
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = os.path.join(ROOT, "docs", "results", "growth")


def load(name):
    with open(os.path.join(ROOT, "problems", name)) as f:
        text = re.sub(r"^\s*//.*$", "", f.read(), flags=re.M)
    return json.loads(text)


def tada(r):
    return 1.12 - 0.231 * r + 10.55 * r**2 - 21.72 * r**3 + 30.39 * r**4


def grow(pum, problem, work, name):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    f = os.path.join(work, name + ".json")
    with open(f, "w") as out:
        json.dump(problem, out, indent=1)
    r = subprocess.run([pum, "grow", f, "--out", d], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"pum grow {f} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    with open(os.path.join(d, "path.csv")) as fh:
        rows = [{k: (v if k == "end" else float(v)) for k, v in row.items()} for row in csv.DictReader(fh)]
    with open(os.path.join(d, "costs.csv")) as fh:
        costs = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(fh)]
    return d, rows, costs


def keep_plots(d, prefix):
    os.makedirs(DOCS, exist_ok=True)
    for png in ("path.png", "k_history.png"):
        if os.path.exists(os.path.join(d, png)):
            shutil.copy(os.path.join(d, png), os.path.join(DOCS, f"{prefix}_{png}"))


def inclined(beta_deg, da, steps, tip_size=0.02):
    p = load("growth_inclined.json")
    b = math.radians(beta_deg)
    c, s = math.cos(b), math.sin(b)
    p["description"] = f"inclined centre crack beta = {beta_deg:g} deg, da = {da:g}"
    p["cracks"][0]["points"] = [[-c, -s], [c, s]]
    # Fine along the expected path of each tip: the first kink θ_c from the analytic K, then
    # normal to the load (horizontal), points every 0.1 up to an extension of 1.
    ki, kii = math.cos(b) ** 2, math.sin(b) * math.cos(b)
    kink = b + math.radians(theta_c(ki, kii))
    # (Off the path by 0.013 but at the initial tip: mesh vertices, which a later tip should not hit.)
    band, x, y = [], c, s
    for k in range(11):
        o = 0.0 if k == 0 else 0.013
        band += [{"point": [x, y + o], "size": tip_size, "radius": 2.0},
                 {"point": [-x, -y - o], "size": tip_size, "radius": 2.0}]
        step = (math.cos(kink), math.sin(kink)) if k < 2 else (1.0, 0.0)
        x, y = x + 0.1 * step[0], y + 0.1 * step[1]
    p["pu"]["mesh"]["refine_near"] = band
    p["growth"]["da"] = da
    p["growth"]["steps"] = steps
    return p


def extended(path, length=0.1):
    """The polyline `path` (an array of points) continued straight by `length` past its end."""
    t = path[-1] - path[-2]
    return np.vstack([path, path[-1] + length * t / np.linalg.norm(t)])


def band_problem(p, tips, paths, tip_size, radius=2.0):
    """p with its refine_near replaced by a point at each initial tip and a polyline band along
    each of `paths` (the expected path of each tip, e.g. a coarser run's), all of size tip_size."""
    p["pu"]["mesh"]["refine_near"] = (
        [{"point": list(t), "size": tip_size, "radius": radius} for t in tips] +
        [{"polyline": extended(q).tolist(), "size": tip_size, "radius": radius} for q in paths])
    return p


def size_bound(p, x):
    """The mesh's size bound at x (local_mesh_size in lib/geometry/mesh_generation.cpp)."""
    m = p["pu"]["mesh"]
    h = m["size"]
    for r in m["refine_near"]:
        line = np.array(r["polyline"] if "polyline" in r else [r["point"], r["point"]], dtype=float)
        d = min(np.linalg.norm(x - (a + np.clip(np.dot(x - a, b - a) / max(np.dot(b - a, b - a), 1e-300), 0, 1) * (b - a)))
                for a, b in zip(line[:-1], line[1:]))
        h = min(h, r["size"] + (m["size"] - r["size"]) * d / r["radius"])
    return h


def theta_c(ki, kii):
    return math.degrees(2 * math.atan((ki - math.sqrt(ki * ki + 8 * kii * kii)) / (4 * kii)))


def path_of(rows, end="end"):
    pts = [(r["x"], r["y"]) for r in rows if r["end"] == end]
    return np.array(pts)


def at_arc(path, s):
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    arc = np.concatenate([[0], np.cumsum(seg)])
    s = min(s, arc[-1])
    k = min(np.searchsorted(arc, s, side="right") - 1, len(seg) - 1)
    t = (s - arc[k]) / seg[k] if seg[k] > 0 else 0.0
    return path[k] + t * (path[k + 1] - path[k])


def path_distance(coarse, fine):
    """Largest distance from a vertex of the coarse path to the fine path (closest point)."""
    def to_path(p):
        best = math.inf
        for a, b in zip(fine[:-1], fine[1:]):
            ab = np.dot(b - a, b - a)  # 0 for a repeated vertex (a restart's initial tip)
            t = np.clip(np.dot(p - a, b - a) / ab, 0.0, 1.0) if ab > 0 else 0.0
            best = min(best, np.linalg.norm(p - (a + t * (b - a))))
        return best
    return max(to_path(p) for p in coarse)


def hausdorff(a, b):
    """Hausdorff distance between two polylines (vertex-to-polyline both ways: for polylines the
    largest distance is attained at a vertex of one of them)."""
    return max(path_distance(a, b), path_distance(b, a))


def arc_distance(a, b, samples=400):
    """Largest distance between the points of the two paths at the same arc length from the tip
    (over the shorter path's length): compares the paths as curves, not where their kinks fall."""
    def length(p):
        return float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))
    return max(np.linalg.norm(at_arc(a, s) - at_arc(b, s))
               for s in np.linspace(0.0, min(length(a), length(b)), samples))


def plot_paths(paths, holes, file, title):
    """The paths of several runs over each other (labels: their keys), with the holes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for h in holes:
        ring = np.array(h + [h[0]])
        ax.fill(ring[:, 0], ring[:, 1], color="0.85", edgecolor="k", lw=0.8)
    for label, p in paths.items():
        ax.plot(p[:, 0], p[:, 1], ".-", lw=1, ms=3, label=label)
    ax.set_aspect("equal")
    finish_plot(fig, ax, "x", "y", title, file)


def finish_plot(fig, ax, xlabel, ylabel, title, file):
    """Labels, title and legend, then the PNG."""
    import matplotlib.pyplot as plt
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)


def plot_arc_distances(paths, das, file, title):
    """|p_Δa(s) − p_Δa/2(s)| against the arc length s from the initial tip, one curve per Δa."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6))
    s = np.linspace(0.0, 0.8, 321)
    for da in das:
        ax.semilogy(s, [max(np.linalg.norm(at_arc(paths[da], t) - at_arc(paths[da / 2], t)), 1e-7) for t in s],
                    label=f"Δa = {da:g} against {da / 2:g}")
    finish_plot(fig, ax, "arc length s from the initial tip", "distance between the paths", title, file)


def variant(name, da, steps, h=None, **growth):
    """problems/NAME with growth.da, steps (and more growth keys), every refine_near size set to h."""
    p = load(name)
    p["growth"].update({"da": da, "steps": steps, **growth})
    if h is not None:
        for r in p["pu"]["mesh"]["refine_near"]:
            r["size"] = h
    return p


def pair_table(paths, pairs):
    """Rows of the distances between the paths of each pair of (Δa, h) runs."""
    print("\n| paths | vertex → other path | Hausdorff | same arc length | end tips |\n|---|---:|---:|---:|---:|")
    for (a, b) in pairs:
        pa, pb = paths[a], paths[b]
        print(f"| Δa, h = {a[0]:g}, {a[1]:g} against {b[0]:g}, {b[1]:g} | {path_distance(pa, pb):.3e} | "
              f"{hausdorff(pa, pb):.3e} | {arc_distance(pa, pb):.3e} | {np.linalg.norm(pa[-1] - pb[-1]):.3e} |")


def convergence_table(paths, das):
    """Rows Δa | vertex distance | Hausdorff | same arc length | Hausdorff to the finest path."""
    finest = paths[das[-1] / 2]
    print("| Δa | vertex → path of Δa/2 | Hausdorff to Δa/2 | same arc length, Δa/2 | Hausdorff to the finest |")
    print("|---:|---:|---:|---:|---:|")
    for da in das:
        a, b = paths[da], paths[da / 2]
        print(f"| {da:g} | {path_distance(a, b):.3e} | {hausdorff(a, b):.3e} | {arc_distance(a, b):.3e} | "
              f"{hausdorff(a, finest):.3e} |")


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--only")]
    only = None
    for a in sys.argv[1:]:
        if a.startswith("--only"):
            only = set(a.split("=", 1)[1].split(","))
    pum = args[0]
    work = args[1] if len(args) > 1 else "/tmp/growth_benchmarks"
    want = lambda k: only is None or k in only  # noqa: E731

    if want("1"):
        d, rows, _ = grow(pum, load("growth_edge_crack.json"), work, "mode_i")
        keep_plots(d, "mode_i")
        print("\n## 1. mode-I edge crack (problems/growth_edge_crack.json)\n")
        print("| step | a | K_I | Tada | error | K_II | θ (°) | DOFs | s |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for r in rows:
            ref = tada(r["a"]) * math.sqrt(math.pi * r["a"])
            print(f"| {int(r['step'])} | {r['a']:.4f} | {r['K_I']:.5f} | {ref:.5f} | {r['K_I'] / ref - 1:+.2e} | "
                  f"{r['K_II']:+.2e} | {r['theta_deg']:+.4f} | {int(r['dofs'])} | {r['seconds']:.2f} |")
        print(f"\nmax |θ| = {max(abs(r['theta_deg']) for r in rows):.4f}°, max |y| = {max(abs(r['y']) for r in rows):.2e}")

    if want("2"):
        print("\n## 2. inclined centre crack: the first kink\n")
        print("| β | tip | K_I | K_I exact | K_II | K_II exact | θ (°) | θ_c exact (°) | difference (°) | DOFs |")
        print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for beta in (20, 30, 45, 60):
            b = math.radians(beta)
            ki, kii = math.sqrt(math.pi) * math.cos(b) ** 2, math.sqrt(math.pi) * math.sin(b) * math.cos(b)
            d, rows, _ = grow(pum, inclined(beta, 0.2, 0), work, f"inclined_{beta}_first")
            for r in rows:
                print(f"| {beta} | {r['end']} | {r['K_I']:.5f} | {ki:.5f} | {r['K_II']:.5f} | {kii:.5f} | "
                      f"{r['theta_deg']:.3f} | {theta_c(ki, kii):.3f} | {r['theta_deg'] - theta_c(ki, kii):+.3f} | {int(r['dofs'])} |")
        d, rows, _ = grow(pum, inclined(30, 0.2, 5), work, "inclined_30")
        keep_plots(d, "inclined_30")
        print("\nβ = 30°, Δa = 0.2, 5 steps, the end tip: θ per step " +
              ", ".join(f"{r['theta_deg']:.2f}°" for r in rows if r["end"] == "end"))
        p = inclined(30, 0.2, 5)
        p["growth"]["criterion"] = "max_energy_release_rate"
        d, rows_g, _ = grow(pum, p, work, "inclined_30_g")
        keep_plots(d, "inclined_30_energy")
        a, b = path_of(rows), path_of(rows_g)
        print("β = 30°, max energy release rate: θ per step " +
              ", ".join(f"{r['theta_deg']:.2f}°" for r in rows_g if r["end"] == "end") +
              f"; distance between the two criteria's end-tip paths {path_distance(a, b):.4f}")

    if want("3"):
        print("\n## 3. Paris fatigue of the edge crack, a/W 0.2 → 0.5 (C = 1, m = 3, σ = 1)\n")
        x, w = np.polynomial.legendre.leggauss(64)

        def reference(a0, a1, m=3.0):
            # ∫ da / (F(a)√(πa))^m on [a0, a1], 64-point Gauss–Legendre (the integrand is smooth).
            t = 0.5 * (a1 - a0) * x + 0.5 * (a1 + a0)
            return 0.5 * (a1 - a0) * np.sum(w / (tada(t) * np.sqrt(np.pi * t)) ** m)

        # The rule converged: 64 against 128 points.
        x2, w2 = np.polynomial.legendre.leggauss(128)
        t2 = 0.15 * x2 + 0.35
        check = 0.15 * np.sum(w2 / (tada(t2) * np.sqrt(np.pi * t2)) ** 3)
        print(f"reference N(0.5) = {reference(0.2, 0.5):.10f} (128 points: {check:.10f})\n")
        print("| Δa | steps | N(0.5) | reference | error | max error of N(a) over the steps | K_I error at a = 0.2, 0.35, 0.5 |")
        print("|---:|---:|---:|---:|---:|---:|---|")
        for da in (0.02, 0.01):
            p = load("growth_edge_crack.json")
            p["description"] = f"edge crack, Paris m = 3, da = {da:g}"
            p["growth"].update({"da": da, "steps": 1000, "max_length": 0.5, "paris": {"C": 1.0, "m": 3.0}})
            p["growth"]["reference_path"] = [[0.2, 0], [0.5, 0]]
            d, rows, _ = grow(pum, p, work, f"paris_{da:g}")
            if da == 0.01:
                keep_plots(d, "paris")
            errs = [abs(r["cycles"] / reference(0.2, r["a"]) - 1) for r in rows if r["a"] > 0.2 + 1e-9]
            kerr = {}
            for a in (0.2, 0.35, 0.5):
                r = min(rows, key=lambda r: abs(r["a"] - a))
                kerr[a] = r["K_I"] / (tada(r["a"]) * math.sqrt(math.pi * r["a"])) - 1
            n, ref = rows[-1]["cycles"], reference(0.2, rows[-1]["a"])
            print(f"| {da:g} | {int(rows[-1]['step'])} | {n:.6f} | {ref:.6f} | {n / ref - 1:+.2e} | {max(errs):.2e} | "
                  + ", ".join(f"{kerr.get(a, float('nan')):+.1e}" for a in (0.2, 0.35, 0.5)) + " |")

    if want("4"):
        print("\n## 4. path convergence in Δa (inclined crack β = 45°, extension 0.8 per tip)\n")
        paths, rows_of = {}, {}
        for da in (0.4, 0.2, 0.1, 0.05):
            d, rows, _ = grow(pum, inclined(45, da, int(round(0.8 / da))), work, f"conv_{da:g}")
            paths[da] = path_of(rows)
            rows_of[da] = rows
            if da == 0.05:
                keep_plots(d, "inclined_45_fine")
        convergence_table(paths, (0.4, 0.2, 0.1))
        # The second kink against √Δa (the Amestoy–Leblond expansion K*(s) = F·K + √s·G·T + O(s)).
        second = {da: [r["theta_deg"] for r in rows_of[da] if r["end"] == "end"][1] for da in rows_of}
        x = np.sqrt(sorted(second)), [second[d] for d in sorted(second)]
        b, a = np.polyfit(x[0], x[1], 1)
        print("\nsecond kink θ_2 per Δa: " + ", ".join(f"{d:g}: {second[d]:.2f}°" for d in sorted(second)) +
              f"; fit θ_2 = {a:.2f}° + {b:.2f}°·√Δa")

    if want("4h"):
        print("\n## 4h. path convergence in Δa and h together (β = 45°, extension 0.8, tip size = Δa/10)\n")
        paths = {}
        for da in (0.4, 0.2, 0.1, 0.05):
            d, rows, _ = grow(pum, inclined(45, da, int(round(0.8 / da)), tip_size=da / 10), work, f"conv_h_{da:g}")
            paths[da] = path_of(rows)
            print(f"Δa = {da:g}: DOFs {int(rows[0]['dofs'])}, θ per step " +
                  ", ".join(f"{r['theta_deg']:.2f}°" for r in rows if r["end"] == "end"))
        print()
        convergence_table(paths, (0.4, 0.2, 0.1))

    if want("4s"):
        print("\n## 4s. path convergence with the local-symmetry criterion (β = 45°, extension 0.8, tip size Δa/10)\n")
        paths = {}
        for da in (0.4, 0.2, 0.1, 0.05, 0.025):
            p = inclined(45, da, int(round(0.8 / da)), tip_size=da / 10)
            p["growth"]["criterion"] = "local_symmetry"
            d, rows, _ = grow(pum, p, work, f"conv_ls_{da:g}")
            paths[da] = path_of(rows)
            end = [r for r in rows if r["end"] == "end"]
            print(f"Δa = {da:g}: DOFs {int(end[0]['dofs'])}, θ (K_II at the tip) per step " +
                  ", ".join(f"{r['theta_deg']:.2f}° ({r['K_II']:+.4f})" for r in end))
        print()
        convergence_table(paths, (0.4, 0.2, 0.1, 0.05))

    if want("4b"):
        # The path-following band (2026-12-22): refine_near polylines along the paths of the run
        # before (Δa·2; for the first, a Δa = 0.1 run on the point mesh), so that the size at the
        # path is Δa/10 up to 0.5·(the distance between the two runs' paths).
        das = (0.4, 0.2, 0.1, 0.05, 0.025) if want("4b_fine") else (0.4, 0.2, 0.1, 0.05)
        for criterion in ("local_symmetry", "max_hoop_stress"):
            print(f"\n## 4b. path convergence on a band along the path ({criterion}, β = 45°, extension 0.8, size Δa/10)\n")
            p = inclined(45, 0.1, 8)
            p["growth"]["criterion"] = criterion
            _, rows, _ = grow(pum, p, work, f"band_ref_{criterion}")
            tips = [p["cracks"][0]["points"][0], p["cracks"][0]["points"][-1]]
            expected = [path_of(rows, "start"), path_of(rows, "end")]
            paths = {}
            print("| Δa | size | DOFs | size bound at the tips (steps ≥ 1) | first kink | later kinks | K_II at the tips | s (sum) |")
            print("|---:|---:|---:|---|---:|---|---|---:|")
            for da in das:
                q = inclined(45, da, int(round(0.8 / da)))
                q["growth"]["criterion"] = criterion
                band_problem(q, tips, expected, da / 10)
                d, rows, _ = grow(pum, q, work, f"band_{criterion}_{da:g}")
                paths[da] = path_of(rows)
                expected = [path_of(rows, "start"), path_of(rows, "end")]
                end = [r for r in rows if r["end"] == "end"]
                sizes = [size_bound(q, np.array([r["x"], r["y"]])) for r in end[1:]]
                kii = [abs(r["K_II"]) for r in end[1:]]
                print(f"| {da:g} | {da / 10:g} | {int(end[0]['dofs'])}–{int(end[-1]['dofs'])} | {min(sizes):.4f}–{max(sizes):.4f} | "
                      f"{end[0]['theta_deg']:.2f}° | " + ", ".join(f"{r['theta_deg']:.2f}°" for r in end[1:-1]) +
                      f" | ≤ {max(kii):.4f} | {sum(r['seconds'] for r in end):.0f} |", flush=True)
            print()
            convergence_table(paths, das[:-1])
            plot_arc_distances(paths, das[:-1], os.path.join(DOCS, f"inclined_45_band_{criterion}.png"),
                               f"β = 45°, {criterion}, band of Δa/10 along the path")
            print("\n| Δa | Hausdorff to Δa/2 | ratio | at s = 0.2 | at s = 0.4 | at s = 0.6 | at s = 0.8 |\n|---:|---:|---:|---:|---:|---:|---:|")
            last = None
            for da in das[:-1]:
                a, b = paths[da], paths[da / 2]
                h = hausdorff(a, b)
                at = [np.linalg.norm(at_arc(a, s) - at_arc(b, s)) for s in (0.2, 0.4, 0.6, 0.8)]
                print(f"| {da:g} | {h:.3e} | {'' if last is None else f'{last / h:.2f}'} | " + " | ".join(f"{v:.2e}" for v in at) + " |")
                last = h

    if want("6"):
        print("\n## 6. a crack drawn towards a hole (problems/growth_hole.json): Δa and Δa/2, h and h/2\n")
        paths = {}
        for da, h in ((0.08, 0.01), (0.04, 0.01), (0.04, 0.005), (0.02, 0.005)):
            d, rows, _ = grow(pum, variant("growth_hole.json", da, int(round(0.48 / da)), h), work, f"hole_{da:g}_{h:g}")
            paths[da, h] = path_of(rows)
            if (da, h) == (0.04, 0.005):
                keep_plots(d, "hole")
            end = [r for r in rows if r["end"] == "end"]
            print(f"Δa = {da:g}, h = {h:g}: {len(end) - 1} steps, DOFs {int(end[0]['dofs'])}..{int(end[-1]['dofs'])}, "
                  f"{sum(r['seconds'] for r in end):.0f} s, tip ({end[-1]['x']:.4f}, {end[-1]['y']:.4f}), θ per step " +
                  ", ".join(f"{r['theta_deg']:.2f}°" for r in end))
        plot_paths({f"Δa = {da:g}, h = {h:g}": paths[da, h] for da, h in paths}, load("growth_hole.json")["domain"]["holes"],
                   os.path.join(DOCS, "hole_paths.png"), "crack drawn towards a hole: paths for Δa and h")
        pair_table(paths, (((0.08, 0.01), (0.04, 0.01)), ((0.04, 0.005), (0.02, 0.005)), ((0.04, 0.01), (0.04, 0.005))))

    if want("7"):
        print("\n## 7. the double cantilever beam (problems/growth_dcb.json): Δa, Δa/2, Δa/4 and h, h/2\n")
        paths = {}
        for da, h in ((0.3, 0.0125), (0.15, 0.0125), (0.075, 0.0125), (0.0375, 0.0125), (0.15, 0.025), (0.21, 0.025)):
            p = variant("growth_dcb.json", da, int(round(1.8 / da)) if da != 0.21 else 8, h)
            d, rows, _ = grow(pum, p, work, f"dcb_{da:g}_{h:g}")
            paths[da, h] = path_of(rows)
            if (da, h) == (0.15, 0.0125):
                keep_plots(d, "dcb")
            end = [r for r in rows if r["end"] == "end"]
            y_at = [float(np.interp(x, paths[da, h][:, 0], paths[da, h][:, 1])) for x in (4.8, 5.0, 5.2)]
            print(f"Δa = {da:g}, h = {h:g}: {len(end) - 1} steps, DOFs {int(end[0]['dofs'])}..{int(end[-1]['dofs'])}, "
                  f"{sum(r['seconds'] for r in end):.0f} s, tip ({end[-1]['x']:.4f}, {end[-1]['y']:.4f}), "
                  f"y at x = 4.8, 5.0, 5.2: " + ", ".join(f"{y:.4f}" for y in y_at) + "; θ per step " +
                  ", ".join(f"{r['theta_deg']:.2f}°" for r in end))
        plot_paths({f"Δa = {da:g}, h = {h:g}": paths[da, h] for da, h in paths}, [],
                   os.path.join(DOCS, "dcb_paths.png"), "double cantilever beam: paths for Δa and h")
        pair_table(paths, (((0.3, 0.0125), (0.15, 0.0125)), ((0.15, 0.0125), (0.075, 0.0125)),
                           ((0.075, 0.0125), (0.0375, 0.0125)), ((0.15, 0.025), (0.15, 0.0125))))
        moose = np.array([5.4639837042566, 0.89857509928879])  # gold/double_cantilever_crack_2d_out_II_KI_1_0009.csv
        print(f"\nΔa = 0.21, 8 steps: tip {paths[0.21, 0.025][-1]}, MOOSE's 2D test (30 × 11 Q4, Δa = 0.21) {moose}, "
              f"distance {np.linalg.norm(paths[0.21, 0.025][-1] - moose):.3f}")

    if want("7b"):
        # The DCB on a band along each run's own path (2026-12-22): a first run on the grid of the
        # problem file (h = 0.025) gives the path, the second runs on a band of size h along it.
        h = 0.0125
        for criterion, extra in (("local_symmetry", {"symmetry_iterations": 4}), ("max_hoop_stress", {})):
            print(f"\n## 7b. the double cantilever beam on a band of {h:g} along the path ({criterion})\n")
            print("| Δa | DOFs | size bound at the tips | first kinks | y at x = 4.8, 5.0, 5.2 | end tip | grid run's end tip | s (sum) |")
            print("|---:|---:|---|---|---|---|---|---:|")
            paths = {}
            for da in (0.3, 0.15, 0.075):
                steps = int(round(1.8 / da))
                _, rows, _ = grow(pum, variant("growth_dcb.json", da, steps, criterion=criterion, **extra), work,
                                  f"dcb_grid_{criterion}_{da:g}")
                grid_end = path_of(rows)[-1]
                p = variant("growth_dcb.json", da, steps, criterion=criterion, **extra)
                band_problem(p, [p["cracks"][0]["points"][-1]], [path_of(rows)], h, radius=3.0)
                d, rows, _ = grow(pum, p, work, f"dcb_band_{criterion}_{da:g}")
                paths[da] = path_of(rows)
                end = [r for r in rows if r["end"] == "end"]
                sizes = [size_bound(p, np.array([r["x"], r["y"]])) for r in end[1:]]
                y_at = [float(np.interp(x, paths[da][:, 0], paths[da][:, 1])) for x in (4.8, 5.0, 5.2)]
                print(f"| {da:g} | {int(end[0]['dofs'])}–{int(end[-1]['dofs'])} | {min(sizes):.4f}–{max(sizes):.4f} | " +
                      ", ".join(f"{r['theta_deg']:.2f}°" for r in end[:4]) + " | " + ", ".join(f"{y:.3f}" for y in y_at) +
                      f" | ({end[-1]['x']:.3f}, {end[-1]['y']:.3f}) | ({grid_end[0]:.3f}, {grid_end[1]:.3f}) | "
                      f"{sum(r['seconds'] for r in end):.0f} |", flush=True)
            print("\n| Δa | Hausdorff to Δa/2 | ratio | at s = 0.3 | 0.6 | 0.9 | 1.2 | 1.5 |\n|---:|---:|---:|---:|---:|---:|---:|---:|")
            last = None
            for da in (0.3, 0.15):
                a, b = paths[da], paths[da / 2]
                dist = hausdorff(a, b)
                at = [np.linalg.norm(at_arc(a, s) - at_arc(b, s)) for s in (0.3, 0.6, 0.9, 1.2, 1.5)]
                print(f"| {da:g} | {dist:.3e} | {'' if last is None else f'{last / dist:.2f}'} | " +
                      " | ".join(f"{v:.4f}" for v in at) + " |")
                last = dist

    if want("7s"):
        print("\n## 7s. the double cantilever beam with the local-symmetry criterion (h = 0.025)\n")
        for iterations in (2, 4):
            paths = {}
            for da in (0.3, 0.15, 0.075):
                p = variant("growth_dcb.json", da, int(round(1.8 / da)), criterion="local_symmetry",
                            symmetry_iterations=iterations)
                d, rows, _ = grow(pum, p, work, f"dcb_ls{iterations}_{da:g}")
                paths[da] = path_of(rows)
                end = [r for r in rows if r["end"] == "end"]
                y_at = [float(np.interp(x, paths[da][:, 0], paths[da][:, 1])) for x in (4.8, 5.0, 5.2)]
                print(f"{iterations} iterations, Δa = {da:g}: {sum(r['seconds'] for r in end):.0f} s, tip "
                      f"({end[-1]['x']:.4f}, {end[-1]['y']:.4f}), y at x = 4.8, 5.0, 5.2: " +
                      ", ".join(f"{y:.4f}" for y in y_at) + "; θ (K_II at the tip) per step " +
                      ", ".join(f"{r['theta_deg']:.2f}° ({r['K_II']:+.4f})" for r in end))
            print("\n| Δa | Hausdorff to Δa/2 |\n|---:|---:|")
            for da in (0.3, 0.15):
                print(f"| {da:g} | {hausdorff(paths[da], paths[da / 2]):.3e} |")
            print()

    # 8: the path's convergence in Δa by step rule (explicit against Heun's predictor–corrector,
    # growth.step_rule), each with the same mesh for every Δa: 8h the hole (h = 0.005), 8d the DCB
    # (h = 0.0125), 8i the inclined crack β = 45° (the mesh of benchmark 2, tip size 0.02).
    cases = {"8h": ("growth_hole.json", (0.08, 0.04, 0.02), 0.48, 0.005),
             "8d": ("growth_dcb.json", (0.3, 0.15, 0.075, 0.0375), 1.8, 0.0125),
             "8i": (None, (0.4, 0.2, 0.1, 0.05), 0.8, None)}
    for key, (name, das, extension, h) in cases.items():
        if not (want(key) or want("8")):  # --only=8: all three
            continue
        print(f"\n## {key}. path convergence in Δa by step rule ({name or 'inclined β = 45°'}, " + (f"h = {h})\n" if h else "tip size 0.02)\n"))
        print("| step rule | Δa | steps | DOFs | solves per step | s (sum) | end tip | Hausdorff to Δa/2 | ratio | end tips |")
        print("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|")
        drawn, by_rule = {}, {}
        for rule in ("explicit", "predictor_corrector"):
            paths, info = {}, {}
            by_rule[rule] = paths
            for da in das:
                steps = int(round(extension / da))
                p = variant(name, da, steps, h, step_rule=rule) if name else inclined(45, da, steps)
                if not name:
                    p["growth"]["step_rule"] = rule
                d, rows, costs = grow(pum, p, work, f"rule_{key}_{rule}_{da:g}")
                paths[da] = drawn[f"{rule}, Δa = {da:g}"] = path_of(rows)
                end = [r for r in rows if r["end"] == "end"]
                grown = [c["solves"] for c in costs[:-1]]  # the last configuration does not grow
                info[da] = (len(end) - 1, f"{int(end[0]['dofs'])}–{int(end[-1]['dofs'])}",
                            sum(grown) / max(len(grown), 1), sum(c["total"] for c in costs), end[-1])
                print(f"{rule}, Δa = {da:g}: θ per step " + ", ".join(f"{r['theta_deg']:.2f}°" for r in end), flush=True)
            last = None
            for da in das:
                n, dofs, solves, seconds, tip = info[da]
                dist = hausdorff(paths[da], paths[da / 2]) if da / 2 in paths else None
                ends = np.linalg.norm(paths[da][-1] - paths[da / 2][-1]) if dist else None
                ratio = f"{last / dist:.2f}" if last and dist else ""
                print(f"| {rule} | {da:g} | {n} | {dofs} | {solves:.2f} | {seconds:.0f} | ({tip['x']:.4f}, {tip['y']:.4f}) | "
                      f"{'' if dist is None else f'{dist:.3e}'} | {ratio} | {'' if ends is None else f'{ends:.3e}'} |", flush=True)
                last = dist
        # Every path against the finest predictor–corrector path, and Δa against Δa/2 at the same
        # arc length s from the initial tip.
        finest = by_rule["predictor_corrector"][das[-1]]
        at = [extension * f for f in (1 / 6, 1 / 3, 2 / 3, 1.0)]
        print("\n| step rule | Δa | Hausdorff to the finest predictor–corrector path | Δa/2 at s = " +
              ", ".join(f"{v:g}" for v in at) + " |\n|---|---:|---:|---|")
        for rule, paths in by_rule.items():
            for da in das:
                pair = [np.linalg.norm(at_arc(paths[da], v) - at_arc(paths[da / 2], v)) for v in at] if da / 2 in paths else []
                print(f"| {rule} | {da:g} | {hausdorff(paths[da], finest):.3e} | " + ", ".join(f"{v:.2e}" for v in pair) + " |")
        holes = load(name)["domain"].get("holes", []) if name else []
        plot_paths(drawn, holes, os.path.join(DOCS, f"step_rule_{key}_paths.png"),
                   f"{name or 'inclined β = 45°'}: paths by step rule and Δa")

    if want("5"):
        print("\n## 5. cost per step (edge crack, seconds per stage)\n")
        for reuse in (False, True):
            p = load("growth_edge_crack.json")
            # About 10⁴ DOFs: the band graded to 0.005 instead of 0.01.
            for r in p["pu"]["mesh"]["refine_near"]:
                r["size"] = 0.005
            p["growth"]["steps"] = 4
            p["growth"]["reuse"] = reuse
            _, _, costs = grow(pum, p, work, f"cost_{reuse}")
            print(f"reuse = {str(reuse).lower()}:\n")
            print("| step | DOFs | setup | pu_eval | assembly | dependencies | solve | post | stress_intensity | total |")
            print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
            for c in costs:
                print(f"| {int(c['step'])} | {int(c['dofs'])} | {c['setup']:.3f} | {c['pu_eval']:.3f} | {c['assembly']:.3f} | "
                      f"{c['dependencies']:.3f} | {c['solve']:.3f} | {c['post']:.3f} | {c['stress_intensity']:.3f} | {c['total']:.3f} |")
            rest = [c["setup"] for c in costs[1:]]
            print(f"\nsetup of steps 1.. / setup of step 0 = {np.mean(rest) / costs[0]['setup']:.3f}\n")


if __name__ == "__main__":
    main()
