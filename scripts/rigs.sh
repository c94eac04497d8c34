#!/usr/bin/env bash
# Other stereo rigs: simulates scenes with camera variants of config/sim.ini, builds each map with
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

# name|sim.ini edits (sed expressions on config/sim.ini's [stereo] keys)|lsm-build --set overrides
RIGS=(
  "default||"
  "wide-baseline-low|s/^baseline_m .*/baseline_m = 0.24/;s/^z_m            = 1.2/z_m = 0.8/|"
  "hd-80deg|s/^width .*/width = 1280/;s/^height .*/height = 720/;s/^hfov_deg .*/hfov_deg = 80/|"
  "hd-80deg-scaled-640|s/^width .*/width = 1280/;s/^height .*/height = 720/;s/^hfov_deg .*/hfov_deg = 80/|stereo_rectify/max_width_px=640"
)
RUNS=()
for r in "${RIGS[@]}"; do
  IFS='|' read -r name edits sets <<< "$r"
  sim_cfg="$OUT/sim-$name.ini"
  if [ -n "$edits" ]; then sed -e "$edits" "$ROOT/config/sim.ini" > "$sim_cfg"; else cp "$ROOT/config/sim.ini" "$sim_cfg"; fi
  # rigs that differ only in lsm-build overrides share the simulation
  sim_key=$(md5sum < "$sim_cfg" | cut -c1-8)
  for s in "${SCENES[@]}"; do
    sim="$OUT/sim/$sim_key/$s"
    if [ ! -f "$sim/$s.rawlog" ]; then
      echo "rigs: simulating $s for $name"
      "$BIN/lsm-sim" --scene "$ROOT/config/scenes/$s.yaml" --config "$sim_cfg" --out "$sim" --quiet | tail -n 1
    fi
    set_args=()
    for o in $sets; do set_args+=(--set "$o"); done
    echo "rigs: building $s on $name"
    "$BIN/lsm-build" --rawlog "$sim/$s.rawlog" --config "$ROOT/config/build-cs.ini" --out "$OUT/maps/$name/$s" --gt "$sim/gt" \
      --quiet ${set_args[@]+"${set_args[@]}"} > "$OUT/maps/$name-$s.log" 2>&1 || { echo "rigs: lsm-build failed, see $OUT/maps/$name-$s.log"; exit 1; }
    RUNS+=("$name|$s|$sim_cfg|$sets")
  done
done

python3 - "$OUT" "${RUNS[@]}" > "$OUT/rigs.md" <<'EOF'
import configparser, json, sys
out, runs = sys.argv[1], sys.argv[2:]
print("# Other stereo rigs (method cs, config/build-cs.ini as shipped)\n")
print("Made by `scripts/rigs.sh`: each rig is config/sim.ini with the [stereo] keys below changed; the")
print("scenes are simulated with it and built with the shipped CS configuration, nothing retuned.")
print("Metrics: primary rule (UNKNOWN counted as marked unsafe), per cell on the cells the ground")
print("truth sees, as in docs/RESULTS.md; drop-offs: lip points with a BELOW_GROUND or")
print("DROP_OFF_EDGE cell within 0.15 m.\n")
print("| rig | camera | f * B [px m] | lsm-build --set | scene | fps (median) | disparities up to [px] | TN | FN | PR | coverage | ramp slope error [deg] | drop-offs (lip points within 0.15 m) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
import math
for r in runs:
    name, scene, sim_cfg, sets = r.split("|")
    c = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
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
    print(f"| {name} | {w}x{h}, {fov:g} deg, B {b:g} m, height {z:g} m | {f * b:.1f} | {('`' + sets + '`') if sets else '-'} | {scene} | "
          f"{j['frames_per_second_median']:.1f} | {search if search == '-' else int(search)} | {m['tn_pct']:.1f} | {m['fn_pct']:.1f} | {m['pr_pct']:.1f} | {m['coverage_pct']:.1f} | "
          f"{'-' if ramp is None else f'{ramp:.1f}'} | {drops or 'none'} |")
print("\nCommand: `scripts/rigs.sh` (LSM_RIG_SCENES picks the scenes).")
EOF
if [ -z "${LSM_NO_DOCS:-}" ]; then cp "$OUT/rigs.md" "$ROOT/docs/RIGS.md"; echo "rigs: wrote $ROOT/docs/RIGS.md"; else echo "rigs: $OUT/rigs.md"; fi
