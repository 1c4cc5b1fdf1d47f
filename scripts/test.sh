#!/usr/bin/env bash
# Builds the package and runs the whole test suite through ctest.
# Usage: scripts/test.sh [--sanitize]   (--sanitize: AddressSanitizer + UBSan build in build-sanitize/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "${1:-}" = "--sanitize" ]; then
  build="$root/build-sanitize"
  ctest_filter=(-LE large) # the whole-mesh pipelines run in the Release suite
  "$root/scripts/setup.sh" "$build" -DCGAL_PENNER_SANITIZE=ON -DCGAL_PENNER_BUILD_EXAMPLES=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  build="$root/build"
  ctest_filter=()
  "$root/scripts/setup.sh" "$build"
fi
cd "$build"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "${ctest_filter[@]}"
