#!/usr/bin/env bash
# Installs dependencies, builds pum and runs the whole test suite:
#   1. Release build: every test (quick and [slow]) and the problems/ smoke runs;
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build: the quick unit tests (the fuzzer with
#      60 cases instead of 200: a sanitized pum run is ~5× slower, and CI has 35 minutes).
#      -g1 (line tables only) keeps file:line in the sanitizers' stack traces and compiles about a
#      third faster than -g, which matters most in the CGAL translation units. UBSan runs without
#      its vptr, alignment and null checks (CMakeLists.txt says why): another ~30 % of the time.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DPUM_SANITIZE=ON -DPUM_BENCHMARKS=OFF -DPUM_FUZZ_CASES=60 \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" >/dev/null
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L quick
