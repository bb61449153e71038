#!/usr/bin/env bash
# hydrofrac quick start on Debian 12 (as root, or with sudo), idempotent:
#   ./quickstart.sh run [options]   install what is missing, build, run the default scene
#   ./quickstart.sh test            install what is missing, build, run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make pkg-config petsc-dev libeigen3-dev libhdf5-openmpi-dev libgmsh-dev gmsh
          libgtest-dev python3-h5py python3-numpy python3-matplotlib python3-meshio gnuplot-nox)
DEFAULT_SCENE=input/kgd.yaml

install_missing() {
  local missing=()
  for package in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && { echo "quickstart: all Debian packages present"; return; }
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  echo "quickstart: installing ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j "$(nproc)"
}

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # OpenMPI refuses root otherwise
command=${1:-run}
shift || true
case "$command" in
  run)
    install_missing
    build
    ./build/hydrofrac -scene "$DEFAULT_SCENE" "$@"
    echo "quickstart: results of $DEFAULT_SCENE are in output/kgd (open fields.xmf in ParaView; PNG plots beside it)"
    ;;
  test)
    install_missing
    build
    (cd build && ctest --output-on-failure -j "$(nproc)" "$@")
    ;;
  *)
    echo "usage: $0 run [hydrofrac options] | test [ctest options]" >&2
    exit 2
    ;;
esac
