#!/usr/bin/env bash
# Set-up from nothing, idempotent: installs the missing Debian packages, fetches and verifies the
# sample data, configures and builds into build/. Safe to run again; it only does what is missing.
#   scripts/setup.sh                    the core (what `pcsd denoise` needs)
#   scripts/setup.sh --with-baselines   also PCL, CGAL (optional baselines) and matplotlib (figures)
#   scripts/setup.sh --with-sanitizers  also clang and its sanitizer/libFuzzer runtimes (scripts/sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

baselines=0 sanitizers=0
for a in "$@"; do
  case $a in
    --with-baselines) baselines=1 ;;
    --with-sanitizers) sanitizers=1 ;;
    *) echo "setup: unknown option $a" >&2; exit 2 ;;
  esac
done

packages=(cmake ninja-build g++ ccache libeigen3-dev libspectra-dev libnanoflann-dev libceres-dev
          libsuitesparse-dev libyaml-cpp-dev libfmt-dev catch2 libbenchmark-dev libcli11-dev nlohmann-json3-dev)
((baselines)) && packages+=(libpcl-dev libcgal-dev libtbb-dev python3-matplotlib python3-numpy time)
((sanitizers)) && packages+=(clang libclang-rt-14-dev)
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
# Configure when there is no build yet, or when the baselines are asked for and the build lacks them.
if [ ! -f build/CMakeCache.txt ] || { ((baselines)) && ! grep -q '^PCSD_WITH_CGAL:BOOL=ON' build/CMakeCache.txt; }; then
  cmake -S . -B build -G Ninja "${options[@]}" >/dev/null
fi
cmake --build build
