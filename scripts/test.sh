#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every CTest test.
# Real PLUS recordings are read from $EMTRUST_PLUS_DATA (default ../shared/data/plus);
# tests that need them skip, saying so, when they are absent.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}

"$root/scripts/build.sh"
cd "$build"
ctest --output-on-failure --parallel "${EMTRUST_JOBS:-2}" "$@"
