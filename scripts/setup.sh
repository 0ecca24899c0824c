#!/usr/bin/env bash
# Installs the Debian packages hybridbench needs to build, test, benchmark and plot.
# Does nothing when every package is already installed; otherwise runs apt-get update first.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libfcl-dev libccd-dev libompl-dev ompl-demos
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libassimp-dev   # 3-D map meshes (OBJ, STL)
  libssl-dev
  python3-matplotlib python3-numpy sqlite3
  slurm-wlm munge
  clang-14 libclang-rt-14-dev libfuzzer-14-dev llvm-14 lld-14   # CI's sanitizer + fuzzing build
  clang-format-14   # CI's format check (scripts/format_check.sh)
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
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
