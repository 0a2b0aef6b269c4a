# Sourced by the Slicer scripts (slicer.sh, slicer-demo.sh): where the Slicer built by
# build-slicer.sh keeps what it runs, and a Slicer profile of one's own.
#
# slicer_env APP BUILD: exports SLICER_REAL (the application), SLICER_OPENIGTLINK_MODULES
# (SlicerOpenIGTLink's loadable modules) and EMTRUST_SLICER_MODULES (EMTrust's, in BUILD).
slicer_env() {
  SLICER_REAL="$1/Slicer-build/bin/SlicerApp-real"
  SLICER_OPENIGTLINK_MODULES="$1/SlicerOpenIGTLink-build/lib/Slicer-5.2/qt-loadable-modules"
  EMTRUST_SLICER_MODULES="$2/lib/Slicer-5.2/qt-loadable-modules"
  export SLICER_REAL SLICER_OPENIGTLINK_MODULES EMTRUST_SLICER_MODULES
}

# slicer_profile DIR: Slicer's settings, caches and temporary files under DIR instead of the
# user's (a demo or a test must neither read nor change them).
slicer_profile() {
  mkdir -p "$1/config" "$1/cache" "$1/data" "$1/tmp"
  export HOME="$1" XDG_CONFIG_HOME="$1/config" XDG_CACHE_HOME="$1/cache" \
    XDG_DATA_HOME="$1/data" TMPDIR="$1/tmp"
}

# slicer_display: SLICER_DISPLAY, the command prefix that gives Slicer a display (Xvfb with GLX,
# Mesa's software GL) when there is none; empty otherwise.
slicer_display() {
  SLICER_DISPLAY=()
  if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    export LIBGL_ALWAYS_SOFTWARE=1
    SLICER_DISPLAY=(xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX")
  fi
}

# slicer_home APP: SLICER_HOME, the folder that holds this Slicer's revision settings
# (NA-MIC/Slicer-31382.ini) and its extensions (NA-MIC/Extensions-31382): this Slicer keeps them
# in its application folder (Slicer's default, Slicer_STORE_SETTINGS_IN_APPLICATION_HOME_DIR),
# APP/Slicer-build. With EMTRUST_SLICER_HOME set, a Slicer home of one's own there instead: links
# to everything of APP/Slicer-build but its NA-MIC folder (tests and demos install nothing into
# the shared build).
slicer_home() {
  local entry
  SLICER_HOME=$1/Slicer-build
  if [ -n "${EMTRUST_SLICER_HOME:-}" ]; then
    mkdir -p "$EMTRUST_SLICER_HOME/NA-MIC"
    for entry in "$SLICER_HOME"/*; do
      [ "$(basename "$entry")" = NA-MIC ] || ln -sfn "$entry" "$EMTRUST_SLICER_HOME/"
    done
    SLICER_HOME=$EMTRUST_SLICER_HOME
  fi
  export SLICER_HOME
}

# slicer_library_paths: what Slicer's launcher does with the library folders that installed
# extensions put in the revision settings (scripts/slicer-install-extension.sh): on
# LD_LIBRARY_PATH, so that their modules' libraries load.
slicer_library_paths() {
  local settings=$SLICER_HOME/NA-MIC/Slicer-31382.ini path
  [ -f "$settings" ] || return 0
  while IFS= read -r path; do
    LD_LIBRARY_PATH=$path${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
  done < <(sed -n '/^\[LibraryPaths\]/,/^\[/{s/^[0-9]*\\path=//p}' "$settings")
  export LD_LIBRARY_PATH
}
