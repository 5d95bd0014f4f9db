#!/usr/bin/env bash
# Installs the Debian packages tuner needs, and only those that are missing.
# Idempotent and non-interactive: a second run installs nothing and changes nothing.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libxsimd-dev libtbb-dev libboost-dev libboost-filesystem-dev
  nlohmann-json3-dev libcli11-dev
  libbenchmark-dev libgtest-dev
  libpagmo-dev python3 python3-scipy python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-sympy
  clang-14 libclang-rt-14-dev
  libopenmpi-dev openmpi-bin
  libzip-dev libpugixml-dev pkg-config
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
