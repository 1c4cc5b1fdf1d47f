#!/usr/bin/env bash
# Dense random sharp features (the paper's Fig. 19 case), issue acceptance of the manual's section
# PennerNoisySpheres: noisy spheres of 20,480 and 81,920 faces at 1, 2, 4 and 8% radial noise, three
# seeds each, made by make_noisy_spheres (never committed), each mapped by penner_parameterize with
# its defaults (--features auto) through scripts/batch.py (one process per mesh: wall time and peak
# memory), then one table row per mesh from the tool's reports.
#
# usage: benchmark/Penner_parameterization/noisy_spheres.sh [OUT_DIR] [make_noisy_spheres options]
#   OUT_DIR (default out/noisy_spheres) receives the meshes, results.jsonl and table.md; a rerun
#   resumes (batch.py skips the meshes already in results.jsonl). The build goes to build-benchmark/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$root/out/noisy_spheres}"
[ "$#" -gt 0 ] && shift
build="$root/build-benchmark"
"$root/scripts/setup.sh" "$build" --target make_noisy_spheres -DCGAL_PENNER_BUILD_BENCHMARK=ON
cmake --build "$build" -j "$(nproc)" --target penner_parameterize
"$build/benchmark/Penner_parameterization/make_noisy_spheres" "$out" "$@" >/dev/null
python3 "$root/scripts/batch.py" "$out/list.txt" --tool "$build/src/penner_parameterize" --jobs 1 \
  --timeout 1800 --out "$out/results.jsonl"
python3 "$root/benchmark/Penner_parameterization/noisy_spheres_table.py" "$out/results.jsonl" | tee "$out/table.md"
