#!/usr/bin/env bash
# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Installs the Debian 12 packages this project needs, if any is missing:
#   as root     runs apt-get update and apt-get install for the missing ones;
#   otherwise   prints the exact apt-get command and exits with status 1.
# Prints one line and exits 0 when everything is there (no network needed then).

set -euo pipefail

packages=(
  cmake             # build system (>= 3.18)
  make
  g++               # compiler, with GCC's OpenMP runtime (libgomp)
  libcgal-dev       # CGAL 5.5, header-only
  libboost-dev      # Boost (graph, property maps, concept checks)
  libeigen3-dev     # Eigen (CGAL::Eigen3_support)
  libgmp-dev        # number types CGAL's kernels link with
  libmpfr-dev
  libcgal-demo      # CGAL's data set: /usr/share/doc/libcgal-dev/data.tar.gz (real meshes)
  libgtest-dev      # GoogleTest
  libopenmesh-dev   # OpenMesh, to test the package through CGAL's OpenMesh graph adaptor
  assimp-testmodels # more real-world mesh files (OBJ, PLY, STL, OFF) for the corpus run
  doxygen           # the documentation (and its test)
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  if [ "$status" != "install ok installed" ]; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} required Debian packages are installed"
  exit 0
fi

command="apt-get install -y --no-install-recommends ${missing[*]}"
echo "install_dependencies: missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install_dependencies: not root, so nothing was installed. Run as root:" >&2
  echo "  apt-get update && $command" >&2
  echo "(or prefix both commands with sudo), then run this script again." >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update
# shellcheck disable=SC2086
apt-get install -y --no-install-recommends "${missing[@]}"

still_missing=()
for package in "${missing[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || still_missing+=("$package")
done
if [ ${#still_missing[@]} -ne 0 ]; then
  echo "install_dependencies: could not install: ${still_missing[*]}" >&2
  exit 1
fi
echo "install_dependencies: installed ${missing[*]}"
