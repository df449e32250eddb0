#!/usr/bin/env python3
"""The extremes matrix (docs/extremes.md): pum on the inputs where meshfree methods break.

Each cell is a valid problem at an extreme: supports barely covering (ρ/h = 1.01) or very wide
(ρ/h = 8), MLS orders 0..3, polynomial enrichment up to degree 10, nodes perturbed by up to 0.49 h,
collinear and clustered node sets, domains scaled by 1e±6 or shifted by 1e6, and a steep exact
field. A cell must end in a correct result or a typed error, and never in a signal, an exit 4,
NaN, a hang or a contract breach (tests/fuzz.py's contract_breach). "Correct" is checked per
group, in the way a result at that extreme can be judged:
  * every result: a relative energy error below 1 (worse than the zero function is wrong);
  * scaled or shifted domains: the base cell's relative errors to 1e-6 (the methods are
    invariant under similarity; only round-off in the coordinates may differ);
  * perturbed nodes: within 5× the unperturbed error;
  * enrichment degree: the error never above the degree-1 error (until the rounding plateau);
  * steep field: the error falls under refinement.

  extremes.py PUM [--jobs 2] [--timeout 60] [--markdown FILE]   (the time limit ×10 for a sanitized PUM)

Exit status 1 if any cell fails (cells in KNOWN are reported, not counted); --markdown writes the table (docs/extremes.md's body).
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fuzz  # noqa: E402  (the contract check and the bounded runner)

NO_VTU = {"vtu": False}


def problem(**sections):
    p = {"output": dict(NO_VTU)}
    p.update(sections)
    return p


def mls(order, factor, **extra):
    return {"kind": "mls", "order": order, "dilatation": {"kind": "spacing", "factor": factor}, **extra}


def cells():
    """(group, label, problem, reference label or None, files {name: text}) per cell."""
    out = []
    for factor in (1.01, 1.5, 2, 4, 8):
        for order in range(4):
            out.append(("support × order", f"MLS n={order}, ρ/h={factor:g}",
                        problem(nodes={"n": [11, 11]}, pu=mls(order, factor)), None, {}))
    for pu in ({"kind": "fe_hats"}, {"kind": "shepard"}, {"kind": "sibson"}):
        for degree in (1, 2, 4, 6, 8, 10):
            out.append(("enrichment degree", f"{pu['kind']} × P{degree}, 5×5 nodes",
                        problem(nodes={"n": [5, 5]}, pu=pu,
                                enrichment={"functions": [{"kind": "polynomial", "degree": degree}]}),
                        f"{pu['kind']} × P1, 5×5 nodes", {}))
    for pu, name in ((mls(1, 2), "MLS n=1"), (mls(2, 3), "MLS n=2"), ({"kind": "sibson"}, "sibson"),
                     ({"kind": "shepard"}, "shepard")):
        base = f"{name}, perturbed 0"
        for fraction in (0, 0.25, 0.4, 0.49):
            out.append(("perturbed nodes", f"{name}, perturbed {fraction:g}",
                        problem(nodes={"kind": "perturbed", "n": [13, 13], "fraction": fraction, "seed": 7}, pu=pu),
                        None if fraction == 0 else base, {}))
    # Node sets a user can write by hand: all nodes on one line; a grid with a tight cluster.
    line = "\n".join(f"{x / 20:.17g},0.5" for x in range(21)) + "\n"
    grid = [(i / 10, j / 10) for i in range(11) for j in range(11)]
    cluster = [(0.5 + 1e-7 * math.cos(k), 0.5 + 1e-7 * math.sin(k)) for k in range(12)]
    clustered = "\n".join(f"{x:.17g},{y:.17g}" for x, y in grid + cluster) + "\n"
    for pu, name in ((mls(1, 2), "MLS n=1"), ({"kind": "shepard"}, "shepard"), ({"kind": "sibson"}, "sibson")):
        out.append(("degenerate nodes", f"{name}, 21 collinear nodes",
                    problem(nodes={"kind": "csv", "file": "line.csv"}, pu=pu), None, {"line.csv": line}))
        out.append(("degenerate nodes", f"{name}, grid + 12 nodes within 1e-7",
                    problem(nodes={"kind": "csv", "file": "clustered.csv"}, pu=pu), None,
                    {"clustered.csv": clustered}))
    # Similarity: the exponential bump scaled with the domain, so the exact problems are the same.
    for pu, name in ((mls(1, 2), "MLS n=1"), (mls(2, 3), "MLS n=2"), ({"kind": "fe_hats"}, "fe_hats"),
                     ({"kind": "sibson"}, "sibson")):
        for label, scale, shift in (("unit square", 1.0, 0.0), ("scaled 1e-6", 1e-6, 0.0), ("scaled 1e6", 1e6, 0.0),
                                    ("shifted 1e6", 1.0, 1e6)):
            lo, hi, c = shift, shift + scale, shift + 0.5 * scale
            out.append(("scale and shift", f"{name}, {label}",
                        problem(domain={"kind": "rectangle", "box": [[lo, lo], [hi, hi]]}, nodes={"n": [11, 11]},
                                pu=pu, exact={"kind": "exponential", "a": 10 / scale**2, "centre": [c, c]}),
                        None if label == "unit square" else f"{name}, unit square", {}))
    for n in (11, 21, 41):
        out.append(("steep field", f"MLS n=1, exp(−1000 r²), {n}×{n}",
                    problem(nodes={"n": [n, n]}, pu=mls(1, 2), exact={"kind": "exponential", "a": 1000}),
                    None if n == 11 else f"MLS n=1, exp(−1000 r²), {(n - 1) // 2 + 1}×{(n - 1) // 2 + 1}", {}))
    return out


# Cells that fail today, with what is known of why (docs/extremes.md). They are reported, not
# counted; one that passes fails the run, so that this list cannot outlive its defects.
KNOWN = {
    # Empty since 2026-12-24: Shepard × P6…P10 and Sibson × P4…P10 on 5 × 5 nodes were the rule
    # of one cell per node interval (default_cell_subdivision now splits by the degree), and
    # MLS 1 with exp(−1000 r²) on 11 × 11 the source's rule (parse_integration raises the degree).
}


# The ASan + UBSan Debug build of scripts/test.sh runs the heaviest cells (Shepard and Sibson × P8,
# P10 on 5 × 5 nodes: 10–30 s in Release) 5–10× slower: a time limit sized for Release would
# report them as hangs.
SANITIZED_SLOWDOWN = 10.0


def run_cell(pum, cell, timeout, memory_mb):
    group, label, doc, reference, files = cell
    work = tempfile.mkdtemp(prefix="pum-extremes-")
    try:
        for name, text in files.items():
            with open(os.path.join(work, name), "w") as f:
                f.write(text)
        if doc.get("nodes", {}).get("kind") == "csv":  # relative to the working directory: made absolute
            doc = dict(doc, nodes=dict(doc["nodes"], file=os.path.join(work, doc["nodes"]["file"])))
        case = os.path.join(work, "case.json")
        with open(case, "w") as f:
            json.dump(doc, f)
        out = os.path.join(work, "out")
        start = time.time()
        rc, _, stderr, timed_out = fuzz.run_pum(pum, ["run", case, "--out", out], timeout, memory_mb)
        seconds = time.time() - start
        breach, result = fuzz.contract_breach(pum, rc, stderr, out, work, timed_out, timeout, memory_mb)
        if timed_out:
            breach = f"no answer within {timeout:g} s"
        row = {"group": group, "label": label, "reference": reference, "rc": rc, "seconds": seconds,
               "breach": breach, "message": stderr.strip().splitlines()[-1] if stderr.strip() else ""}
        if result is not None:
            row.update(energy=result["errors"]["energy"], l2=result["errors"]["l2"], condition=result.get("condition"),
                       ratio=result.get("coefficient_ratio"), dofs=result.get("dofs"),
                       indefinite=sum("Nitsche system is not positive definite" in w for w in result.get("warnings", [])),
                       warnings=result.get("warnings", []))
        return row
    finally:
        shutil.rmtree(work, ignore_errors=True)


def judge(rows):
    """Adds row["failure"]: the contract breach, or why the result is not correct for its group."""
    by_label = {r["label"]: r for r in rows}
    for r in rows:
        r["failure"] = r["breach"]
        if r["failure"] or r["rc"] != 0:
            continue
        if not r["energy"] < 1.0:
            r["failure"] = f"relative energy error {r['energy']:.3g} ≥ 1"
            continue
        ref = by_label.get(r["reference"]) if r["reference"] else None
        if r["reference"] and (ref is None or ref["rc"] != 0):
            r["failure"] = f"its reference cell '{r['reference']}' has no result"
            continue
        if ref is None:
            continue
        if r["group"] == "scale and shift":
            for norm in ("energy", "l2"):
                if abs(r[norm] - ref[norm]) > 1e-6 * ref[norm]:
                    r["failure"] = f"{norm} error {r[norm]:.10g} differs from the unit square's {ref[norm]:.10g}"
        elif r["group"] == "perturbed nodes" and r["energy"] > 5 * ref["energy"]:
            r["failure"] = f"energy error {r['energy']:.3g} > 5 × the grid's {ref['energy']:.3g}"
        elif r["group"] == "enrichment degree" and r["energy"] > ref["energy"] * (1 + 1e-9):
            r["failure"] = f"energy error {r['energy']:.3g} above degree 1's {ref['energy']:.3g}"
        elif r["group"] == "steep field" and r["energy"] >= ref["energy"]:
            r["failure"] = f"energy error {r['energy']:.3g} not below the coarser grid's {ref['energy']:.3g}"
    for r in rows:
        if r["label"] in KNOWN:
            r["known"] = KNOWN[r["label"]]
            if r["failure"] and r["rc"] == 0 and not r["breach"]:
                r["failure"] = None
            elif not r["failure"]:
                r["failure"] = "listed in KNOWN but now correct: remove it from the list and docs/extremes.md"
    return rows


def fmt(x, digits=2):
    if x is None:
        return "—"
    return f"{x:.{digits}e}"


def markdown(rows):
    lines = ["| group | cell | outcome | DOFs | energy error | L2 error | κ | ‖c‖/‖u_h‖ | s |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["rc"] == 0:
            outcome = "result" + (" (Nitsche β not coercive: warned)" if r.get("indefinite") else "")
        elif r["rc"] == 3:
            outcome = "typed error: " + r["message"].replace("pum: numerical failure: ", "")[:110].replace("|", "/")
        elif r["rc"] == 2:
            outcome = "input error: " + r["message"].replace("pum: error: ", "")[:110].replace("|", "/")
        else:
            outcome = "**" + (r["breach"] or f"exit {r['rc']}") + "**"
        if r["failure"] and r["rc"] == 0:
            outcome += f" **FAILED: {r['failure']}**"
        elif r.get("known"):
            outcome += f" — *known defect: {r['known']}*"
        cond = r.get("condition")
        lines.append(f"| {r['group']} | {r['label']} | {outcome} | {r.get('dofs', '—')} | {fmt(r.get('energy'))} | "
                     f"{fmt(r.get('l2'))} | {fmt(cond, 1) if cond is not None else '—'} | {fmt(r.get('ratio'), 1)} | "
                     f"{r['seconds']:.2f} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("pum")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="seconds per cell (×%g for a sanitized pum)" % SANITIZED_SLOWDOWN)
    ap.add_argument("--memory", type=int, default=4096, help="address-space limit per cell, MB")
    ap.add_argument("--markdown", help="write the table here")
    a = ap.parse_args()
    pum = os.path.abspath(a.pum)
    timeout = a.timeout * (SANITIZED_SLOWDOWN if fuzz.is_sanitized(pum) else 1.0)
    start = time.time()
    matrix = cells()
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = list(pool.map(lambda c: run_cell(pum, c, timeout, a.memory), matrix))
    judge(rows)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(markdown(rows))
    counts = {"result": sum(r["rc"] == 0 for r in rows), "typed error": sum(r["rc"] == 3 for r in rows),
              "input error": sum(r["rc"] == 2 for r in rows)}
    failures = [r for r in rows if r["failure"]]
    warned = sum(bool(r.get("indefinite")) for r in rows)
    known = sum(bool(r.get("known")) for r in rows)
    print(f"extremes: {len(rows)} cells in {time.time() - start:.0f} s: " +
          ", ".join(f"{v} {k}" for k, v in counts.items()) + f"; {warned} warned indefinite; {known} known defects; {len(failures)} failed")
    for r in failures:
        print(f"  FAILED {r['group']} / {r['label']}: {r['failure']}; {r['message'][:300]}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
