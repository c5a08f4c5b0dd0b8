#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), then configures and builds.
# Usage: bash scripts/setup.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"
PKGS="g++ cmake libcgal-dev libcgal-demo libeigen3-dev libboost-dev libtbb-dev libsuitesparse-dev \
libgtest-dev libgmock-dev libbenchmark-dev libpng-dev doxygen libjs-mathjax libopenblas0-pthread python3"
# libopenblas0-pthread: CHOLMOD's supernodal factorization runs in BLAS; with OpenBLAS it is
# 2x faster than Eigen's simplicial LDLT on 90k triangles (reference BLAS: slower than LDLT).
# libjs-mathjax: the formulas of the Doxygen manual (target ssp_doc) without internet access.
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing$missing"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j2
