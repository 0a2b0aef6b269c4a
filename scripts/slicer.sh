#!/usr/bin/env bash
# Starts the real 3D Slicer 5.2.2 built by scripts/build-slicer.sh (building it, and EMTrust's
# extension, first when absent), with EMTrust's and SlicerOpenIGTLink's modules on its module
# path. Arguments go to Slicer (e.g. a scene.mrml to load, --no-splash). Under Xvfb when there is
# no display. Slicer keeps its settings where it always does: Slicer.ini in $HOME/.config/NA-MIC,
# its revision settings and extensions in its application folder (scripts/slicer-env.sh,
# slicer_home; EMTRUST_SLICER_HOME for one of one's own); extensions installed there
# (scripts/slicer-install-extension.sh) load too, their libraries found as Slicer's launcher
# finds them. With --installed-extensions-only as the first argument, the
# build tree's modules are left off the module path: only installed extensions are loaded.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
slicer=${EMTRUST_SLICER:-$root/../shared/slicer}

if [ ! -d "$slicer/src/CTK" ]; then
  echo "slicer: no Slicer sources in $slicer/src (see ../shared/slicer/README.md)" >&2
  exit 1
fi
paths=yes
if [ "${1:-}" = --installed-extensions-only ]; then
  paths=no
  shift
fi
"$root/scripts/install-deps.sh" >&2
app=$("$root/scripts/build-slicer.sh")
# shellcheck source=scripts/slicer-env.sh
. "$root/scripts/slicer-env.sh"
slicer_env "$app" "$build"
if [ ! -f "$EMTRUST_SLICER_MODULES/libqSlicerEMTrustModule.so" ]; then
  "$root/scripts/build.sh" >&2
fi
slicer_home "$app"
slicer_display
slicer_library_paths
[ ${#SLICER_DISPLAY[@]} -eq 0 ] || echo "slicer: no display; running under Xvfb (nothing will be seen)" >&2
# The module paths last: the option takes every word after it (a scene file too).
module_paths=(--additional-module-paths "$EMTRUST_SLICER_MODULES" "$SLICER_OPENIGTLINK_MODULES")
[ $paths = yes ] || module_paths=()
exec "${SLICER_DISPLAY[@]}" "$SLICER_REAL" "$@" "${module_paths[@]}"
