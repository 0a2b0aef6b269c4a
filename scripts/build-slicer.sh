#!/usr/bin/env bash
# Builds a real 3D Slicer 5.2.2 application with SlicerOpenIGTLink from the sources in
# $EMTRUST_SLICER/src (default ../shared/slicer/src, only read), once, into a cache folder
# (default /var/cache/emtrust/slicer-app-5.2.2; a finished build is reused). Prints that folder.
#
# Stages, each out of source in its own sub-folder and logged to logs/STAGE.log:
#   CTK, CTKAppLauncher, Slicer (Slicer_SUPERBUILD=OFF on Debian's Qt 5, VTK 9.1 and ITK 5.2;
#   no Python, CLI, DICOM, extension manager or web engine; only the loadable modules an IGT user
#   needs beside EMTrust), OpenIGTLink 3.1, OpenIGTLinkIO, SlicerOpenIGTLink (OpenIGTLinkIF,
#   OpenIGTLinkRemote, PlusRemote) and its extension archive. The recipe is
#   ../shared/slicer/APPLICATION.md.
# Cold, with 2 cores: about 62 minutes (measured: CTK 583 s, Slicer 2748 s, the rest 327 s);
# times.txt in the cache folder has each stage's. scripts/build.sh uses a finished build but
# starts none (CI's time limit); scripts/slicer.sh, slicer-demo.sh and test-slicer.sh do.
# Usage: scripts/build-slicer.sh [--built]
# ccache is used with its own cache ($EMTRUST_SLICER_CCACHE_DIR, default
# /var/cache/emtrust/ccache-slicer). Needs the packages of scripts/install-deps.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
slicer=${EMTRUST_SLICER:-$root/../shared/slicer}
src=$slicer/src
out=${EMTRUST_SLICER_APP:-/var/cache/emtrust/slicer-app-5.2.2}
jobs=${EMTRUST_JOBS:-2}
export CCACHE_DIR=${EMTRUST_SLICER_CCACHE_DIR:-/var/cache/emtrust/ccache-slicer}

if [ ! -d "$src/CTK" ] || [ ! -d "$src/Slicer" ]; then
  echo "build-slicer: no Slicer sources in $src" >&2
  exit 1
fi
# --built: only whether a finished build is there (exit status), building nothing.
if [ "${1:-}" = --built ]; then
  [ -f "$out/done" ]
  exit
fi
if [ -f "$out/done" ]; then
  echo "$out"
  exit 0
fi

mkdir -p "$out/logs" "$CCACHE_DIR"
[ -f "$CCACHE_DIR/ccache.conf" ] || printf 'max_size = 8G\nbase_dir = /work\nhash_dir = false\n' \
  >"$CCACHE_DIR/ccache.conf"
# One build at a time: tests and build.sh may both ask for it.
exec 9>"$out/.lock"
flock 9
if [ -f "$out/done" ]; then
  echo "$out"
  exit 0
fi

qt5=/usr/lib/x86_64-linux-gnu/cmake/Qt5
vtk=/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1
itk=/usr/lib/cmake/ITK-5.2
common=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# stage NAME SOURCE CMAKE-ARGS...: configures (once) and builds NAME in $out/NAME-build.
stage() {
  local name=$1 source=$2
  shift 2
  local dir=$out/$name-build log=$out/logs/$name.log start
  [ -f "$out/$name.done" ] && return 0
  echo "build-slicer: $name (log: $log)" >&2
  start=$(date +%s)
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S "$source" -B "$dir" "${common[@]}" "$@" >"$log" 2>&1 \
      || { tail -30 "$log" >&2; rm -f "$dir/CMakeCache.txt"; exit 1; }
  fi
  cmake --build "$dir" --parallel "$jobs" >>"$log" 2>&1 || { tail -30 "$log" >&2; exit 1; }
  echo "$name $(($(date +%s) - start)) s" >>"$out/times.txt"
  touch "$out/$name.done"
}

stage CTK "$src/CTK" \
  -DCTK_SUPERBUILD=OFF -DCTK_QT_VERSION=5 -DQt5_DIR=$qt5 \
  -DCTK_BUILD_EXAMPLES=OFF -DCTK_BUILD_QTDESIGNER_PLUGINS=OFF \
  -DCTK_USE_SYSTEM_VTK=ON -DVTK_DIR=$vtk -DCTK_USE_SYSTEM_ITK=ON -DITK_DIR=$itk \
  -DCTK_LIB_Core=ON -DCTK_LIB_Widgets=ON \
  -DCTK_LIB_Visualization/VTK/Core=ON -DCTK_LIB_Visualization/VTK/Widgets=ON \
  -DCTK_LIB_Visualization/VTK/Widgets_USE_TRANSFER_FUNCTION_CHARTS=ON \
  -DCTK_LIB_ImageProcessing/ITK/Core=ON \
  -DCTK_LIB_PluginFramework=OFF -DCTK_ENABLE_DICOM=OFF -DCTK_LIB_DICOM/Core=OFF \
  -DCTK_LIB_DICOM/Widgets=OFF -DCTK_ENABLE_Python_Wrapping=OFF -DCTK_USE_QTTESTING=OFF \
  -DCTK_EP_LABEL_FIND_PACKAGE="VTK_DIR;ITK_DIR"

stage CTKAppLauncher "$src/CTKAppLauncher" \
  -DCTKAppLauncher_QT_VERSION=5 -DQt5_DIR=$qt5 -DCTKAppLauncher_VISIBILITY_HIDDEN=OFF

# The loadable modules: what EMTrust's users need (Data/SubjectHierarchy, Transforms, Volumes,
# Models, Sequences, Colors, Units), what those link (Terminologies, Annotations, Markups, Cameras),
# what SlicerOpenIGTLink links (VolumeRendering), and the start-up page and view controllers.
modules="Cameras;Units;Terminologies;SubjectHierarchy;Colors;Annotations;Markups;Transforms"
modules="$modules;Data;Models;Sequences;Volumes;VolumeRendering;Texts;ViewControllers;SlicerWelcome"
stage Slicer "$src/Slicer" \
  -DSlicer_SUPERBUILD=OFF -DQt5_DIR=$qt5 -DVTK_DIR=$vtk -DITK_DIR=$itk \
  -DTeem_DIR="$slicer/compat/Teem" -DADDITIONAL_CXX_FLAGS="-I$slicer/compat" \
  -DCTK_DIR="$out/CTK-build" -DCTKAppLauncherLib_DIR="$out/CTKAppLauncher-build" \
  -DSlicer_BUILD_vtkAddon=ON -DvtkAddon_SOURCE_DIR="$src/vtkAddon" \
  -DvtkAddon_CMAKE_DIR="$src/vtkAddon/CMake" \
  -DSlicer_USE_PYTHONQT=OFF -DSlicer_BUILD_CLI_SUPPORT=OFF -DSlicer_BUILD_CLI=OFF \
  -DSlicer_BUILD_DICOM_SUPPORT=OFF -DSlicer_BUILD_DIFFUSION_SUPPORT=OFF \
  -DSlicer_BUILD_EXTENSIONMANAGER_SUPPORT=OFF -DSlicer_BUILD_APPLICATIONUPDATE_SUPPORT=OFF \
  -DSlicer_BUILD_WEBENGINE_SUPPORT=OFF -DSlicer_BUILD_I18N_SUPPORT=OFF \
  -DSlicer_BUILD_DOCUMENTATION=OFF -DSlicer_BUILD_QT_DESIGNER_PLUGINS=OFF \
  -DSlicer_USE_QtTesting=OFF -DSlicer_USE_SimpleITK=OFF -DSlicer_USE_CTKAPPLAUNCHER=OFF \
  -DSlicer_USE_VTK_DEBUG_LEAKS=OFF -DSlicer_BUILD_MULTIMEDIA_SUPPORT=ON \
  -DSlicer_FORCED_REVISION=31382 -DSlicer_FORCED_WC_LAST_CHANGED_DATE=2023-02-21 \
  -DSlicer_MAIN_PROJECT_FORCED_REVISION=31382 \
  -DSlicer_MAIN_PROJECT_FORCED_WC_LAST_CHANGED_DATE=2023-02-21 \
  -DSlicer_EP_LABEL_FIND_PACKAGE="CTK_DIR;CTKAppLauncherLib_DIR;ITK_DIR;Teem_DIR;VTK_DIR" \
  -DSlicer_QTLOADABLEMODULES_ENABLED="$modules"

# OpenIGTLink and OpenIGTLinkIO with the options SlicerOpenIGTLink's own superbuild gives them,
# installed (in SlicerOpenIGTLink's archive) where Slicer keeps an extension's third-party
# libraries, lib/Slicer-5.2: the Extensions Manager puts that folder on the library path.
thirdparty=lib/Slicer-5.2
stage OpenIGTLink "$src/OpenIGTLink" -DBUILD_SHARED_LIBS=ON -DBUILD_EXAMPLES=OFF \
  -DOpenIGTLink_SUPERBUILD=OFF -DOpenIGTLink_PROTOCOL_VERSION_2=OFF \
  -DOpenIGTLink_PROTOCOL_VERSION_3=ON -DOpenIGTLink_ENABLE_VIDEOSTREAMING=ON \
  -DOpenIGTLink_USE_VP9=OFF -DITK_DIR=$itk -DOpenIGTLink_INSTALL_LIB_DIR=$thirdparty
stage OpenIGTLinkIO "$src/OpenIGTLinkIO" -DBUILD_SHARED_LIBS=ON -DIGTLIO_USE_GUI=OFF \
  -DIGTLIO_USE_EXAMPLES=OFF -DOpenIGTLink_DIR="$out/OpenIGTLink-build" -DVTK_DIR=$vtk \
  -DOpenIGTLinkIO_LIBRARY_INSTALL=$thirdparty -DOpenIGTLinkIO_ARCHIVE_INSTALL=$thirdparty
# An extension needs CTKAppLauncher_DIR too: Slicer's extension packaging uses the launcher.
stage SlicerOpenIGTLink "$src/SlicerOpenIGTLink" -DSlicer_DIR="$out/Slicer-build" \
  -DCTKAppLauncher_DIR="$out/CTKAppLauncher-build" \
  -DSlicerOpenIGTLink_SUPERBUILD=OFF -DOpenIGTLink_DIR="$out/OpenIGTLink-build" \
  -DOpenIGTLinkIO_DIR="$out/OpenIGTLinkIO-build"

# Its extension archive, as the Extensions Index makes it (`package`): EMTrust's extension
# depends on it, and the test of EMTrust's archive installs both.
if [ ! -f "$out/SlicerOpenIGTLink-package.done" ]; then
  cmake --build "$out/SlicerOpenIGTLink-build" --target package \
    >>"$out/logs/SlicerOpenIGTLink.log" 2>&1 || { tail -30 "$out/logs/SlicerOpenIGTLink.log" >&2; exit 1; }
  touch "$out/SlicerOpenIGTLink-package.done"
fi

touch "$out/done"
echo "$out"
