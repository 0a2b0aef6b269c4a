#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the whole online chain headless on the
# built-in simulator, as it would run against a PlusServer:
#   1. co-calibration from simulated sessions: hand-eye (optical and EM trackers), tip axis, the
#      flexible tip's bending model with the tip's own distrust;
#   2. `emtrust devices`: the simulator as a PlusServer-style device server, running the paper's
#      protocol live (static and dynamic field distortion) and recording its ground truth;
#   3. `emtrust run`: the bridge — distrust, state and tip correction for every EM sample, the
#      B-scan overlaid on the laparoscope video — serving the results over OpenIGTLink;
#   4. `emtrust report`: a downstream client, as Slicer would be, writing the report folder, its
#      front page report.html: the paper's Tables 1 and 2 beside the paper's own, the ROC and
#      distrust plots, overlay snapshots per state, and how to choose a threshold;
#   5. where a display is available, the standalone application EMTrustHost on the simulator with
#      that calibration (close its window to end).
# Files stay in $EMTRUST_DEMO_DIR (default ./demo-output); $EMTRUST_DEMO_SECONDS (default 210,
# the whole protocol) sets how long the report listens.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
out=${EMTRUST_DEMO_DIR:-$root/demo-output}
seconds=${EMTRUST_DEMO_SECONDS:-210}
seed=${EMTRUST_SEED:-1}

"$root/scripts/build.sh"
mkdir -p "$out"
emtrust="$build/Module/Cli/emtrust"
config="$root/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml"
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done' EXIT

# The port of the Nth (default: first) "listening on 127.0.0.1:PORT" a server of ours printed in
# its log.
port_of() {
  for _ in $(seq 100); do
    port=$(sed -n 's/.*listening on [0-9.]*:\([0-9]*\).*/\1/p' "$1" | sed -n "${2:-1}p")
    [ -n "$port" ] && { echo "$port"; return; }
    sleep 0.1
  done
  echo "demo: no server port in $1:" >&2; cat "$1" >&2; exit 1
}

echo "== 1. Co-calibration on simulated sessions (seed $seed)"
echo "   hand-eye: 24 held stations, no metal (camera and B-scan calibrations: the simulator's)"
"$emtrust" simulate --scenario handeye-calibration --seed "$seed" --no-images \
  --output "$out/handeye.igs.mha" --truth-calibration "$out/calibration.xml"
"$emtrust" calibrate handeye "$out/handeye.igs.mha" --output "$out/calibration.xml" --json \
  > "$out/calibration.json"
echo "   tip axis: the calibration cylinder turned twice round the tip"
"$emtrust" simulate --scenario tipaxis-calibration --seed "$seed" --no-images \
  --output "$out/tipaxis.igs.mha"
"$emtrust" calibrate tipaxis "$out/tipaxis.igs.mha" --calibration "$out/calibration.xml" --json \
  > "$out/tipaxis.json"
echo "   bending model: both steering wheels swept through their range, no metal"
"$emtrust" simulate --scenario bending-calibration --seed "$seed" --no-images \
  --output "$out/bending.igs.mha"
"$emtrust" calibrate bending "$out/bending.igs.mha" --calibration "$out/calibration.xml" --json \
  > "$out/bending.json"
cat "$out/calibration.json" "$out/tipaxis.json" "$out/bending.json"

echo "== 2. Device server: the simulator live, paper's protocol (seed $((seed + 1)))"
"$emtrust" devices --config "$config" --scenario paper-protocol --seed "$((seed + 1))" --port 0 \
  --truth "$out/truth.igs.mha" 2> "$out/devices.log" &
pids+=($!)
# The device set's two servers, as PlusServer starts them: the tracking and the B-scans, and the
# laparoscope's video on a port of its own.
devices_port=$(port_of "$out/devices.log")
video_port=$(port_of "$out/devices.log" 2)

echo "== 3. Bridge: emtrust run --upstream 127.0.0.1:$devices_port --upstream 127.0.0.1:$video_port"
"$emtrust" run --upstream "127.0.0.1:$devices_port" --upstream "127.0.0.1:$video_port" --listen 0 \
  --calibration "$out/calibration.xml" 2> "$out/run.log" &
pids+=($!)
run_port=$(port_of "$out/run.log")

echo "== 4. Report client on 127.0.0.1:$run_port for $seconds s"
"$emtrust" report --connect "127.0.0.1:$run_port" --calibration "$out/calibration.xml" \
  --truth "$out/truth.igs.mha" --duration "$seconds" --output "$out/report"

for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
wait || true
echo "== Report in $out/report: open report.html (one file, works offline); overlay-*.png,"
echo "   distrust.png, roc.png, summary.md, summary.json, results.csv"

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "== 5. EMTrustHost --simulator --scenario paper-protocol (close the window to end)"
  "$build/Module/Host/EMTrustHost" --simulator --scenario paper-protocol --seed "$((seed + 1))" \
    --calibration "$out/calibration.xml"
else
  echo "== 5. No display here: on a desktop, the demo ends in the application:"
  echo "   $build/Module/Host/EMTrustHost --simulator --scenario paper-protocol"
fi
