#!/usr/bin/python3
"""The Helmholtz studies of docs/results-helmholtz.md (issue 10): study files, runs, tables, plots.

  helmholtz_studies.py write              writes bench/helmholtz/tau_k{K}.json (K = 10..160) and
                                          bench/helmholtz/speed_k60.json (the files are committed)
  helmholtz_studies.py run PUM OUT [K..]  runs `PUM study` on them into OUT/tau_k{K}, OUT/speed_k60
  helmholtz_studies.py report OUT         tables (markdown, stdout) and PNGs in docs/results/helmholtz/
  helmholtz_studies.py large PUM OUT      writes bench/helmholtz/tau_large_k{K}.json (larger cells, Q in
                                          steps of 2), runs them into OUT/tau_large_k{K}, prints the
                                          table and writes docs/results/helmholtz/tau_large.png

Every study: −Δu − k²u = 0 in the unit square, impedance data from the plane wave e^{i k d·x} at
angle 0.714 rad, which is at least 9 % of a direction spacing away from every basis direction of
Q = 8..40 (θ_q = 2πq/Q). τ = λ·√(DOFs/area), degrees of freedom per wavelength.
Series per k: plane-wave PUM on FE Q1 hats with k·h ≈ 10 and ≈ 5, Q-refinement; the plain PU
(FE Q1, h-refinement); polynomial p-enrichment of the same Q1 PU (hp-cloud form, Legendre,
degree 2..8, k·h ≈ 4 and 2): the p-FEM baseline. Plane waves: local dependency detection (as
problems/helmholtz_wavelength_study.json); polynomials: local and global, the global one in
SPQR's COLAMD order (greedy_limit 0: Q1 × degree 6 has 165 dependent functions of 936, and the
greedy order costs 10 s there).
"""
import csv
import json
import math
import os
import subprocess
import sys

ANGLE = 0.714
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BENCH = os.path.join(ROOT, "bench", "helmholtz")
KS = [10, 20, 40, 80, 160]


def cells(k, kh):
    return max(1, round(k / kh))


def base(k):
    return {
        "nodes": {"n": [3, 3]},
        "pu": {"kind": "fe_hats", "element": "q1_quadrilateral"},
        "pde": {"kind": "helmholtz", "k": k},
        "exact": {"kind": "plane_wave", "k": k, "angle": ANGLE},
        "enrichment": {"functions": [{"kind": "plane_wave", "directions": 8, "k": k}],
                       "dependencies": {"detect": "local"}},
        "boundary": [{"part": "all", "kind": "impedance"}],
        "output": {"vtu": False},
    }


def grid(n):
    return [n + 1, n + 1]


def wave_series(k, kh, qs, tag):
    n = cells(k, kh)
    return {"label": f"[{tag}] k={k} plane waves, Q1 {n}x{n} (kh={k / n:.3g}), Q-ref",
            "set": {"nodes.n": grid(n)},
            "refine": {"enrichment.functions.0.directions": qs}}


def plain_series(k, taus):
    # τ = λ(n + 1) for the plain Q1 PU: n + 1 = τ k / 2π
    ns = sorted({max(2, round(t * k / (2 * math.pi)) - 1) for t in taus})
    return {"label": f"[plain] k={k} plain Q1, h-ref",
            "set": {"enrichment": {"functions": []}},
            "refine": {"nodes.n": [grid(n) for n in ns]}}


def poly_series(k, kh, degrees, tag):
    n = cells(k, kh)
    return {"label": f"[{tag}] k={k} Q1 {n}x{n} (kh={k / n:.3g}) x Legendre, p-ref",
            "set": {"nodes.n": grid(n),
                    "enrichment": {"form": "hp_cloud",
                                   "functions": [{"kind": "polynomial", "degree": 2}],
                                   "dependencies": {"greedy_limit": 0}}},
            "refine": {"enrichment.functions.0.degree": degrees}}


def tau_study(k):
    plain_taus = [4, 6, 10, 16, 24] if k <= 40 else [4, 8, 12]
    # Sized to run in minutes on two shared cores: fewer degrees and directions at large k.
    top = 8 if k <= 20 else 6 if k <= 40 else 5 if k <= 80 else 4
    series = [wave_series(k, 10, [8, 12, 16, 20, 24, 28, 32], "pw10"),
              wave_series(k, 5, [8, 12, 16, 20, 24] if k <= 80 else [8, 12, 16], "pw5"),
              plain_series(k, plain_taus),
              poly_series(k, 4, list(range(2, top + 1)), "poly4")]
    if k <= 20:
        series.append(poly_series(k, 2, [2, 3, 4, 5, 6], "poly2"))
    return {"description": f"Helmholtz k = {k}: relative L2 error against DOFs, plane waves vs plain and p-enriched Q1",
            "base": base(k), "series": series, "norms": ["l2"]}


def speed_study(k=60):
    study = tau_study(k)
    study["description"] = f"Helmholtz k = {k}: error against wall time (speed-accuracy front)"
    study["x"] = "seconds"
    study["series"] = [wave_series(k, 10, [8, 12, 16, 20, 24], "pw10"), wave_series(k, 7.5, [8, 12, 16, 20], "pw7"),
                       wave_series(k, 20, [20, 24, 28, 32], "pw20"),
                       poly_series(k, 4, [2, 3, 4, 5, 6], "poly4"), poly_series(k, 6, [3, 4, 5, 6, 7], "poly6")]
    return study


def midway_series(k, kh, qs, tag):
    """Plane waves with the basis turned so that the exact wave's angle lies half-way between two
    neighbouring directions, θ₀ = ANGLE + π/Q: the worst case for every Q (with θ₀ = 0 the distance
    to the nearest direction varies with Q, from 4.5 % of the spacing at Q = 18 and 26 to 50 % at
    Q = 22, and the error with it)."""
    n = cells(k, kh)
    return {"label": f"[{tag}] k={k} plane waves, Q1 {n}x{n} (kh={k / n:.3g}), Q-ref, wave midway",
            "set": {"nodes.n": grid(n)},
            "refine": {"enrichment.functions.0": [
                {"kind": "plane_wave", "directions": q, "k": k, "theta0": round(ANGLE + math.pi / q, 12)} for q in qs]}}


def tau_large_study(k):
    """τ ≤ 3 needs few nodes per wavelength *and* few directions per node: k·h ≈ 10, 13.3 and 20 with
    Q in steps of 2 (the steps of 4 of tau_study set where 1 % falls), the wave midway between two
    basis directions."""
    return {"description": f"Helmholtz k = {k}: plane waves on larger cells, Q in steps of 2, wave midway",
            "base": base(k), "norms": ["l2"],
            "series": [midway_series(k, 10, [14, 16, 18, 20, 22, 24], "pw10s"),
                       midway_series(k, 13.3, [16, 18, 20, 22, 24, 26, 28, 30, 32], "pw13"),
                       midway_series(k, 20, [20, 22, 24, 26, 28, 30, 32, 36, 40], "pw20")]}


def large(pum, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(BENCH, exist_ok=True)
    for k in KS[1:]:
        name = f"tau_large_k{k}"
        with open(os.path.join(BENCH, name + ".json"), "w") as f:
            json.dump(tau_large_study(k), f, indent=1)
            f.write("\n")
        if not rows(out, name):
            run(pum, out, [name])
    tags = [("[pw10s]", "k·h ≈ 10"), ("[pw13]", "k·h ≈ 13.3"), ("[pw20]", "k·h ≈ 20")]
    fig, axes = plt.subplots(1, len(KS) - 1, figsize=(4.2 * (len(KS) - 1), 4), sharey=True)
    print("| k | cells | smallest τ with L2 ≤ 1 % (Q, DOFs, L2, κ, ‖c‖/‖u_h‖, seconds) | largest L2 over Q with τ ≤ 3 |\n|---:|---|---|---:|")
    for ax, k in zip(axes, KS[1:]):
        data = rows(out, f"tau_large_k{k}")
        for tag, title in tags:
            sel = sorted((tau_of(k, r["dofs"]), r) for r in data if r["label"].startswith(tag))
            if not sel:
                continue
            ax.semilogy([t for t, _ in sel], [float(r["l2"]) for _, r in sel], "o-", ms=3, label=title)
            hit = next(((t, r) for t, r in sel if float(r["l2"]) <= 1e-2), None)
            below = [float(r["l2"]) for t, r in sel if t <= 3.0]
            cell = (f"{hit[0]:.2f} (Q = {round(int(hit[1]['dofs']) / int(hit[1]['nodes'])) - 1}, {hit[1]['dofs']}, "
                    f"{float(hit[1]['l2']):.1e}, {float(hit[1]['condition'] or 'inf'):.1e}, "
                    f"{float(hit[1]['coefficient_ratio']):.2g}, {float(hit[1]['total']):.1f} s)") if hit else "not reached"
            print(f"| {k} | {title} | {cell} | " + (f"{max(below):.1e}" if below else "—") + " |")
        ax.axhline(1e-2, color="grey", lw=0.5)
        ax.axvline(3.0, color="grey", lw=0.5)
        ax.set_title(f"k = {k}", fontsize=9)
        ax.set_xlabel("τ = λ √(DOFs/area)")
        ax.grid(True, which="both", lw=0.2)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("relative L2 error")
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "docs", "results", "helmholtz", "tau_large.png"), dpi=110)


def write():
    os.makedirs(BENCH, exist_ok=True)
    for k in KS:
        with open(os.path.join(BENCH, f"tau_k{k}.json"), "w") as f:
            json.dump(tau_study(k), f, indent=1)
            f.write("\n")
    with open(os.path.join(BENCH, "speed_k60.json"), "w") as f:
        json.dump(speed_study(), f, indent=1)
        f.write("\n")


def run(pum, out, names):
    for name in names:
        subprocess.run([pum, "study", os.path.join(BENCH, name + ".json"), "--out", os.path.join(out, name)], check=True)


def rows(out, name):
    path = os.path.join(out, name, "results.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def tau_of(k, dofs):
    return 2 * math.pi / k * math.sqrt(float(dofs))


def at_tau(points, tau):
    """log-log interpolation of error at τ along (τ, error) points sorted by τ; None outside."""
    pts = sorted(points)
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if t0 <= tau <= t1 and e0 > 0 and e1 > 0:
            s = (math.log(tau) - math.log(t0)) / (math.log(t1) - math.log(t0)) if t1 > t0 else 0.0
            return math.exp(math.log(e0) + s * (math.log(e1) - math.log(e0)))
    return None


def report(out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig_dir = os.path.join(ROOT, "docs", "results", "helmholtz")
    os.makedirs(fig_dir, exist_ok=True)
    kinds = [("[pw10]", "plane waves, k·h ≈ 10"), ("[pw5]", "plane waves, k·h ≈ 5"),
             ("[plain]", "plain Q1"), ("[poly4]", "Q1 × Legendre, k·h ≈ 4"),
             ("[poly2]", "Q1 × Legendre, k·h ≈ 2")]
    fig, axes = plt.subplots(1, len(kinds), figsize=(4.2 * len(kinds), 4), sharey=True)
    pollution = {}
    print("| k | series | step | DOFs | τ | L2 | κ | ratio | seconds |\n|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for k in KS:
        data = rows(out, f"tau_k{k}")
        for ax, (tag, title) in zip(axes, kinds):
            sel = [r for r in data if r["label"].startswith(tag)]
            if not sel:
                continue
            pts = [(tau_of(k, r["dofs"]), float(r["l2"])) for r in sel]
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"k = {k}", ms=3)
            ax.set_title(title, fontsize=9)
            pollution.setdefault(title, {})[k] = (at_tau(pts, 3.0), at_tau(pts, 4.0), at_tau(pts, 6.0))
        for r in data:
            kappa = f"{float(r['condition']):.1e}" if r["condition"] else "inf"
            print(f"| {k} | {r['label']} | {r['step']} | {r['dofs']} | {tau_of(k, r['dofs']):.2f} | {float(r['l2']):.2e} | "
                  f"{kappa} | {float(r['coefficient_ratio']):.3g} | {float(r['total']):.2f} |")
    for ax in axes:
        ax.axhline(1e-2, color="grey", lw=0.5)
        ax.axvline(3.0, color="grey", lw=0.5)
        ax.set_xlabel("τ = λ √(DOFs/area)")
        ax.grid(True, which="both", lw=0.2)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("relative L2 error")
    fig.tight_layout()
    fig.savefig(os.path.join(fig_dir, "tau_study.png"), dpi=110)
    print("\n| series | k | smallest τ with L2 ≤ 1 % (DOFs, L2, seconds) |\n|---|---:|---|")
    for tag, title in kinds:
        for k in KS:
            sel = sorted((tau_of(k, r["dofs"]), r) for r in rows(out, f"tau_k{k}") if r["label"].startswith(tag))
            hit = next(((t, r) for t, r in sel if float(r["l2"]) <= 1e-2), None)
            if sel:
                print(f"| {title} | {k} | " + (f"{hit[0]:.2f} ({hit[1]['dofs']}, {float(hit[1]['l2']):.2e}, {float(hit[1]['total']):.1f} s)"
                                                if hit else f"not reached (τ ≤ {sel[-1][0]:.1f})") + " |")
    speed = rows(out, "speed_k60")
    if speed:
        print("\n| k = 60 series | step | DOFs | τ | L2 | seconds | without dependency detection |\n|---|---:|---:|---:|---:|---:|---:|")
        for r in speed:
            dep = float(r["dependencies_time"] or 0.0)
            print(f"| {r['label']} | {r['step']} | {r['dofs']} | {tau_of(60, r['dofs']):.2f} | {float(r['l2']):.2e} | "
                  f"{float(r['total']):.2f} | {float(r['total']) - dep:.2f} |")
    print("\n| series | k | error at τ = 3 | at τ = 4 | at τ = 6 |\n|---|---:|---:|---:|---:|")
    fig2, ax2 = plt.subplots(figsize=(5, 4))
    for title, by_k in pollution.items():
        for k, (e3, e4, e6) in sorted(by_k.items()):
            f = lambda e: f"{e:.2e}" if e else "—"
            print(f"| {title} | {k} | {f(e3)} | {f(e4)} | {f(e6)} |")
        for idx, tau in ((1, 4), (2, 6)):
            ks = [k for k, v in sorted(by_k.items()) if v[idx]]
            if len(ks) >= 2:
                ax2.loglog(ks, [by_k[k][idx] for k in ks], "o-", label=f"{title}, τ = {tau}", ms=3)
    ax2.set_xlabel("k")
    ax2.set_ylabel("relative L2 error at fixed τ")
    ax2.grid(True, which="both", lw=0.2)
    ax2.legend(fontsize=6)
    fig2.tight_layout()
    fig2.savefig(os.path.join(fig_dir, "pollution.png"), dpi=110)


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write()
    elif sys.argv[1] == "run":
        names = [f"tau_k{k}" for k in sys.argv[4:]] if len(sys.argv) > 4 else [f"tau_k{k}" for k in KS] + ["speed_k60"]
        run(sys.argv[2], sys.argv[3], names)
    elif sys.argv[1] == "report":
        report(sys.argv[2])
    elif sys.argv[1] == "large":
        large(sys.argv[2], sys.argv[3])
