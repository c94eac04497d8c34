#!/usr/bin/env bash
# Reproduces docs/DISPARITY_SIM.md: lsm's disparity methods on frames of the seven simulated scenes,
# scored against the renderer's own disparity (lsm-sim [ground_truth] disparity_every_n writes every
# n-th frame as a Middlebury v2 scene: groundtruth.png 16-bit / 256, nonocc / all / disc masks).
# Unlike Middlebury's fronto-parallel scenes these frames show what a robot's camera sees: a floor
# slanted in disparity, lips of drops, posts against the sky. The signed error (bias) is the point:
# a matcher whose mean disparity on the floor is too small puts the floor too low in the map.
#   scripts/sim_disparity.sh [OUT_DIR]      (default: results/sim_disparity)
# LSM_SIM_DISP_FRAMES (default 150: the first 10 s of each route), LSM_SIM_DISP_EVERY (default 25),
# LSM_NO_BUILD=1 (use the existing build), LSM_NO_DOCS=1 (table only in OUT/sim_disparity.md).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results/sim_disparity}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
FRAMES="${LSM_SIM_DISP_FRAMES:-150}"
EVERY="${LSM_SIM_DISP_EVERY:-25}"
SCENES=(ramp auditorium fence plants sidewalk stairs office)
[ -n "${LSM_NO_BUILD:-}" ] || "$ROOT/scripts/build.sh" >/dev/null
mkdir -p "$OUT/sim" "$OUT/eval"
OUT="$(cd "$OUT" && pwd)"
for s in "${SCENES[@]}"; do
  # (re)simulated when missing or older than the rig.txt files lsm-eval passes on to the method
  if [ ! -f "$OUT/sim/$s/gt/disparity/STEREO_000000/rig.txt" ]; then
    echo "sim_disparity: simulating $s ($FRAMES frames, every $EVERY-th with its disparity)"
    "$BIN/lsm-sim" --scene "$ROOT/config/scenes/$s.yaml" --out "$OUT/sim/$s" --quiet --frames "$FRAMES" \
      --set "ground_truth/disparity_every_n=$EVERY" | tail -n 1
  fi
done

# name|method|config|extra flags   (config paths relative to the repository root; every run keeps the
# config's disparity search, 64 for the simulated rig, as lsm-build does)
RUNS=(
  "bm|bm|config/stereo-bm.ini|"
  "sgbm 3way (shipped)|sgbm|config/build-cs.ini|"
  "sgbm 5-path|sgbm|config/build-cs.ini|--set sgbm_mode=sgbm"
  "sgbm 8-path|sgbm|config/build-cs.ini|--set sgbm_mode=hh"
  "sgbm hh4|sgbm|config/build-cs.ini|--set sgbm_mode=hh4"
  "sgbm 3way, mean with upside down|sgbm|config/build-cs.ini|--set updown_check=true --set updown_max_diff_px=16"
  "sgbm 3way, ground_shift|sgbm|config/build-cs.ini|--set ground_shift=true"
)
if "$BIN/lsm-eval" disparity --list-methods | grep -qx ss; then
  RUNS+=("ss (world planes, shipped)|ss|config/build-ss.ini|")
  RUNS+=("ss (disparity planes)|ss|config/build-ss.ini|--set plane_model=disparity")
fi
ARGS=()
i=0
for r in "${RUNS[@]}"; do
  IFS='|' read -r name method config extra <<< "$r"
  echo "sim_disparity: $name"
  for s in "${SCENES[@]}"; do
    # shellcheck disable=SC2086  # $extra holds whole flags
    (cd "$ROOT" && "$BIN/lsm-eval" disparity --middlebury "$OUT/sim/$s/gt/disparity" --config-ndisp --method "$method" --config "$config" $extra \
      --json "$OUT/eval/$i-$s.json") > "$OUT/eval/$i-$s.txt" 2> >(grep -v 'iCCP' >&2)
  done
  ARGS+=("$r")
  i=$((i + 1))
done

python3 - "$OUT" "$FRAMES" "$EVERY" "${ARGS[@]}" > "$OUT/sim_disparity.md" <<'EOF'
import json, sys
out, frames, every, runs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
scenes = ["ramp", "auditorium", "fence", "plants", "sidewalk", "stairs", "office"]

def pooled(items, mask):
    # counts over every frame: bad / evaluated, errors weighted by the pixels with an estimate
    ev = sum(x[mask]["evaluated"] for x in items)
    bad = sum(x[mask]["bad"] for x in items)
    est = sum(x[mask]["evaluated"] - x[mask]["missing"] for x in items)
    mae = sum(x[mask]["mae_px"] * (x[mask]["evaluated"] - x[mask]["missing"]) for x in items)
    bias = sum(x[mask]["bias_px"] * (x[mask]["evaluated"] - x[mask]["missing"]) for x in items)
    return {"bad": 100.0 * bad / max(ev, 1), "cov": 100.0 * est / max(ev, 1), "mae": mae / max(est, 1), "bias": bias / max(est, 1)}

res = []
for i, r in enumerate(runs):
    name, method, config, extra = r.split("|")
    per = {s: json.load(open(f"{out}/eval/{i}-{s}.json"))["scenes"] for s in scenes}
    allf = [f for s in scenes for f in per[s]]
    times = sorted(f["time_ms"] for f in allf)
    res.append((name, method, config, extra, per, allf, times[len(times) // 2]))
n = len(res[0][5])
p = print
p("# Disparity accuracy on simulated frames")
p()
p(f"Made by `scripts/sim_disparity.sh`: the first {frames} frames of each of the seven shipped scenes simulated with")
p(f"`lsm-sim --set ground_truth/disparity_every_n={every}` ({n} frames, 640 x 480, the shipped rig of config/sim.ini), each")
p("scored by `lsm-eval disparity --middlebury <sim>/gt/disparity --config-ndisp` against the renderer's disparity")
p("(f B / z of each pixel centre's hit, exact to 1/256 px). Bad pixels: |d_est - d_gt| > 1 px, a pixel without an")
p("estimate counts as bad; nonocc: seen by both cameras; disc: within 2 px of a jump of more than 1 px (the lip of a")
p("drop, an object's outline). Error and bias (mean of d_est - d_gt; negative = too far, so a floor too low) over the")
p("nonocc pixels with an estimate. Pooled over all frames (counts summed). Each frame's `rig.txt` gives the method")
p("the rig (`setRig()`, as lsm-build does), which SS's world planes and `ground_shift` need.")
p()
p("| method | config | nonocc bad % | disc bad % | all bad % | mean abs error [px] | bias [px] | coverage % | time [ms] |")
p("|---|---|---|---|---|---|---|---|---|")
for name, method, config, extra, per, allf, t in res:
    a, d, l = pooled(allf, "nonocc"), pooled(allf, "disc"), pooled(allf, "all")
    cfg = f"`{config}`" + (f" `{extra}`" if extra else "")
    p(f"| {name} | {cfg} | {a['bad']:.1f} | {d['bad']:.1f} | {l['bad']:.1f} | {a['mae']:.3f} | {a['bias']:+.3f} | {a['cov']:.1f} | {t:.0f} |")
p()
p("Bias per scene [px] (nonocc, pooled over the scene's frames):")
p()
p("| method | " + " | ".join(scenes) + " |")
p("|---|" + "---|" * len(scenes))
for name, method, config, extra, per, allf, t in res:
    p(f"| {name} | " + " | ".join(f"{pooled(per[s], 'nonocc')['bias']:+.2f}" for s in scenes) + " |")
p()
p("Time: median over the frames of one `compute()` on this machine (2 shared cores).")
p()
p("Command: `scripts/sim_disparity.sh` (LSM_SIM_DISP_FRAMES, LSM_SIM_DISP_EVERY pick the frames).")
EOF
if [ -z "${LSM_NO_DOCS:-}" ]; then cp "$OUT/sim_disparity.md" "$ROOT/docs/DISPARITY_SIM.md"; echo "sim_disparity: wrote $ROOT/docs/DISPARITY_SIM.md"; else echo "sim_disparity: $OUT/sim_disparity.md"; fi
