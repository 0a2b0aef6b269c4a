#!/usr/bin/env bash
# Installs what is missing, then configures and builds EMTrust in ./build (or $EMTRUST_BUILD_DIR).
# Where Slicer's MRML core is beside the clone ($EMTRUST_SLICER, default ../shared/slicer), it is
# built once into its cache folder (its build.sh, about 10 minutes with 2 cores) and Logic/MRML
# with its tests is built against it; without it they are left out, saying so.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
slicer=${EMTRUST_SLICER:-$root/../shared/slicer}

"$root/scripts/install-deps.sh"
mrml=()
if [ -x "$slicer/build.sh" ]; then
  echo "build: Slicer's MRML core from $slicer (built once, then reused)" >&2
  mrml=(-DSlicerMRMLCore_DIR="$(EMTRUST_JOBS=${EMTRUST_JOBS:-2} "$slicer/build.sh")")
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${mrml[@]}" "$@"
elif [ ${#mrml[@]} -gt 0 ] && ! grep -qxF "SlicerMRMLCore_DIR:PATH=${mrml[0]#*=}" "$build/CMakeCache.txt"; then
  cmake "$build" "${mrml[@]}" >/dev/null
fi
cmake --build "$build" --parallel "${EMTRUST_JOBS:-2}"
