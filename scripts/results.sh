#!/usr/bin/env bash
# Reproduces docs/RESULTS.md: simulates every shipped scene (cached under $OUT/sim), builds its
# map with each method, evaluates against the ground truth with lsm-eval, writes the tables.
#   scripts/results.sh [OUT_DIR]        (default: results/; methods: cs)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
SCENES=(ramp auditorium fence plants sidewalk stairs office)
METHODS=(${LSM_METHODS:-cs})
"$ROOT/scripts/build.sh" >/dev/null
mkdir -p "$OUT/sim" "$OUT/maps"
for s in "${SCENES[@]}"; do
  if [ ! -f "$OUT/sim/$s/$s.rawlog" ]; then
    echo "results: simulating $s"
    "$BIN/lsm-sim" --scene "$ROOT/config/scenes/$s.yaml" --out "$OUT/sim/$s" --quiet | tail -n 1
  fi
done
for m in "${METHODS[@]}"; do
  mkdir -p "$OUT/maps/$m"
  args=()
  for s in "${SCENES[@]}"; do
    echo "results: building $s with $m"
    "$BIN/lsm-build" --rawlog "$OUT/sim/$s/$s.rawlog" --config "$ROOT/config/build-$m.ini" --out "$OUT/maps/$m/$s" \
      --gt "$OUT/sim/$s/gt" --quiet > "$OUT/maps/$m/$s.log" 2>&1 || { echo "results: lsm-build failed on $s, see $OUT/maps/$m/$s.log"; exit 1; }
    args+=(--gt "$OUT/sim/$s/gt" --map "$OUT/maps/$m/$s" --name "$s")
  done
  "$BIN/lsm-eval" cells "${args[@]}" --json "$OUT/maps/$m/eval.json" > "$OUT/maps/$m/eval.txt"
done
python3 "$ROOT/docs/make_results.py" "$OUT" "${METHODS[@]}" > "$ROOT/docs/RESULTS.md"
echo "results: wrote $ROOT/docs/RESULTS.md"
