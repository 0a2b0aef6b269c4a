#!/usr/bin/env bash
# Installs what is missing, then configures and builds EMTrust in ./build (or $EMTRUST_BUILD_DIR).
# Where Slicer's sources are beside the clone ($EMTRUST_SLICER, default ../shared/slicer):
#  - with its application's sources (src/CTK): Slicer 5.2.2 and SlicerOpenIGTLink are built once
#    into their cache folder (scripts/build-slicer.sh, about 40 minutes with 2 cores; reused
#    afterwards), and EMTrust is configured as a Slicer extension against them: the loadable
#    module, Logic/MRML on Slicer's own MRML core, the tests inside Slicer;
#  - else with its MRML core only: that core is built once (its build.sh, about 10 minutes) and
#    Logic/MRML with its tests is built against it.
# Without either, they are left out, saying so.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
slicer=${EMTRUST_SLICER:-$root/../shared/slicer}

"$root/scripts/install-deps.sh"
extra=()
if [ -d "$slicer/src/CTK" ]; then
  echo "build: Slicer's application from $slicer/src (built once, then reused)" >&2
  app=$(EMTRUST_SLICER=$slicer "$root/scripts/build-slicer.sh")
  extra=(-DSlicer_DIR="$app/Slicer-build" -DCTKAppLauncher_DIR="$app/CTKAppLauncher-build"
         -DSlicerOpenIGTLink_DIR="$app/SlicerOpenIGTLink-build/inner-build")
elif [ -x "$slicer/build.sh" ]; then
  echo "build: Slicer's MRML core from $slicer (built once, then reused)" >&2
  extra=(-DSlicerMRMLCore_DIR="$(EMTRUST_JOBS=${EMTRUST_JOBS:-2} "$slicer/build.sh")")
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}" "$@"
elif [ ${#extra[@]} -gt 0 ]; then
  first=${extra[0]#-D}  # NAME=VALUE, cached as NAME:PATH=VALUE
  grep -qxF "${first%%=*}:PATH=${first#*=}" "$build/CMakeCache.txt" \
    || cmake "$build" "${extra[@]}" >/dev/null
fi
cmake --build "$build" --parallel "${EMTRUST_JOBS:-2}"
