#!/usr/bin/env bash
# The demo: installs, builds, simulates the shipped `ramp` scene, builds its local safety map with
# correlation stereo (lsm-build, config/build-cs.ini), prints the paper's Table II against the
# ground truth and says where the results are.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/demo_output}"
"$ROOT/scripts/setup.sh"
"$ROOT/scripts/build.sh"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
"$BIN/lsm-sim" --scene "$ROOT/config/scenes/ramp.yaml" --out "$OUT/ramp"
"$BIN/lsm-build" --rawlog "$OUT/ramp/ramp.rawlog" --config "$ROOT/config/build-cs.ini" --out "$OUT/ramp_cs" --gt "$OUT/ramp/gt"
echo
echo "demo: simulated rawlog      $OUT/ramp/ramp.rawlog  (images in $OUT/ramp/ramp_Images)"
echo "demo: ground-truth map      $OUT/ramp/gt/safety_map.png"
echo "demo: CS safety map         $OUT/ramp_cs/safety_map.png  (labels.png + safety_map.yaml, costmap.pgm for ROS)"
echo "demo: report                $OUT/ramp_cs/report.json  (timings, metrics, pose error)"
echo "demo: 3D model              SceneViewer3D $OUT/ramp_cs/scene.3Dscene"
echo "demo: browse the rawlog:    cd $OUT/ramp && RawLogViewer ramp.rawlog"
