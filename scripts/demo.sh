#!/usr/bin/env bash
# Builds the package (Release) and runs penner_parameterize on CGAL's fandisk: once with its sharp
# features (the feature-aligned map: hard features on iso-lines) and once without them (a seamless
# map that ignores the features), then draws the uv layout and a checkerboard rendering of the first,
# and takes the first on to its quad mesh, with a picture.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# only the tool is built: the tests and examples are scripts/test.sh's
"$root/scripts/setup.sh" "$root/build" --target penner_parameterize
mkdir -p "$root/out"
"$root/build/src/penner_parameterize" "$root/data/meshes/fandisk.off" \
  -o "$root/out/fandisk.obj" --misaligned "$root/out/fandisk_misaligned.txt" --report "$root/out/fandisk.json" "$@"
"$root/build/src/penner_parameterize" "$root/data/meshes/fandisk.off" --features none \
  -o "$root/out/fandisk_uv.obj" --face-map "$root/out/fandisk_uv.faces" --report "$root/out/fandisk_uv.json" "$@"
# the quad mesh (with the quad stage; a build without LEMON has no --quads)
if "$root/build/src/penner_parameterize" --help | grep -q -- "--quads"; then
  "$root/build/src/penner_parameterize" "$root/data/meshes/fandisk.off" --quads \
    -o "$root/out/fandisk_quads.obj" --report "$root/out/fandisk_quads.json" "$@"
  python3 "$root/scripts/pictures.py" quads "$root/out/fandisk_quads.obj" "$root/out/fandisk_quads.png"
  echo "demo: quad mesh in $root/out/fandisk_quads.obj (report $root/out/fandisk_quads.json, picture $root/out/fandisk_quads.png)"
fi
# pictures of the feature-aligned map (scripts/pictures.py; PNG with Debian's python3-matplotlib)
python3 "$root/scripts/pictures.py" layout "$root/out/fandisk.obj" "$root/out/fandisk_layout.svg" \
  --misaligned "$root/out/fandisk_misaligned.txt"
python3 "$root/scripts/pictures.py" layout "$root/out/fandisk.obj" "$root/out/fandisk_layout.png" \
  --misaligned "$root/out/fandisk_misaligned.txt"
python3 "$root/scripts/pictures.py" checker "$root/out/fandisk.obj" "$root/out/fandisk_checker.png"
echo "demo: feature-aligned uv map in $root/out/fandisk.obj, aligned features as 'l' lines (report $root/out/fandisk.json);"
echo "demo: seamless uv map in $root/out/fandisk_uv.obj (report $root/out/fandisk_uv.json)"
echo "demo: pictures in $root/out/fandisk_layout.svg, fandisk_layout.png and fandisk_checker.png"
