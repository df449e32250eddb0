#!/usr/bin/env bash
# Times bench/mls_threads.json with 1 and 2 threads (best of 3 each) and prints pu_eval, assembly,
# post and their sum; the figures in docs/benchmarks.md come from this script.
set -euo pipefail
cd "$(dirname "$0")/.."
pum=${PUM:-build/drivers/pum}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for threads in 1 2; do
  for rep in 1 2 3; do
    "$pum" run bench/mls_threads.json --threads "$threads" --out "$out/t$threads-$rep" >/dev/null
  done
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys, glob
out = sys.argv[1]
best = {}
for threads in (1, 2):
    runs = [json.load(open(f)) for f in glob.glob(f"{out}/t{threads}-*/result.json")]
    t = min(runs, key=lambda r: r["timings"]["pu_eval"] + r["timings"]["assembly"] + r["timings"]["post"])["timings"]
    best[threads] = t
    print(f"threads={threads}: pu_eval {t['pu_eval']:.2f} s, assembly {t['assembly']:.2f} s, post {t['post']:.2f} s, "
          f"sum {t['pu_eval'] + t['assembly'] + t['post']:.2f} s, total {t['total']:.2f} s")
s = lambda t: t["pu_eval"] + t["assembly"] + t["post"]
print(f"speed-up of assembly + post: {s(best[1]) / s(best[2]):.2f}x")
PY
