#!/usr/bin/env bash
# Installs every Debian 12 package EMTrust needs to build, test and run.
# Idempotent: asks apt only for what is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang libclang-rt-14-dev clang-format
  libeigen3-dev libceres-dev
  libopencv-dev
  libinsighttoolkit5-dev libgdcm-tools
  libvtk9-dev libvtk9-qt-dev qtbase5-dev
  libopenigtlink-dev openigtlink-examples
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinyxml2-dev libcli11-dev
  xvfb xauth x11-apps imagemagick
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
