#!/usr/bin/env bash
# Builds the package (Release) and runs penner_parameterize on CGAL's fandisk.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build"
mkdir -p "$root/out"
"$root/build/src/penner_parameterize" "$root/data/meshes/fandisk.off" \
  -o "$root/out/fandisk.obj" --report "$root/out/fandisk.json" "$@"
echo "demo: output written to $root/out/fandisk.obj, report to $root/out/fandisk.json"
