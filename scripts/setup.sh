#!/usr/bin/env bash
# Installs every Debian package TFAD needs (as root, non-interactive, idempotent), then
# configures and builds the Release tree in build/. With --benchmarks also what the side-by-side
# benchmark against VTK needs (python3-vtk9, xvfb: scripts/benchmark-vtk.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ ninja-build pkg-config
  libinsighttoolkit5-dev libdcmtk-dev libgdcm-dev
  libopenexr-dev libglm-dev libpng-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  libcharls-dev libopenjp2-7-dev libopenjph-dev  # benchmarks only: the codecs TFAD is measured against
  dicom3tools                     # dciodvfy: the tests check written series against the CT IOD
  chromium fonts-dejavu-core      # a test renders the experiment's report headless and checks every figure
  libcurl4-openssl-dev            # reading a sidecar over HTTP(S)
  nginx-light openssl             # the remote-reading tests serve sidecars from a loopback nginx, also over HTTPS
  universal-ctags                 # a test measures the length of every function
)
if [[ "${1:-}" == "--benchmarks" ]]; then
  packages+=(python3-vtk9 xvfb xauth)  # the VTK side of scripts/benchmark-vtk.sh
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
