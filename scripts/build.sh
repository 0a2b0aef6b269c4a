#!/usr/bin/env bash
# Installs what is missing, then configures and builds EMTrust in ./build (or $EMTRUST_BUILD_DIR).
# Where Slicer's sources are beside the clone ($EMTRUST_SLICER, default ../shared/slicer):
#  - once Slicer 5.2.2's application has been built into its cache folder (scripts/build-slicer.sh,
#    about 62 minutes cold with 2 cores: too long for CI's limit beside the rest, so it is never
#    started from here unless EMTRUST_BUILD_SLICER=1; scripts/slicer.sh, slicer-demo.sh and
#    test-slicer.sh start it), EMTrust is configured as a Slicer extension against it: the
#    loadable module, Logic/MRML on Slicer's own MRML core, the tests inside Slicer;
#  - else with its MRML core: that core is built once (its build.sh, about 10 minutes) and
#    Logic/MRML with its tests is built against it.
# Without either, they are left out, saying so.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
slicer=${EMTRUST_SLICER:-$root/../shared/slicer}

"$root/scripts/install-deps.sh"
extra=()
if [ -d "$slicer/src/CTK" ] && { [ "${EMTRUST_BUILD_SLICER:-0}" = 1 ] ||
  EMTRUST_SLICER=$slicer "$root/scripts/build-slicer.sh" --built; }; then
  echo "build: Slicer's application from $slicer/src (built once, then reused)" >&2
  app=$(EMTRUST_SLICER=$slicer "$root/scripts/build-slicer.sh")
  extra=(-DSlicer_DIR="$app/Slicer-build" -DCTKAppLauncher_DIR="$app/CTKAppLauncher-build"
         -DSlicerOpenIGTLink_DIR="$app/SlicerOpenIGTLink-build/inner-build")
elif [ -x "$slicer/build.sh" ]; then
  [ ! -d "$slicer/src/CTK" ] || echo "build: Slicer's application is not built yet:" \
    "scripts/build-slicer.sh builds it (then build.sh uses it); Logic/MRML on the MRML core" >&2
  echo "build: Slicer's MRML core from $slicer (built once, then reused)" >&2
  extra=(-DSlicerMRMLCore_DIR="$(EMTRUST_JOBS=${EMTRUST_JOBS:-2} "$slicer/build.sh")")
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}" "$@"
elif [ ${#extra[@]} -gt 0 ]; then
  first=${extra[0]#-D}  # NAME=VALUE, cached as NAME:TYPE=VALUE
  if ! grep -qx "${first%%=*}:[A-Z]*=${first#*=}" "$build/CMakeCache.txt"; then
    # Another setup than the one it was configured for (the MRML core, then Slicer's
    # application, or back): their cached packages (Teem_DIR, ...) clash, so start afresh.
    echo "build: $build was configured for another Slicer setup; configuring it afresh" >&2
    cmake --fresh -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "${extra[@]}" "$@" >/dev/null
  fi
fi
cmake --build "$build" --parallel "${EMTRUST_JOBS:-2}"
