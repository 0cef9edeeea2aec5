#!/usr/bin/env bash
# Installs what libtorsion needs on Debian 12 (as root, or with sudo) — only what is missing.
# --clang adds what a clang-14 build needs (the fuzzing stage of .ci/run builds with it):
# libomp, because Debian's SUNDIALS package config asks for OpenMP, which GCC brings along and
# clang does not; clang's runtime libraries for libFuzzer and the sanitizers.
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev libceres-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libboost-dev
          nlohmann-json3-dev libsundials-dev gnuplot-nox fonts-dejavu-core python3
          python3-yaml python3-jsonschema python3-dev pybind11-dev python3-numpy
          python3-pytest python3-scipy python3-matplotlib libopenmpi-dev openmpi-bin
          libnlopt-dev libnlopt-cxx-dev doxygen)
for arg in "$@"; do
  case "$arg" in
    --clang) packages+=(clang-14 libomp-14-dev libclang-rt-14-dev) ;;
    *) echo "setup-debian.sh: unknown option '$arg' (known: --clang)" >&2; exit 2 ;;
  esac
done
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
