#!/usr/bin/env bash
# Fetch LAMMPS 4Feb2025 (Debian source package lammps 20250204+dfsg.1-2, suite trixie) into DIR.
# The deb-src entry is built from the URIs: of the Debian entry already in apt's sources list.
# Only the .orig tarball counts (its sha256 is checked by CMake); the .dsc may 404.
set -euo pipefail
dir=${1:?usage: fetch_lammps.sh DIR}
tarball=lammps_20250204+dfsg.1.orig.tar.xz
mkdir -p "$dir"
[ -f "$dir/$tarball" ] && exit 0
uri=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
[ -n "$uri" ] || uri=$(awk '$1=="deb"{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
[ -n "$uri" ] || { echo "fetch_lammps.sh: no Debian entry found in apt's sources list" >&2; exit 1; }
src=/etc/apt/sources.list.d/cdsph-lammps-src.sources
if [ ! -f "$src" ]; then
  printf 'Types: deb-src\nURIs: %s\nSuites: trixie\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$uri" > "$src"
  apt-get update -qq -o Dir::Etc::sourcelist="$src" -o Dir::Etc::sourceparts=- -o APT::Get::List-Cleanup=0 || true
fi
cd "$dir"
apt-get source --download-only lammps=20250204+dfsg.1-2 || true   # the .dsc may 404; the tarball is what counts
[ -f "$tarball" ] || { echo "fetch_lammps.sh: $tarball did not arrive" >&2; exit 1; }
