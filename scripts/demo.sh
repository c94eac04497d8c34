#!/usr/bin/env bash
# The demo: installs, builds, simulates the shipped `ramp` scene and says where the results are.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/demo_output}"
"$ROOT/scripts/setup.sh"
"$ROOT/scripts/build.sh"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
"$BIN/lsm-sim" --scene "$ROOT/config/scenes/ramp.yaml" --out "$OUT/ramp"
echo
echo "demo: simulated rawlog      $OUT/ramp/ramp.rawlog  (images in $OUT/ramp/ramp_Images)"
echo "demo: ground-truth map      $OUT/ramp/gt/safety_map.png  (labels.png + safety_map.yaml)"
echo "demo: browse the rawlog:    cd $OUT/ramp && RawLogViewer ramp.rawlog"
echo "demo: sensors and rates:    rawlog-edit --info -i $OUT/ramp/ramp.rawlog"
