#!/usr/bin/env bash
# The tests inside the real 3D Slicer (CTest label SlicerApp), with what they need built first:
# Slicer 5.2.2's application and SlicerOpenIGTLink (scripts/build-slicer.sh: about 62 minutes
# cold with 2 cores, once; reused afterwards), then EMTrust as a Slicer extension against them
# (scripts/build.sh). CI's `scripts/test.sh` runs these tests too once that build is there, but
# never starts it: with it, a cold CI run would pass its time limit.
# Arguments go to ctest (e.g. -R SlicerRun); without any, every SlicerApp test runs.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}

"$root/scripts/install-deps.sh"
"$root/scripts/build-slicer.sh" >/dev/null
"$root/scripts/build.sh"
cd "$build"
[ $# -gt 0 ] || set -- -L SlicerApp
ctest --output-on-failure "$@"
