#!/usr/bin/env bash
# EMTrust's main job inside the real 3D Slicer (built first when absent, scripts/build-slicer.sh):
#   1. the simulator's co-calibration with the bending model, as scripts/demo.sh makes it;
#   2. `emtrust devices` on the simulator's paper protocol, as a PlusServer would serve it;
#   3. Slicer (under Xvfb when there is no display) with a scene of OpenIGTLinkIF's client
#      connector to that server and EMTrust's parameter node (input: OpenIGTLinkIF's nodes, the
#      calibration); EMTrust's panel opens, starts and makes its models.
# With --screenshot F.png (the default without a display): once a state has held and S seconds
# (--quit-after, default 30) have passed, F.png (Slicer's main window) and F.png.json (read from
# Slicer's scene: application, version, modules, input, nodes) are written and Slicer quits.
# Otherwise Slicer stays open until it is closed.
# Usage: scripts/slicer-demo.sh [--screenshot F.png] [--quit-after S] [--seed N]
# Files stay in $EMTRUST_DEMO_DIR (default ./slicer-demo-output), Slicer's profile among them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
out=${EMTRUST_DEMO_DIR:-$root/slicer-demo-output}
screenshot="" quit_after=30 seed=${EMTRUST_SEED:-1}
while [ $# -gt 0 ]; do
  case "$1" in
    --screenshot) screenshot=$2; shift 2 ;;
    --quit-after) quit_after=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    *) echo "slicer-demo: unknown argument $1 (--screenshot F.png, --quit-after S, --seed N)" >&2
       exit 2 ;;
  esac
done

"$root/scripts/install-deps.sh" >&2
app=$("$root/scripts/build-slicer.sh")
"$root/scripts/build.sh" >&2
# shellcheck source=scripts/slicer-env.sh
. "$root/scripts/slicer-env.sh"
slicer_env "$app" "$build"
slicer_display
if [ -z "$screenshot" ] && [ ${#SLICER_DISPLAY[@]} -gt 0 ]; then
  screenshot="$out/slicer-demo.png"
fi
[ -z "$screenshot" ] || screenshot=$(realpath -m "$screenshot")
mkdir -p "$out"
emtrust="$build/Module/Cli/emtrust"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done' EXIT

# The scene Slicer starts with: OpenIGTLinkIF's client connector to PORT (persistent and active:
# OpenIGTLinkIF connects it once the scene is loaded) and EMTrust's parameter node.
demo_scene() {
  cat <<MRML
<MRML version="Slicer4.4.0" userTags="">
 <IGTLConnector id="vtkMRMLIGTLConnectorNode1" name="EMTrustDevices" connectorType="CLIENT"
   serverHostname="127.0.0.1" serverPort="$1" persistent="1" state="1" restrictDeviceName="0"/>
 <ScriptedModule id="vtkMRMLScriptedModuleNode1" name="EMTrust" singletonTag="EMTrust"
   ModuleName="EMTrust" parameter0="Input nodes" parameter1="CalibrationPath $2"/>
</MRML>
MRML
}

echo "== 1. Co-calibration on simulated sessions (seed $seed), as scripts/demo.sh"
"$emtrust" simulate --scenario handeye-calibration --seed "$seed" --no-images \
  --output "$out/handeye.igs.mha" --truth-calibration "$out/calibration.xml"
"$emtrust" calibrate handeye "$out/handeye.igs.mha" --output "$out/calibration.xml" >/dev/null
"$emtrust" simulate --scenario tipaxis-calibration --seed "$seed" --no-images \
  --output "$out/tipaxis.igs.mha"
"$emtrust" calibrate tipaxis "$out/tipaxis.igs.mha" --calibration "$out/calibration.xml" >/dev/null
"$emtrust" simulate --scenario bending-calibration --seed "$seed" --no-images \
  --output "$out/bending.igs.mha"
"$emtrust" calibrate bending "$out/bending.igs.mha" --calibration "$out/calibration.xml" >/dev/null

echo "== 2. Device server: the simulator live, paper's protocol (seed $((seed + 1)))"
"$emtrust" devices --config "$root/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml" \
  --scenario paper-protocol --seed "$((seed + 1))" --port 0 2> "$out/devices.log" &
pids+=($!)
port=""
for _ in $(seq 100); do
  port=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\).*/\1/p' "$out/devices.log" | head -1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "slicer-demo: no server port in $out/devices.log" >&2; exit 1; }

echo "== 3. 3D Slicer: OpenIGTLinkIF client to 127.0.0.1:$port, EMTrust on its nodes"
demo_scene "$port" "$out/calibration.xml" > "$out/scene.mrml"
slicer_profile "$out/slicer-profile"
EMTRUST_SLICER_HOME=${EMTRUST_SLICER_HOME:-$out/slicer-home} slicer_home "$app"
mkdir -p "$XDG_CONFIG_HOME/NA-MIC"
# EMTrust's panel first; the start-up disclaimer already read ("Don't show again": OK, 1024).
printf '[MainWindow]\nDontShowDisclaimerMessage=1024\n[Modules]\nHomeModule=EMTrust\n' \
  > "$XDG_CONFIG_HOME/NA-MIC/Slicer.ini"
export EMTRUST_SLICER_START=1 EMTRUST_SLICER_CREATE_MODELS=1
if [ -n "$screenshot" ]; then
  export EMTRUST_SLICER_SNAPSHOT="$screenshot" EMTRUST_SLICER_SNAPSHOT_AFTER_S="$quit_after"
  echo "   the picture after $quit_after s: $screenshot (and $screenshot.json)"
fi
status=0
# The module paths last: the option takes every word after it.
"${SLICER_DISPLAY[@]}" "$SLICER_REAL" "$out/scene.mrml" --no-splash \
  --additional-module-paths "$EMTRUST_SLICER_MODULES" "$SLICER_OPENIGTLINK_MODULES" \
  > "$out/slicer.log" 2>&1 || status=$?
[ $status -eq 0 ] || { echo "slicer-demo: Slicer ended with $status; log $out/slicer.log" >&2; }
exit $status
