#!/usr/bin/env python3
"""Regression of the problems/ files against recorded errors (tests/data/regression.json).

  regression.py record PUM OUT_JSON FILE...   run each file with PUM and record its errors
  regression.py check PUM DATA_JSON FILE      run one file and compare with the record (a file
                                              not recorded must still run with exit 0)

A problem file records dofs and the relative errors {l2, h1, energy}; a study file records the
same for every row of its results.csv. `check` fails when a DOF count differs or an error differs
by more than 1e-10 relative + 1e-11 (the pipeline may reorder sums, nothing more; the floor
covers errors at round-off, such as the patch tests' 1e-13).
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

TOLERANCE = 1e-10
# A system with κ above this (or numerically singular, κ = inf: solved by the perturbation) turns
# a reordering of sums in K (1e-16 relative) into changes of u_h of κ·1e-16: its errors sit at the
# rounding plateau and are compared to 50% only (p_enrichment's Shepard p ≥ 5 rows, for example).
ILL_CONDITIONED = 1e12
ROUNDING_TOLERANCE = 0.5
# Errors at round-off (patch tests: ~1e-13) carry no digits to compare: below this they agree.
FLOOR = 1e-11


def is_study(path):
    text = open(path).read()
    return '"series"' in text or '"refine"' in text


def run(pum, path):
    with tempfile.TemporaryDirectory() as out:
        command = [pum, "study" if is_study(path) else "run", path, "--out", out]
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        if not is_study(path):
            r = json.load(open(os.path.join(out, "result.json")))
            errors = r["errors"] or {"l2": None, "h1": None, "energy": None}
            return [{"dofs": r["dofs"], "condition": r.get("condition"), **errors}]
        rows = []
        with open(os.path.join(out, "results.csv")) as f:
            for row in csv.DictReader(f):
                entry = {"label": row.get("label", ""), "dofs": int(row["dofs"]),
                         "condition": float(row["condition"]) if row.get("condition") else None}
                for norm in ("l2", "h1", "energy"):
                    if row.get(norm, "") not in ("", None):
                        entry[norm] = float(row[norm])
                rows.append(entry)
        return rows


def main():
    mode, pum, data = sys.argv[1], sys.argv[2], sys.argv[3]
    files = sys.argv[4:]
    if mode == "record":
        record = json.load(open(data)) if os.path.exists(data) else {}
        for path in files:
            record[os.path.basename(path)] = run(pum, path)
            print("recorded", path)
        json.dump(record, open(data, "w"), indent=1, sort_keys=True)
        return 0
    record = json.load(open(data))
    failures = 0
    for path in files:
        got = run(pum, path)  # raises (the test fails) unless pum exits 0
        if os.path.basename(path) not in record:
            print(f"{path}: ran; not recorded (added after the record was made): nothing to compare")
            continue
        expected = record[os.path.basename(path)]
        if len(got) != len(expected):
            print(f"{path}: {len(got)} rows, recorded {len(expected)}")
            return 1
        for g, e in zip(got, expected):
            condition = g.get("condition")
            ill = condition is not None and not condition < ILL_CONDITIONED
            if ill:
                print(f"{path} {e.get('label', '')} dofs={e['dofs']}: condition {condition}: errors compared to "
                      f"{ROUNDING_TOLERANCE:.0%}")
            for key, value in e.items():
                if key in ("label", "condition"):
                    continue
                if key != "dofs" and e[key] is None:
                    ok = g.get(key) is None
                elif key == "dofs":
                    ok = g.get(key) == value
                else:
                    tolerance = ROUNDING_TOLERANCE if ill else TOLERANCE
                    ok = key in g and abs(g[key] - value) <= tolerance * abs(value) + FLOOR
                if not ok:
                    failures += 1
                    print(f"{path} {e.get('label', '')} dofs={e['dofs']}: {key} = {g.get(key)}, recorded {value}")
    print(f"{path}: {'ok' if failures == 0 else str(failures) + ' differences'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
