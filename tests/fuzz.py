#!/usr/bin/env python3
"""A seeded fuzzer of `pum run`: the exit-code contract under hostile input (issue 15).

  fuzz.py PUM [--cases N] [--seed S] [--jobs J] [--timeout SEC] [--memory MB] [--keep DIR]
  fuzz.py PUM --case K [--seed S]      rerun one case and print its input

Every case mutates one of problems/*.json (problem files, not studies) or tests/io/valid/*.json
with a few structural (delete / duplicate / retype / nest a value), numeric (0, -1, 1e300,
1e-300, 1e400, huge integers, scaled values) or byte (flip, insert, delete, truncate) mutations,
and runs `pum run CASE --out DIR` with PUM_THREADS=1, a wall-time limit and an address-space limit
(setrlimit RLIMIT_AS). A case breaches the contract when

  * the process dies from a signal (other than our own time-limit kill) or exits with a code
    other than 0, 2, 3;
  * exit 0 leaves no result.json, or a number in it is not finite, or `errors` is null while the
    problem has an exact solution, or the echo `result.json:problem` is rejected by the parser;
  * exit 2 prints no "pum: error: <path>: ..." message or writes anything;
  * exit 3 prints no "pum: numerical failure: ..." message;
  * any *.partial file is left behind.

Cases that hit the time limit are counted (and listed) but are not breaches: they are the
"> 20 s far below the limits" row of issue 15, a cost question rather than a crash. Case K of
seed S is the same input on every machine (random.Random(f"{S}:{K}")), so a breach is reproduced
with --case K. Exit status: 0 without breaches, 1 with.
"""
import argparse
import concurrent.futures
import glob
import json
import math
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

HOSTILE_NUMBERS = [0, -1, 1, 2, -2, 0.5, 1e-300, -1e-300, 1e300, -1e300, 1e18, 9.2e18, 2**63, -(2**63),
                   2**64, 1e6, 1e-6, 1e5, 100000, 3.5, 1e-12]
# Raw JSON text that Python's json cannot produce from a number.
HOSTILE_TEXT = ["1e400", "-1e400", "1e-400", "NaN", "Infinity", "123456789012345678901234567890", "-0", "1E+308"]
HOSTILE_VALUES = [None, True, False, "", "x", "reentrant", "vertex:99", "all", [], {}, [0], [0, 0], [[0, 0], [1, 1]],
                  [1e300, 1e300], [[-1e300, 0], [1, 1]], {"kind": "x"}, {"": 1}, "a\u0000b", "é" * 3]


def base_files():
    files = []
    for f in sorted(glob.glob(os.path.join(SOURCE, "problems", "*.json"))):
        text = open(f).read()
        if '"series"' in text or '"refine"' in text:
            continue  # studies: `pum study`, not fuzzed here
        files.append(f)
    files += sorted(glob.glob(os.path.join(SOURCE, "tests", "io", "valid", "*.json")))
    return files


def load(path):
    text = open(path).read()
    # Problem files may hold // comments (nlohmann's ignore_comments); strip whole-line ones.
    stripped = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("//"))
    try:
        return json.loads(stripped), text
    except ValueError:
        return None, text


def paths_of(value, prefix=()):
    """Every (path, value) in a JSON tree, containers included."""
    out = [(prefix, value)]
    if isinstance(value, dict):
        for k, v in value.items():
            out += paths_of(v, prefix + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out += paths_of(v, prefix + (i,))
    return out


def set_at(root, path, value):
    if not path:
        return value
    node = root
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value
    return root


def delete_at(root, path):
    if not path:
        return root
    node = root
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]
    return root


KNOWN_KEYS = ["kind", "n", "count", "order", "degree", "cells", "resolution", "box", "corner", "interior_angle",
              "penalty", "beta", "c0", "centre", "a", "radius", "factor", "m", "tolerance", "epsilon", "part",
              "value", "method", "functions", "condition", "vtu", "singular_levels", "boundary_per_edge", "fraction",
              "outer", "holes", "k", "c", "theta0", "components", "scheme", "dilatation", "weight", "support",
              "directions", "band_degree", "segments", "max_gap", "inner_radius", "polyline", "screen",
              "dense_limit", "subdivision", "orthonormalise", "svd_threshold"]


def fresh(value):
    """A copy of a hostile value: the lists are shared, and a later mutation must not alias them."""
    return json.loads(json.dumps(value))


def structural(rng, doc):
    entries = paths_of(doc)
    path, value = rng.choice(entries)
    op = rng.randrange(7)
    if op == 0 and path:
        return delete_at(doc, path)
    if op == 1:
        return set_at(doc, path, fresh(rng.choice(HOSTILE_VALUES)))
    if op == 2 and isinstance(value, dict):
        value[rng.choice(KNOWN_KEYS)] = fresh(rng.choice(HOSTILE_NUMBERS + HOSTILE_VALUES))
        return doc
    if op == 3:  # wrap in a list or an object
        return set_at(doc, path, fresh([value] if rng.random() < 0.5 else {"kind": value}))
    if op == 4:  # move a subtree somewhere else
        other, _ = rng.choice(entries)
        if other and not (len(other) >= len(path) and other[:len(path)] == path):
            return set_at(doc, other, json.loads(json.dumps(value)))
        return doc
    if op == 5 and isinstance(value, list) and value:
        value.append(json.loads(json.dumps(rng.choice(value))))
        return doc
    if op == 6:  # a known section with a known key
        section = rng.choice(["domain", "nodes", "pu", "enrichment", "pde", "exact", "boundary", "essential",
                              "integration", "solver", "output"])
        if isinstance(doc, dict):
            target = doc.setdefault(section, {})
            if isinstance(target, dict):
                target[rng.choice(KNOWN_KEYS)] = fresh(rng.choice(HOSTILE_NUMBERS + HOSTILE_VALUES))
        return doc
    return doc


def numeric(rng, doc):
    numbers = [(p, v) for p, v in paths_of(doc) if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if not numbers:
        return structural(rng, doc)
    path, value = rng.choice(numbers)
    op = rng.randrange(4)
    if op == 0:
        new = rng.choice(HOSTILE_NUMBERS)
    elif op == 1:
        new = value * 10.0 ** rng.choice([-300, -30, -8, -3, 3, 8, 30, 300])
    elif op == 2:
        new = -value if value else -1
    else:
        new = value + rng.choice([-1, 1, 0.5])
        if isinstance(value, int):
            new = int(value + rng.choice([-1, 1, 10, 100]))
    if isinstance(new, float) and not math.isfinite(new):
        new = 1e308
    return set_at(doc, path, new)


def text_of(rng, doc):
    """JSON text of `doc`, sometimes with a number replaced by raw hostile text."""
    text = json.dumps(doc, indent=1, ensure_ascii=rng.random() < 0.5)
    if rng.random() < 0.25:
        spots = [m.span() for m in re.finditer(r"(?<=[:\[, ])-?\d+(\.\d+)?([eE][-+]?\d+)?", text)]
        if spots:
            a, b = rng.choice(spots)
            text = text[:a] + rng.choice(HOSTILE_TEXT) + text[b:]
    if rng.random() < 0.05:  # deep nesting at a value
        depth = rng.choice([65, 1000, 50000])
        spots = [m.end() for m in re.finditer(r": ", text)]
        if spots:
            a = rng.choice(spots)
            text = text[:a] + "[" * depth + "]" * depth + text[a:].lstrip("0123456789-.eE+truefalsn\"")
    return text


def bytes_mutation(rng, data):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if not data:
            break
        op = rng.randrange(5)
        i = rng.randrange(len(data))
        if op == 0:
            data[i] ^= 1 << rng.randrange(8)
        elif op == 1:
            data.insert(i, rng.choice(b'{}[]",:0123456789e-.\x00\xff '))
        elif op == 2:
            del data[i]
        elif op == 3:
            data = data[:i]
        else:
            j = rng.randrange(len(data))
            data[i:i] = data[j:j + rng.randint(1, 20)]
    return bytes(data)


def make_case(seed, k, files):
    rng = random.Random(f"{seed}:{k}")
    f = rng.choice(files)
    doc, text = load(f)
    kind = rng.choices(["structural", "numeric", "bytes"], weights=[4, 4, 2])[0]
    if kind == "bytes" or doc is None:
        return f, "bytes", bytes_mutation(rng, text.encode())
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        doc = structural(rng, doc) if kind == "structural" else numeric(rng, doc)
    # Keep the runs small enough for CI: most cases write no VTU (a few keep it to test its limits).
    if isinstance(doc, dict) and rng.random() < 0.7:
        out = doc.get("output")
        if out is None or isinstance(out, dict):
            doc["output"] = dict(out or {})
            doc["output"].setdefault("vtu", False)
    return f, kind, text_of(rng, doc).encode("utf-8", "surrogatepass")


def finite_everywhere(value, path=""):
    """The first non-finite number in a parsed JSON value, as (path, value), or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return path, value
    if isinstance(value, dict):
        for k, v in value.items():
            bad = finite_everywhere(v, f"{path}.{k}" if path else k)
            if bad:
                return bad
    if isinstance(value, list):
        for i, v in enumerate(value):
            bad = finite_everywhere(v, f"{path}.{i}")
            if bad:
                return bad
    return None


def is_sanitized(pum):
    """An AddressSanitizer build reserves terabytes of shadow address space at start-up, which an
    RLIMIT_AS limit forbids: such a binary gets ASan's own limit on resident memory instead."""
    with open(pum, "rb") as f:
        return b"__asan_init" in f.read()


SANITIZED = {}


def limits(memory_mb, sanitized):
    def apply():
        os.setsid()
        if memory_mb and not sanitized:
            resource.setrlimit(resource.RLIMIT_AS, (memory_mb << 20, memory_mb << 20))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_pum(pum, args, timeout, memory_mb):
    if pum not in SANITIZED:
        SANITIZED[pum] = is_sanitized(pum)
    sanitized = SANITIZED[pum]
    env = dict(os.environ, PUM_THREADS="1")
    if sanitized and memory_mb:
        # An allocation past the limit fails (std::bad_alloc), as under RLIMIT_AS; the resident
        # limit catches growth by many small allocations. ASan's overhead counts against both.
        options = f"allocator_may_return_null=1:max_allocation_size_mb={memory_mb}:hard_rss_limit_mb={2 * memory_mb}"
        env["ASAN_OPTIONS"] = options + (":" + env["ASAN_OPTIONS"] if env.get("ASAN_OPTIONS") else "")
    p = subprocess.Popen([pum] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                         preexec_fn=limits(memory_mb, sanitized))
    try:
        out, err = p.communicate(timeout=timeout)
        return p.returncode, out.decode(errors="replace"), err.decode(errors="replace"), False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        return None, out.decode(errors="replace"), err.decode(errors="replace"), True


def partial_files(root):
    return [os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs if f.endswith(".partial")]


def contract_breach(pum, rc, stderr, out, work, timed_out, timeout, memory_mb):
    """How a finished run of `pum run ... --out out` broke the contract (exit 0 with finite numbers
    and a re-readable echo, exit 2 naming a path without writing out, exit 3 with context), or
    None; and its result.json when it exited 0. A timeout is not a breach."""
    breach, result = None, None
    if timed_out:
        pass
    elif rc is None or rc < 0:
        breach = f"signal {-rc if rc else '?'}"
    elif rc not in (0, 2, 3):
        breach = f"exit {rc}"
    elif rc == 0:
        result_path = os.path.join(out, "result.json")
        try:
            result = json.load(open(result_path))
        except (OSError, ValueError) as e:
            result = None
            breach = f"exit 0 without a readable result.json ({e})"
        if result is not None:
            bad = finite_everywhere(result)
            has_exact = result.get("problem", {}).get("exact") is not None
            if bad:
                breach = f"exit 0 with {bad[0]} = {bad[1]}"
            elif has_exact and (result.get("errors") is None or result.get("absolute_errors") is None):
                breach = "exit 0 with null errors although the problem has an exact solution"
            elif result.get("solution_l2") is None:
                breach = "exit 0 with solution_l2 null"
            else:
                echo = os.path.join(work, "echo.json")
                json.dump(result["problem"], open(echo, "w"))
                erc, _, eerr, _ = run_pum(pum, ["run", echo, "--print-problem"], timeout, memory_mb)
                if erc != 0:
                    breach = f"the echo result.json:problem is rejected (exit {erc}): {eerr.strip()[:300]}"
    elif rc == 2:
        if not re.match(r"pum: error: [^\n:]*[^\s:][^\n]*: ", stderr) and not stderr.startswith("pum: error: "):
            breach = "exit 2 without 'pum: error: <path>: <message>'"
        elif re.match(r"pum: error: : ", stderr):
            breach = "exit 2 with an empty path"
        elif os.path.exists(out):
            breach = "exit 2 but the output directory was written"
    elif rc == 3:
        if not stderr.startswith("pum: numerical failure: "):
            breach = "exit 3 without 'pum: numerical failure: <context>'"
    return breach, result


def check_case(pum, seed, k, files, timeout, memory_mb, keep):
    f, kind, data = make_case(seed, k, files)
    work = tempfile.mkdtemp(prefix=f"pum-fuzz-{k}-")
    try:
        case = os.path.join(work, "case.json")
        with open(case, "wb") as h:
            h.write(data)
        out = os.path.join(work, "out")
        start = time.time()
        rc, stdout, stderr, timed_out = run_pum(pum, ["run", case, "--out", out], timeout, memory_mb)
        seconds = time.time() - start
        breach, _ = contract_breach(pum, rc, stderr, out, work, timed_out, timeout, memory_mb)
        if breach is None and partial_files(work):
            breach = f"left behind {partial_files(work)}"
        if breach and keep:
            os.makedirs(keep, exist_ok=True)
            shutil.copy(case, os.path.join(keep, f"seed{seed}_case{k}.json"))
        return {"case": k, "base": os.path.relpath(f, SOURCE), "kind": kind, "rc": rc, "timed_out": timed_out,
                "seconds": seconds, "breach": breach, "stderr": stderr.strip().splitlines()[-1:] if stderr else []}
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("pum")
    ap.add_argument("--cases", type=int, default=int(os.environ.get("PUM_FUZZ_CASES", "200")))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds per case")
    ap.add_argument("--memory", type=int, default=4096, help="address-space limit per case, MB (0: none)")
    ap.add_argument("--keep", help="copy the breaching inputs here")
    ap.add_argument("--case", type=int, help="print and run only this case")
    a = ap.parse_args()
    files = base_files()
    if a.case is not None:
        f, kind, data = make_case(a.seed, a.case, files)
        sys.stdout.write(f"base {os.path.relpath(f, SOURCE)}, {kind} mutation:\n")
        sys.stdout.buffer.write(data[:4000] + b"\n")
        r = check_case(a.pum, a.seed, a.case, files, a.timeout, a.memory, a.keep)
        print(json.dumps(r, indent=1))
        return 1 if r["breach"] else 0
    start = time.time()
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(check_case, a.pum, a.seed, k, files, a.timeout, a.memory, a.keep)
                   for k in range(a.cases)]
        for fut in concurrent.futures.as_completed(futures):
            r = fut.result()
            results.append(r)
            if r["breach"]:  # at once, so that a long run reports before it ends
                print(f"  BREACH case {r['case']} ({r['base']}, {r['kind']}): {r['breach']}", flush=True)
            if len(results) % 500 == 0:
                print(f"  {len(results)} cases done, {time.time() - start:.0f} s", flush=True)
    results.sort(key=lambda r: r["case"])
    counts = {}
    for r in results:
        key = "timeout" if r["timed_out"] else f"exit {r['rc']}"
        counts[key] = counts.get(key, 0) + 1
    breaches = [r for r in results if r["breach"]]
    print(f"fuzz: seed {a.seed}, {a.cases} cases in {time.time() - start:.0f} s: " +
          ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + f"; {len(breaches)} breaches")
    for r in results:
        if r["timed_out"]:
            print(f"  timeout: case {r['case']} ({r['base']}, {r['kind']}) > {a.timeout:g} s")
    for r in breaches:
        print(f"  BREACH case {r['case']} ({r['base']}, {r['kind']}): {r['breach']}; {' '.join(r['stderr'])[:300]}")
    if breaches:
        print(f"  reproduce: fuzz.py PUM --seed {a.seed} --case K")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
