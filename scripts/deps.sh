#!/bin/bash
# Installs alta's build and test dependencies from Debian 12 packages.
# Skips apt entirely when every package is already installed.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libceres-dev libnlopt-dev libnlopt-cxx-dev coinor-libipopt-dev coinor-libclp-dev libcgal-dev libflann-dev liblz4-dev
  libopenexr-dev libpng-dev libcapnp-dev capnproto libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 time hyperfine bsdutils groff-base man-db glslang-tools octave clang-format
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
