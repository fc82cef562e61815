#!/usr/bin/env bash
# Installs Keelson's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are left alone; safe to run again.
# Usage (as root): packaging/install-dependencies.sh [--with-openfoam]
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev            # dense/sparse linear algebra (solver)
  libomp-dev               # OpenMP headers for clang builds (gcc ships its own)
  nlohmann-json3-dev       # case files (io)
  libvalijson-dev          # JSON Schema validation of case files (io)
  libassimp-dev            # geometry import (io)
  libvtk9-dev              # data model, VTU/PVD writers, scene (io)
  libvtk9-qt-dev           # QVTKOpenGLNativeWidget (gui)
  libosmesa6-dev           # off-screen rendering in keelson-batch (io)
  libglew-dev              # VTK 9.1's OpenGL loader, linked by the headless renderer
  qtbase5-dev qttools5-dev-tools libqt5opengl5-dev libqt5svg5-dev
  libqcustomplot-dev       # live plots (gui)
  libgtest-dev libgmock-dev  # unit tests
  xvfb xauth               # GUI tests in a real window without a display
  fonts-dejavu-core        # the font of figures and image-test baselines
  zlib1g-dev
)
if [[ "${1:-}" == "--with-openfoam" ]]; then
  packages+=(openfoam openfoam-examples)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if (( ${#missing[@]} == 0 )); then
  echo "keelson: all ${#packages[@]} Debian packages already installed" >&2
  exit 0
fi

echo "keelson: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "keelson: dependencies installed" >&2
