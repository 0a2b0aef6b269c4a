#!/usr/bin/env bash
# Installs every Debian 12 package EMTrust needs to build, test and run.
# Idempotent: asks apt only for what is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang libclang-rt-14-dev clang-format  # libFuzzer, sanitizers, formatting
  libeigen3-dev libceres-dev             # Logic/Core
  zlib1g-dev libtinyxml2-dev             # Logic/IO: sequence-file payloads, PLUS XML
  libcli11-dev                           # the emtrust command line
  libopenigtlink-dev openigtlink-examples  # Logic/IGTL, and its real-peer test
  libopencv-dev                          # vision, camera calibration, report images
  nlohmann-json3-dev                     # JSON of the bridge's status, read by `emtrust report`
  libinsighttoolkit5-dev libgdcm-tools   # ITK's readers, as Slicer's, read our files (test)
  libgtest-dev libgmock-dev libbenchmark-dev
  qtbase5-dev libvtk9-qt-dev             # Widgets/, EMTrustHost (Qt5 widgets, VTK 9 views)
  xvfb xauth libgl1-mesa-dri             # the host's tests: a virtual display, Mesa's software GL
  libvtk9-dev libteem-dev libarchive-dev # Slicer's MRML core (../shared/slicer) for Logic/MRML
  chromium                               # renders report.html headless in the evaluate test
  qttools5-dev libqt5svg5-dev libqt5xmlpatterns5-dev libqt5x11extras5-dev qtmultimedia5-dev
  rapidjson-dev libfftw3-dev libjsoncpp-dev libcurl4-openssl-dev ccache
                                         # Slicer's application, CTK, SlicerOpenIGTLink (build-slicer.sh)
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
