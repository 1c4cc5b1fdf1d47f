#!/usr/bin/env bash
# Shared set-up for demo.sh and test.sh: installs the Debian packages the build needs (as root, only
# when missing), unpacks CGAL's data set into data/, configures and builds into a build folder.
# Usage: scripts/setup.sh BUILD_DIR [--target NAME] [extra cmake arguments...]
#   --target NAME builds that target only (demo.sh: the tool), else everything is built.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$1"; shift
targets=()
if [ "${1:-}" = "--target" ]; then
  targets=(--target "$2")
  shift 2
fi

packages=(g++ cmake make libcgal-dev libcgal-demo libeigen3-dev libboost-dev libboost-graph-dev
          libgmp-dev libmpfr-dev libsuitesparse-dev liblemon-dev libgtest-dev nlohmann-json3-dev
          libcli11-dev python3 python3-numpy python3-matplotlib python3-dev pybind11-dev python3-pytest doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: error: these packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# CGAL's data set ships inside libcgal-demo as a tarball; unpack it once.
data_tar=/usr/share/doc/libcgal-dev/data.tar.gz
if [ ! -f "$root/data/meshes/fandisk.off" ]; then
  [ -f "$data_tar" ] || { echo "setup: error: $data_tar not found (package libcgal-demo)" >&2; exit 1; }
  echo "setup: unpacking CGAL's data set into $root/data"
  tar -xzf "$data_tar" -C "$root"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log" >&2; echo "setup: error: cmake configure failed" >&2; exit 1; }
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
