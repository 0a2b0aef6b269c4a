#!/usr/bin/env bash
# Installs a Slicer extension archive (the `package` target's .tar.gz) into the Slicer built by
# scripts/build-slicer.sh as Slicer's Extensions Manager installs one, in that Slicer's home
# (its build folder, or $EMTRUST_SLICER_HOME: scripts/slicer-env.sh, slicer_home): the archive
# extracted into the extensions folder (NA-MIC/Extensions-31382/NAME), its description beside it
# (NAME.s4ext), and in Slicer's revision settings (NA-MIC/Slicer-31382.ini) the extension's
# module folder added to Modules/AdditionalPaths and its library folders to LibraryPaths. This Slicer is built without
# the Extensions Manager (it needs a web API client that is not among our sources); Slicer
# then finds the extension's modules at start-up by itself, and scripts/slicer.sh gives the
# library folders to the loader as Slicer's launcher would.
# Usage: scripts/slicer-install-extension.sh ARCHIVE.tar.gz
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
archive=$(realpath "$1")
revision=31382
# shellcheck source=scripts/slicer-env.sh
. "$root/scripts/slicer-env.sh"
slicer_home "$("$root/scripts/build-slicer.sh")"
config=$SLICER_HOME/NA-MIC
extensions="$config/Extensions-$revision"
settings="$config/Slicer-$revision.ini"

# The whole listing first: grep stopping at its first match would end tar with SIGPIPE.
listing=$(tar -tzf "$archive")
description=$(grep -m1 '/share/Slicer-5\.2/[^/]*\.s4ext$' <<<"$listing") \
  || { echo "slicer-install-extension: $archive holds no share/Slicer-5.2/NAME.s4ext" >&2; exit 1; }
name=$(basename "$description" .s4ext)
top=${description%%/*}
mkdir -p "$extensions"
rm -rf "${extensions:?}/$name" "$extensions/$top"
tar -xzf "$archive" -C "$extensions"
mv "$extensions/$top" "$extensions/$name"
cp "$extensions/$name/share/Slicer-5.2/$name.s4ext" "$extensions/$name.s4ext"

# Slicer's settings are Qt's INI files: a list is "a, b", an array "[Group] 1\path=…, size=N".
modules="$extensions/$name/lib/Slicer-5.2/qt-loadable-modules"
touch "$settings"
value_of() { sed -n "/^\[$1\]/,/^\[/{s/^$2=//p}" "$settings"; }
paths=$(value_of Modules AdditionalPaths)
case ", $paths, " in *", $modules, "*) ;; *) paths=${paths:+$paths, }$modules ;; esac
mapfile -t libraries < <(value_of LibraryPaths '[0-9]*\\path')
for library in "$extensions/$name/lib/Slicer-5.2" "$modules"; do
  printf '%s\n' "${libraries[@]}" | grep -qxF "$library" || libraries+=("$library")
done
{
  # Every other group and key as it was; AdditionalPaths replaced, LibraryPaths rewritten last.
  awk -v paths="$paths" '
    /^\[/ { group = $0; if (group == "[Modules]") { print; print "AdditionalPaths=" paths; done = 1; next } }
    group == "[LibraryPaths]" || (group == "[Modules]" && /^AdditionalPaths=/) { next }
    { print }
    END { if (!done) { print "[Modules]"; print "AdditionalPaths=" paths } }' "$settings"
  echo "[LibraryPaths]"
  for i in "${!libraries[@]}"; do echo "$((i + 1))\\path=${libraries[$i]}"; done
  echo "size=${#libraries[@]}"
} > "$settings.new"
mv "$settings.new" "$settings"
echo "slicer-install-extension: $name installed in $extensions/$name" >&2
