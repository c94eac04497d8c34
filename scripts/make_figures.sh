#!/usr/bin/env bash
# One figure per scene in the style of the 2008 paper's Fig. 5: the ground truth beside the SS+MD and
# CS+MD safety maps (lsm-eval figure), cropped to the seen area, with the robot path and the numbered
# ground-truth drop-offs. Reads the folder written by scripts/results.sh (OUT/sim/<scene>/gt,
# OUT/maps/<method>/<scene>); a method whose folder is missing is left out of that scene's figure.
#   scripts/make_figures.sh [OUT_DIR] [FIG_DIR]   (defaults: results/, docs/figures/)
#   methods, left to right: LSM_FIG_METHODS (default "ss+md cs+md"); binaries: LSM_BUILD_DIR/bin
#   (default build/), built first unless LSM_NO_BUILD is set.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results}"
FIGS="${2:-$ROOT/docs/figures}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
METHODS=(${LSM_FIG_METHODS:-ss+md cs+md})
MAX_BYTES=300000
[ -d "$OUT/sim" ] || { echo "make_figures: no $OUT/sim (run scripts/results.sh first)"; exit 1; }
[ -n "${LSM_NO_BUILD:-}" ] || "$ROOT/scripts/build.sh" >/dev/null
mkdir -p "$FIGS"
n=0
for gt in "$OUT"/sim/*/gt; do
  [ -f "$gt/safety_map.yaml" ] || continue
  s="$(basename "$(dirname "$gt")")"
  args=()
  for m in "${METHODS[@]}"; do
    if [ -f "$OUT/maps/$m/$s/safety_map.yaml" ]; then
      args+=(--map "$OUT/maps/$m/$s" --name "$(echo "$m" | tr a-z A-Z)")
    else
      echo "make_figures: $s: no $m map ($OUT/maps/$m/$s), panel left out"
    fi
  done
  if [ ${#args[@]} -eq 0 ]; then echo "make_figures: $s: no map of any method, no figure"; continue; fi
  png="$FIGS/${s}_fig5.png"
  "$BIN/lsm-eval" figure --gt "$gt" "${args[@]}" --crop-visible --legend --out "$png"
  bytes=$(stat -c %s "$png")
  [ "$bytes" -le "$MAX_BYTES" ] || echo "make_figures: warning: $png is $bytes bytes (> $MAX_BYTES)"
  n=$((n + 1))
done
echo "make_figures: wrote $n figure(s) to $FIGS"
