#!/usr/bin/env bash
# Installs dependencies, builds pum and runs the bundled default problem (problems/default.json),
# writing out/default/result.json and out/default/solution.vtu.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target pum
./build/drivers/pum run problems/default.json --out out/default
