#!/usr/bin/env bash
# How the cost grows with the face count (manual, section PennerScale): CGAL's fandisk_large (31,682
# faces, with features) and bunny00 (75,408 faces, mapped without features) cut four-to-one by midpoint
# subdivision up to 506,912 and 1,206,528 faces by make_subdivided_meshes (never committed), each
# mapped by penner_parameterize with its defaults (bunny00 with --features none) through
# scripts/batch.py, one process per mesh, one at a time, so that the wall time and the peak memory are
# the run's own; then the tables of scale_table.py: per mesh, and per stage the seconds and the peak
# memory at its end (the report's timings and peak_memory_mb).
#
# usage: benchmark/Penner_parameterization/scale.sh [OUT_DIR] [--levels 0,1,2]
#   OUT_DIR (default out/scale) receives the meshes, results.jsonl and table.md; a rerun resumes
#   (batch.py skips the meshes already in results.jsonl). The build goes to build-benchmark/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$root/out/scale}"
[ "$#" -gt 0 ] && shift
build="$root/build-benchmark"
"$root/scripts/setup.sh" "$build" --target make_subdivided_meshes -DCGAL_PENNER_BUILD_BENCHMARK=ON
cmake --build "$build" -j "$(nproc)" --target penner_parameterize
make="$build/benchmark/Penner_parameterization/make_subdivided_meshes"
"$make" "$out/features" --meshes meshes/fandisk_large.off "$@" >/dev/null
"$make" "$out/feature_free" --meshes meshes/bunny00.off "$@" >/dev/null
# the largest runs need a few GB: the cap is the machine's, not batch.py's 8 GB default
batch=(python3 "$root/scripts/batch.py" --tool "$build/src/penner_parameterize" --jobs 1 --timeout 3600 --memory 0
       --out "$out/results.jsonl")
"${batch[@]}" "$out/features/list.txt"
"${batch[@]}" "$out/feature_free/list.txt" -- --features none
python3 "$root/benchmark/Penner_parameterization/scale_table.py" "$out/results.jsonl" | tee "$out/table.md"
