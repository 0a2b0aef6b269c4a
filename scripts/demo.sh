#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the whole offline chain on seeded
# recordings of the built-in simulator (emtrust simulate) — hand-eye co-calibration, distrust
# detection on a freehand recording with static and dynamic field distortion from the physical
# field model, redundancy-based tip correction — and prints a summary.
# Files stay in $EMTRUST_DEMO_DIR (default ./demo-output).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${EMTRUST_BUILD_DIR:-$root/build}
out=${EMTRUST_DEMO_DIR:-$root/demo-output}

"$root/scripts/build.sh"
mkdir -p "$out"
emtrust="$build/Module/Cli/emtrust"

seed=${EMTRUST_SEED:-1}
echo "== 1. Simulated hand-eye calibration session (seed $seed): 24 stations, no metal"
"$emtrust" simulate --scenario handeye-calibration --seed "$seed" --output "$out/handeye.igs.mha" \
  --truth-calibration "$out/truth.xml"

echo "== 2. Hand-eye co-calibration of the optical and EM trackers"
"$emtrust" calibrate handeye "$out/handeye.igs.mha" --output "$out/calibration.xml" --json \
  > "$out/calibration.json"
cat "$out/calibration.json"

echo "== 3. Simulated freehand session: 60 s, plate and steel rod coming and going, occlusions"
"$emtrust" simulate --scenario freehand --seed "$((seed + 1))" --output "$out/freehand.igs.mha"

echo "== 4. Distrust of every EM sample, redundancy-corrected tip (paper's eq. 3-4)"
"$emtrust" detect "$out/freehand.igs.mha" --calibration "$out/calibration.xml" \
  --output "$out/detection.csv" --json > "$out/detection.json"
cat "$out/detection.json"

echo "== 5. The same with the rigid variant of the correction, which also corrects the lever arm"
"$emtrust" detect "$out/freehand.igs.mha" --calibration "$out/calibration.xml" \
  --redundancy-method Rigid --output "$out/detection-rigid.csv" --json > "$out/detection-rigid.json"
cat "$out/detection-rigid.json"

echo "== Results are in $out (calibration.xml, detection.csv, freehand.igs.mha, ...)"
