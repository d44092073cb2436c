#!/usr/bin/env bash
# Fetches CGAL's sample meshes and point sets from Debian's libcgal-demo package (downloaded, not
# installed) into data/, and verifies the checksums of the files the tests and docs use.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ -d data/meshes ] && sha256sum --quiet --status -c scripts/data.sha256 2>/dev/null; then
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"  # apt-get download drops privileges to _apt when it can write here
echo "fetch-data: downloading libcgal-demo" >&2
if ! (cd "$tmp" && apt-get download -qq libcgal-demo 2>/dev/null); then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  (cd "$tmp" && apt-get download -qq libcgal-demo)
fi
dpkg -x "$tmp"/libcgal-demo_*.deb "$tmp/pkg"
tar -xzf "$tmp/pkg/usr/share/doc/libcgal-dev/data.tar.gz" -C "$tmp" --wildcards 'data/meshes/*.off' 'data/points_3/*'
mkdir -p data/meshes data/points_3
cp "$tmp"/data/meshes/*.off data/meshes/
cp "$tmp"/data/points_3/* data/points_3/
sha256sum --quiet -c scripts/data.sha256
echo "fetch-data: $(ls data/meshes | wc -l) meshes and $(ls data/points_3 | wc -l) point sets in data/" >&2
