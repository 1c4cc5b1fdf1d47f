#!/usr/bin/env bash
# Runs each libFuzzer target of test/fuzz (mesh reader, feature-edge, cones and field files) for SECONDS
# (default 60) with AddressSanitizer and UBSan, starting from the committed corpus. A crash, a
# sanitizer report or an escaping exception stops the run with a non-zero status and leaves the input
# in build-fuzz/findings/; add it to test/fuzz/corpus/<target>/ as a regression once fixed. New
# corpus entries go to build-fuzz/corpus/, never into the repository. Installs clang and libFuzzer
# (Debian: clang, libclang-rt-14-dev) when missing, as root.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$root/build-fuzz"

missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "fuzz: installing missing Debian packages: ${missing[*]}"
  [ "$(id -u)" -eq 0 ] || { echo "fuzz: error: installing ${missing[*]} needs root" >&2; exit 1; }
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# the other packages and CGAL's data set come from the usual set-up (its build is not used here)
targets=(mesh_reader feature_file cones_file field_file)
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCGAL_PENNER_LIBFUZZER=ON -DCGAL_PENNER_BUILD_EXAMPLES=OFF >"$build.configure.log" 2>&1 \
  || { cat "$build.configure.log" >&2; echo "fuzz: error: cmake configure failed" >&2; exit 1; }
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target penner_fuzz

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$build/findings"
# one target per core at a time: each libFuzzer process is single-threaded
jobs="$(nproc 2>/dev/null || echo 2)"
run_target() {
  local t="$1" work="$build/corpus/$1" log="$build/fuzz_$1.log"
  mkdir -p "$work"
  if PENNER_FUZZ_TARGET="$t" "$build/test/fuzz/penner_fuzz" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
       -artifact_prefix="$build/findings/$t-" "$work" "$root/test/fuzz/corpus/$t" >"$log" 2>&1; then
    echo 0 >"$build/fuzz_$t.status"
  else
    echo 1 >"$build/fuzz_$t.status"
  fi
}
echo "== fuzz ${targets[*]}: $seconds s each, $jobs at a time"
running=0
for t in "${targets[@]}"; do
  rm -f "$build/fuzz_$t.status"
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait || true
status=0
for t in "${targets[@]}"; do
  log="$build/fuzz_$t.log"
  if [ "$(cat "$build/fuzz_$t.status" 2>/dev/null || echo 1)" = 0 ]; then
    # libFuzzer's last line: 'Done N runs in S second(s)'
    echo "fuzz $t: $(grep -E "^Done [0-9]+ runs" "$log" | tail -n 1 || tail -n 1 "$log")"
  else
    echo "fuzz: target $t found a problem (input in $build/findings/):" >&2
    tail -n 40 "$log" >&2
    status=1
  fi
done
exit "$status"
