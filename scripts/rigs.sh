#!/usr/bin/env bash
# Other stereo rigs: simulates scenes with camera variants of config/sim.ini (lsm-sim --set), builds each map with
# config/build-cs.ini as shipped (nothing retuned), scores it against that run's ground truth and
# writes docs/RIGS.md. Which rig the shipped thresholds depend on, measured.
#   scripts/rigs.sh [OUT_DIR]      (default: results/rigs)
# LSM_RIG_SCENES (default "auditorium ramp"), LSM_NO_BUILD=1 (use the existing build),
# LSM_NO_DOCS=1 (tables only in OUT/rigs.md).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results/rigs}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
SCENES=(${LSM_RIG_SCENES:-auditorium ramp})
[ -n "${LSM_NO_BUILD:-}" ] || "$ROOT/scripts/build.sh" >/dev/null
mkdir -p "$OUT/maps"
OUT="$(cd "$OUT" && pwd)"

# name|lsm-sim --set overrides of config/sim.ini|lsm-build --set overrides (space-separated)
RIGS=(
  "default||"
  "wide-baseline-low|stereo/baseline_m=0.24 stereo/z_m=0.8|"
  "hd-80deg|stereo/width=1280 stereo/height=720 stereo/hfov_deg=80|"
  "hd-80deg-scaled-640|stereo/width=1280 stereo/height=720 stereo/hfov_deg=80|stereo_rectify/max_width_px=640"
)
RUNS=()
for r in "${RIGS[@]}"; do
  IFS='|' read -r name sim_sets sets <<< "$r"
  # rigs that differ only in lsm-build overrides share the simulation
  sim_key=$( { cat "$ROOT/config/sim.ini"; echo "$sim_sets"; } | md5sum | cut -c1-8)
  sim_args=()
  for o in $sim_sets; do sim_args+=(--set "$o"); done
  for s in "${SCENES[@]}"; do
    sim="$OUT/sim/$sim_key/$s"
    if [ ! -f "$sim/$s.rawlog" ]; then
      echo "rigs: simulating $s for $name"
      "$BIN/lsm-sim" --scene "$ROOT/config/scenes/$s.yaml" --out "$sim" --quiet ${sim_args[@]+"${sim_args[@]}"} | tail -n 1
    fi
    set_args=()
    for o in $sets; do set_args+=(--set "$o"); done
    echo "rigs: building $s on $name"
    "$BIN/lsm-build" --rawlog "$sim/$s.rawlog" --config "$ROOT/config/build-cs.ini" --out "$OUT/maps/$name/$s" --gt "$sim/gt" \
      --quiet ${set_args[@]+"${set_args[@]}"} > "$OUT/maps/$name-$s.log" 2>&1 || { echo "rigs: lsm-build failed, see $OUT/maps/$name-$s.log"; exit 1; }
    RUNS+=("$name|$s|$sim/sim.ini|$sets")
  done
done

python3 - "$OUT" "${RUNS[@]}" > "$OUT/rigs.md" <<'EOF'
import configparser, json, sys
out, runs = sys.argv[1], sys.argv[2:]
print("# Other stereo rigs (method cs, config/build-cs.ini as shipped)\n")
print("Made by `scripts/rigs.sh`: each rig is config/sim.ini with the [stereo] keys below changed (lsm-sim --set); the")
print("scenes are simulated with it and built with the shipped CS configuration, nothing retuned.")
print("Metrics: primary rule (UNKNOWN counted as marked unsafe), per cell on the cells the ground")
print("truth sees, as in docs/RESULTS.md; drop-offs: lip points with a BELOW_GROUND or")
print("DROP_OFF_EDGE cell within 0.15 m.\n")
print("| rig | camera | f * B [px m] | lsm-build --set | scene | fps (median) | disparities up to [px] | TN | FN | PR | coverage | ramp slope error [deg] | drop-offs (lip points within 0.15 m) | floor check: pitch [deg], applied |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
import math
for r in runs:
    name, scene, sim_cfg, sets = r.split("|")
    c = configparser.ConfigParser(inline_comment_prefixes=("#", ";", "//"))  # lsm-sim's sim.ini: the parameters it used
    c.read(sim_cfg)
    st = c["stereo"]
    w, h, fov, b, z = int(st["width"]), int(st["height"]), float(st["hfov_deg"]), float(st["baseline_m"]), float(st["z_m"])
    f = w / 2 / math.tan(math.radians(fov / 2))
    j = json.load(open(f"{out}/maps/{name}/{scene}/report.json"))
    m = j["metrics"]["metrics"]
    ramp = j.get("ramps", {}).get("median_abs_error_deg")
    drops = ", ".join(f"{d['height_m']:.2f} m: {'yes' if d['detected'] else 'no'} ({d['lip_points_within_0_15m']}/{d['lip_points']})"
                      for d in (j["dropoffs"] if isinstance(j["dropoffs"], list) else j["dropoffs"].get("instances", [])))
    search = j.get("stereo_search", {}).get("max_disparity_px", "-")
    cal = j.get("camera_calibration")
    check = f"{cal['pitch_deg']:+.2f}, {'yes' if cal['applied'] else 'no'}" if cal else "-"
    print(f"| {name} | {w}x{h}, {fov:g} deg, B {b:g} m, height {z:g} m | {f * b:.1f} | {('`' + sets + '`') if sets else '-'} | {scene} | "
          f"{j['frames_per_second_median']:.1f} | {search if search == '-' else int(search)} | {m['tn_pct']:.1f} | {m['fn_pct']:.1f} | {m['pr_pct']:.1f} | {m['coverage_pct']:.1f} | "
          f"{'-' if ramp is None else f'{ramp:.1f}'} | {drops or 'none'} | {check} |")
print("\nThe floor check ([camera_calibration], README lsm-build) measures each simulated camera, whose")
print("recorded mounting is exact, against the floor of the first 10 frames; within its 1 deg dead band nothing is applied.")
print("\nCommand: `scripts/rigs.sh` (LSM_RIG_SCENES picks the scenes).")
EOF
if [ -z "${LSM_NO_DOCS:-}" ]; then cp "$OUT/rigs.md" "$ROOT/docs/RIGS.md"; echo "rigs: wrote $ROOT/docs/RIGS.md"; else echo "rigs: $OUT/rigs.md"; fi
