#!/usr/bin/env bash
# Set-up from nothing, idempotent: installs the missing Debian packages, fetches and verifies the
# sample data, configures and builds into build/. Safe to run again; it only does what is missing.
#   scripts/setup.sh                    the core (what `pcsd denoise` needs)
#   scripts/setup.sh --with-baselines   also PCL, CGAL (optional baselines) and matplotlib (figures)
#   scripts/setup.sh --with-sanitizers  also clang and its sanitizer/libFuzzer runtimes (scripts/sanitize.sh)
#   scripts/setup.sh --with-python      also the Python module (build/python) and what its tests need
#   scripts/setup.sh --with-mpi         also OpenMPI: `mpirun -np N build/pcsd denoise … --tile-size L`
set -euo pipefail
cd "$(dirname "$0")/.."

baselines=0 sanitizers=0 python=0 mpi=0
for a in "$@"; do
  case $a in
    --with-baselines) baselines=1 ;;
    --with-sanitizers) sanitizers=1 ;;
    --with-python) python=1 ;;
    --with-mpi) mpi=1 ;;
    *) echo "setup: unknown option $a" >&2; exit 2 ;;
  esac
done

packages=(cmake ninja-build g++ ccache libeigen3-dev libspectra-dev libnanoflann-dev libceres-dev
          libsuitesparse-dev libyaml-cpp-dev libfmt-dev catch2 libbenchmark-dev libcli11-dev nlohmann-json3-dev)
((baselines)) && packages+=(libpcl-dev libcgal-dev libtbb-dev python3-matplotlib python3-numpy time)
((sanitizers)) && packages+=(clang libclang-rt-14-dev)
((python)) && packages+=(pybind11-dev python3-dev python3-numpy python3-pytest)
((mpi)) && packages+=(libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  echo "setup: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

scripts/fetch-data.sh

options=()
command -v ccache >/dev/null && options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
((baselines)) && options+=(-DPCSD_WITH_PCL=ON -DPCSD_WITH_CGAL=ON)
# Debian's interpreter, which has python3-numpy and python3-pytest (not whatever python3 comes first on PATH).
((python)) && options+=(-DPCSD_WITH_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3)
((mpi)) && options+=(-DPCSD_WITH_MPI=ON)
# Configure when there is no build yet, or when the build lacks a part that is asked for.
if [ ! -f build/CMakeCache.txt ] ||
   { ((baselines)) && ! grep -q '^PCSD_WITH_CGAL:BOOL=ON' build/CMakeCache.txt; } ||
   { ((python)) && ! grep -q '^PCSD_WITH_PYTHON:BOOL=ON' build/CMakeCache.txt; } ||
   { ((mpi)) && ! grep -q '^PCSD_WITH_MPI:BOOL=ON' build/CMakeCache.txt; }; then
  cmake -S . -B build -G Ninja "${options[@]}" >/dev/null
fi
cmake --build build
