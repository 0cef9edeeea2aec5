#!/usr/bin/env bash
# Installs what libtorsion needs on Debian 12 (as root, or with sudo) — only what is missing.
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev libceres-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libboost-dev
          nlohmann-json3-dev libsundials-dev gnuplot-nox fonts-dejavu-core python3
          python3-yaml python3-jsonschema python3-dev pybind11-dev python3-numpy
          python3-pytest python3-scipy python3-matplotlib libopenmpi-dev openmpi-bin
          libnlopt-dev libnlopt-cxx-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
