#!/usr/bin/env bash
# Installs the Debian packages heed needs (only those missing), then configures and
# builds Release into build/. Sourced by demo.sh, test.sh and fuzz.sh; works from any directory.
# Those may set, before sourcing: HEED_EXTRA_PACKAGES (array, e.g. clang for the fuzzers),
# HEED_BUILD_DIR, HEED_BUILD_TYPE, HEED_CMAKE_ARGS (array) and HEED_BUILD_TARGETS (array;
# empty = everything).
set -euo pipefail
HEED_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export HEED_ROOT

HEED_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libgl-dev
  libopencv-dev opencv-data libeigen3-dev
  libzmq3-dev cppzmq-dev libprotobuf-dev protobuf-compiler libzstd-dev
  libcli11-dev nlohmann-json3-dev
  libfuzzylite-dev fuzzylite
  python3-skimage python-matplotlib-data
  xvfb xauth
  dpkg-dev file  # cpack -G DEB: dpkg-shlibdeps works out the package's dependencies
)
# Node.js runs the official MCAP reader in one test. A Node.js that did not come from
# Debian's packages (its own npm included) is used as it is; else Debian's is installed.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  HEED_PACKAGES+=(nodejs npm)
fi

HEED_PACKAGES+=(${HEED_EXTRA_PACKAGES[@]+"${HEED_EXTRA_PACKAGES[@]}"})

missing=()
for p in "${HEED_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "heed: installing missing packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${HEED_BUILD_DIR:-$HEED_ROOT/build}"
export BUILD_DIR
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/heed-ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$HEED_ROOT}"  # cache hits across checkouts at other paths
cmake -S "$HEED_ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="${HEED_BUILD_TYPE:-Release}" \
  -DHEED_SHARED_DATA="${HEED_SHARED_DATA:-$HEED_ROOT/../shared/data}" \
  ${HEED_CMAKE_ARGS[@]+"${HEED_CMAKE_ARGS[@]}"} >/dev/null
if [ -n "${HEED_BUILD_TARGETS[*]+x}" ] && [ ${#HEED_BUILD_TARGETS[@]} -gt 0 ]; then
  cmake --build "$BUILD_DIR" -j"$(nproc)" --target "${HEED_BUILD_TARGETS[@]}"
else
  cmake --build "$BUILD_DIR" -j"$(nproc)"
fi
