#!/bin/bash
# Two pum binaries alternated on bench/dependencies cases, two rounds each: the process's CPU
# seconds and result.json's stage timings, screen, removed count and κ per run (docs/benchmarks.md,
# "Dependency detection against the solve").
#   scripts/bench-dependencies.sh BEFORE/pum AFTER/pum CASE...    (CASE: a bench/dependencies/*.json name)
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 BEFORE_PUM AFTER_PUM CASE..." >&2; exit 2; }
before=$1 after=$2; shift 2
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for c in "$@"; do
  for round in 1 2; do
    for tag in before after; do
      bin=$before; [ $tag = after ] && bin=$after
      /usr/bin/time -f "%U %S" -o "$work/time" "$bin" run "$here/bench/dependencies/$c.json" --out "$work/$tag" \
        --threads 1 >/dev/null 2>&1
      python3 - "$c" "$tag" "$(awk '{print $1 + $2}' "$work/time")" "$work/$tag/result.json" <<'PY'
import json, sys
case, tag, cpu, path = sys.argv[1:]
r = json.load(open(path))
t, d = r["timings"], r.get("dependencies", {})
print(f"{case:14s} {tag:6s} dofs {r['dofs']:6d} cpu {float(cpu):7.2f} pu_eval {t.get('pu_eval', 0):6.3f} "
      f"assembly {t.get('assembly', 0):6.3f} dependencies {t.get('dependencies', 0):7.3f} solve {t.get('solve', 0):6.3f} "
      f"condition {t.get('condition', 0):6.3f} screen {d.get('screen')} removed {d.get('removed')} "
      f"energy {r['errors'].get('energy')} kappa {r.get('condition')}")
PY
    done
  done
done
