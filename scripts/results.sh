#!/usr/bin/env bash
# Reproduces docs/RESULTS.md: simulates every shipped scene (cached under $OUT/sim), builds its
# map with each method, evaluates against the ground truth with lsm-eval, writes the tables.
#   scripts/results.sh [OUT_DIR]        (default: results/; methods: LSM_METHODS, default "cs ss md cs+md ss+md")
# cs and cs+md use config/build-cs.ini, ss and ss+md config/build-ss.ini, md build-cs.ini (--method).
# Config experiments: LSM_CS_CONFIG / LSM_SS_CONFIG replace those two files, LSM_CS_SET / LSM_SS_SET
# add lsm-build overrides (space-separated SECTION/KEY=VALUE), and LSM_NO_DOCS=1 leaves
# docs/RESULTS.md and docs/figures alone (the tables are then in OUT/maps/<method>/eval.txt); a
# variant (any of the four set) never rewrites them. E.g.
#   LSM_NO_BUILD=1 LSM_METHODS=cs LSM_CS_SET="stereo_cs/min_texture=0.75" scripts/results.sh /tmp/exp
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
SCENES=(ramp auditorium fence plants sidewalk stairs office)
METHODS=(${LSM_METHODS:-cs ss md cs+md ss+md})
[ -n "${LSM_NO_BUILD:-}" ] || "$ROOT/scripts/build.sh" >/dev/null
CS_SET=(); for o in ${LSM_CS_SET:-}; do CS_SET+=(--set "$o"); done
SS_SET=(); for o in ${LSM_SS_SET:-}; do SS_SET+=(--set "$o"); done
if [ -n "${LSM_CS_CONFIG:-}${LSM_SS_CONFIG:-}${LSM_CS_SET:-}${LSM_SS_SET:-}" ] && [ -z "${LSM_NO_DOCS:-}" ]; then
  echo "results: a config variant: docs/RESULTS.md and docs/figures are left alone (LSM_NO_DOCS=1)"
  LSM_NO_DOCS=1
fi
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
    case "$m" in
      ss|ss+md) cfg="${LSM_SS_CONFIG:-$ROOT/config/build-ss.ini}"; set_args=("${SS_SET[@]}") ;;
      *) cfg="${LSM_CS_CONFIG:-$ROOT/config/build-cs.ini}"; set_args=("${CS_SET[@]}") ;;
    esac
    "$BIN/lsm-build" --rawlog "$OUT/sim/$s/$s.rawlog" --config "$cfg" --method "$m" --out "$OUT/maps/$m/$s" ${set_args[@]+"${set_args[@]}"} \
      --gt "$OUT/sim/$s/gt" --quiet > "$OUT/maps/$m/$s.log" 2>&1 || { echo "results: lsm-build failed on $s, see $OUT/maps/$m/$s.log"; exit 1; }
    args+=(--gt "$OUT/sim/$s/gt" --map "$OUT/maps/$m/$s" --name "$s")
  done
  "$BIN/lsm-eval" cells "${args[@]}" --json "$OUT/maps/$m/eval.json" > "$OUT/maps/$m/eval.txt"
done
if [ -n "${LSM_NO_DOCS:-}" ]; then
  for m in "${METHODS[@]}"; do echo "results: $OUT/maps/$m/eval.txt"; done
  exit 0
fi
python3 "$ROOT/docs/make_results.py" "$OUT" "${METHODS[@]}" > "$ROOT/docs/RESULTS.md"
echo "results: wrote $ROOT/docs/RESULTS.md"
# One Fig. 5-style figure per scene (ground truth beside SS+MD and CS+MD) into docs/figures/.
LSM_NO_BUILD=1 LSM_BUILD_DIR="${LSM_BUILD_DIR:-$ROOT/build}" "$ROOT/scripts/make_figures.sh" "$OUT" "$ROOT/docs/figures"
