#!/usr/bin/env bash
# Installs every Debian package this project needs (build, tests, reference
# codes, report), skipping what is already installed. Debian 12, as root.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev libgtest-dev libgmock-dev libyaml-cpp-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  lammps liblammps-dev python3-lammps
  liggghts libliggghts-dev
  python3-numpy python3-pandas python3-matplotlib python3-yaml
  chromium fonts-dejavu-core
  clang-14 libfuzzer-14-dev libclang-rt-14-dev libomp-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
