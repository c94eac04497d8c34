#!/usr/bin/env bash
# Reproduces docs/DISPARITY.md: every registered disparity method of lsm on the four Middlebury v2
# scenes (../shared/data/middlebury_v2) with `lsm-eval disparity`, next to the published numbers
# listed in ../shared/data/README.md.
#   scripts/disparity_results.sh [OUT_DIR]      (default: results/disparity)
# Runs: bm (config/stereo-bm.ini), sgbm (config/build-cs.ini [stereo_cs]), and ss when
# `lsm-eval disparity --list-methods` lists it (config: $LSM_SS_CONFIG, default config/build-ss.ini,
# with plane_model = disparity: Middlebury has no rig);
# bm and sgbm once more with the two settings the Middlebury images call for (min_texture = 0:
# noise-free images; pad_left_border = true: the benchmark scores the leftmost columns).
# Each scene searches its own ndisp (rounded up to 16). LSM_BUILD_DIR picks the build (default build/).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/results/disparity}"
BIN="${LSM_BUILD_DIR:-$ROOT/build}/bin"
DATA="$ROOT/../shared/data/middlebury_v2"
SS_CONFIG="${LSM_SS_CONFIG:-$ROOT/config/build-ss.ini}"
[ -x "$BIN/lsm-eval" ] || "$ROOT/scripts/build.sh" >/dev/null
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
EVAL=("$BIN/lsm-eval" disparity --middlebury "$DATA" --repeat 3)
TUNED=(--set min_texture=0 --set pad_left_border=true)

# name|method|config|extra flags   (config paths relative to the repository root)
RUNS=("bm|bm|config/stereo-bm.ini|" "sgbm|sgbm|config/build-cs.ini|")
if "$BIN/lsm-eval" disparity --list-methods | grep -qx ss; then
  # Middlebury has no camera rig: SS fits general disparity planes (plane_model = disparity).
  # ss-middlebury: the Middlebury settings given in the comments of config/build-ss.ini (one set for all four scenes).
  SS_MB="--set plane_model=disparity --set seg_k=60 --set seg_min_size=20 --set fit_inlier_px=0.5 --set fit_ransac_iterations=24 --set fit_max_samples=400 --set support_step_px=4 --set cost_sample_step=1 --set max_expansion_cycles=3 --set label_rings=0 --set stereo_cs/min_texture=0 --set stereo_cs/pad_left_border=true --set stereo_cs/uniqueness_ratio=20 --set min_valid_fraction=0 --set refine_band_px=1"
  if [ -f "$SS_CONFIG" ]; then RUNS+=("ss|ss|${SS_CONFIG#"$ROOT/"}|--set plane_model=disparity" "ss-middlebury|ss|${SS_CONFIG#"$ROOT/"}|$SS_MB")
  else echo "disparity_results: ss is registered but $SS_CONFIG does not exist; skipping ss"; fi
fi
RUNS+=("bm-middlebury|bm|config/stereo-bm.ini|${TUNED[*]}" "sgbm-middlebury|sgbm|config/build-cs.ini|${TUNED[*]}")

COMMANDS=()
for r in "${RUNS[@]}"; do
  IFS='|' read -r name method config extra <<< "$r"
  echo "disparity_results: $name"
  # shellcheck disable=SC2086  # $extra holds whole flags
  (cd "$ROOT" && "${EVAL[@]}" --method "$method" --config "$config" $extra --json "$OUT/$name.json" \
    --save-disparity "$OUT/$name") > "$OUT/$name.txt" 2> >(grep -v 'iCCP' >&2)
  COMMANDS+=("lsm-eval disparity --middlebury ../shared/data/middlebury_v2 --repeat 3 --method $method --config $config${extra:+ $extra} --json $name.json")
done

python3 - "$OUT" "$ROOT/../shared/data/README.md" "${#RUNS[@]}" "${RUNS[@]}" "${COMMANDS[@]}" > "$ROOT/docs/DISPARITY.md" <<'EOF'
import json, sys
out, readme, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs, commands = sys.argv[4:4 + n], sys.argv[4 + n:]
scenes = ["tsukuba", "venus", "teddy", "cones"]
published, in_table = [], False
for line in open(readme):
    if line.startswith("| method | tsukuba"):
        in_table = True
        continue
    if in_table:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0].startswith("---"):
            continue
        published.append(cells)
results = []
for r in runs:
    name, method, config, extra = r.split("|")
    j = json.load(open(f"{out}/{name}.json"))
    by = {s["scene"]: s for s in j["scenes"]}
    results.append((name, method, config, extra, by))
p = print
p("# Disparity accuracy on Middlebury v2")
p()
p("Made by `scripts/disparity_results.sh` (lsm-eval disparity). Bad pixels: |d_est - d_gt| > 1 px inside the mask,")
p("a pixel without an estimate counts as bad. Each scene searches its own disparity range (info.txt ndisp,")
p("rounded up to a multiple of 16). Published figures: ../shared/data/README.md (Middlebury v2 table).")
p("`-middlebury` rows: the shipped section with `min_texture = 0` (noise-free images; the shipped threshold")
p("is set for camera noise) and `pad_left_border = true` (the benchmark scores the leftmost columns);")
p("`ss-middlebury` also takes the Middlebury settings in the comments of build-ss.ini. The `ss` row is")
p("build-ss.ini as shipped, whose `min_valid_fraction = 0.3` leaves segments with under 30 % valid")
p("initial disparity without an estimate (against phantom obstacles from the sky on a robot; here they")
p("count as bad pixels, hence its coverage under 100 %).")
p()
p("## nonocc bad pixels [%]")
p()
p("| method | config | tsukuba | venus | teddy | cones | mean |")
p("|---|---|---|---|---|---|---|")
for row in published:
    vals = [float(v) for v in row[1:5]]
    p(f"| {row[0]} | published | " + " | ".join(f"{v:.2f}" for v in vals) + f" | {sum(vals) / 4:.2f} |")
for name, method, config, extra, by in results:
    vals = [by[s]["nonocc"]["bad_percent"] for s in scenes]
    p(f"| lsm {name} | `{config}` | " + " | ".join(f"{v:.2f}" for v in vals) + f" | {sum(vals) / 4:.2f} |")
p()
p("## Every mask, coverage and time (lsm runs)")
p()
p("| run | scene | nonocc % | all % | disc % | mean abs err (nonocc) [px] | coverage (nonocc) % | time [ms] |")
p("|---|---|---|---|---|---|---|---|")
for name, method, config, extra, by in results:
    for s in scenes:
        x = by[s]
        p(f"| {name} | {s} | {x['nonocc']['bad_percent']:.2f} | {x['all']['bad_percent']:.2f} | {x['disc']['bad_percent']:.2f} | "
          f"{x['nonocc']['mae_px']:.3f} | {x['nonocc']['coverage_percent']:.1f} | {x['time_ms']:.1f} |")
p()
p("Time: median of 3 runs of `compute()` on this machine (2 shared cores), images already decoded.")
p()
p("## Commands (from the repository root)")
p()
p("```")
for c in commands:
    p(c)
p("```")
EOF
echo "disparity_results: wrote $ROOT/docs/DISPARITY.md"
