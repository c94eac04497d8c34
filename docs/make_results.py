#!/usr/bin/env python3
"""Writes docs/RESULTS.md from the outputs of scripts/results.sh (lsm-eval JSON and report.json)."""
import json
import sys

out, methods = sys.argv[1], sys.argv[2:]
SCENES = ["ramp", "auditorium", "fence", "plants", "sidewalk", "stairs", "office"]
KEYS = [("TP", "tp_pct"), ("TN", "tn_pct"), ("FP", "fp_pct"), ("FN", "fn_pct"), ("PR", "pr_pct"), ("RC", "rc_pct"), ("Coverage", "coverage_pct")]


def fmt(v):
    return "-" if v is None else f"{v:.1f}"


def dropoff_table(m, with_frontal):
    """Per drop-off instance of method m: latency and detection distance (2008 §VII) from report.json."""
    print("| scene | drop-off | height [m] | " + ("frontal | " if with_frontal else "") + "latency [frames] | detection distance [m] |")
    print("|---|---|---|---|---|" + ("---|" if with_frontal else ""))
    for s in SCENES:
        r = json.load(open(f"{out}/maps/{m}/{s}/report.json"))
        frontal = {d["id"]: d["frontal"] for d in r.get("md_dropoffs", {}).get("per_dropoff", [])}
        for d in r.get("dropoffs", []):
            dist = d.get("detection_distance_m")
            fr = ("yes" if frontal.get(d["id"]) else "no") + " | " if with_frontal else ""
            print(f"| {s} | {d['id']} | {d['height_m']:.2f} | {fr}{d.get('latency_frames', '-')} | {'-' if dist is None else f'{dist:.1f}'} |")


print("# Results\n")
print("Every number on this page is produced by `scripts/results.sh` (it simulates the seven shipped scenes")
print("with `lsm-sim`, builds each map with `lsm-build`, and scores it with `lsm-eval cells`). Machine: 2 cores.\n")
print("Metrics as in the 2008 paper, Table II, per cell on the cells the ground truth marks visible;")
print("primary rule: an UNKNOWN prediction counts as marked unsafe (so TP + FN = 100); the paper-style")
print("columns leave UNKNOWN predictions out (the paper's own reading, TP + FN < 100).\n")
print("For reference, the 2008 paper's Table II (four real campus sequences, paper's reading):")
print("CS: TP 84, TN 73, FP 18, FN 7, PR 81, RC 93; SS: TP 71, TN 82, FP 12, FN 5, PR 92, RC 93.")
print("Issue 3's targets for CS: PR >= 81, RC >= 93, FN <= 7 (aim PR >= 90, RC >= 95, FN <= 3); ramps GROUND")
print("with slope within 2 deg; every drop-off >= 0.10 m with BELOW_GROUND or DROP_OFF_EDGE cells within")
print("0.15 m of its edge. The tables below say where lsm meets them and where it does not.\n")
for m in methods:
    if m == "md":
        print("## Method `md` (motion cue alone)\n")
        print("Its map has only DROP_OFF_EDGE and UNKNOWN cells, so cell metrics say nothing; per drop-off")
        print("(2008 §VII): latency = frames from the lip's first sight (within the truth's visibility range) to")
        print("the first motion-grid drop-off cell within 0.15 m of it; detection distance = robot to lip then.\n")
        dropoff_table(m, with_frontal=True)
        print()
        continue
    ev = json.load(open(f"{out}/maps/{m}/eval.json"))
    runs = {r["name"]: r for r in ev["runs"]}
    print(f"## Method `{m}`\n")
    print("| metric | " + " | ".join(SCENES) + " | average | pooled |")
    print("|---|" + "---|" * (len(SCENES) + 2))
    for label, key in KEYS:
        row = [fmt(runs[s]["metrics"][key]) for s in SCENES if s in runs]
        print(f"| {label} | " + " | ".join(row) + f" | {fmt(ev['average']['metrics'][key])} | {fmt(ev['pooled']['metrics'][key])} |")
    # PR counts cells, so it depends on how many of the scored cells are unsafe in the truth.
    share = [100.0 * runs[s]["counts"]["truth_unsafe"] / runs[s]["counts"]["scored"] for s in SCENES if s in runs]
    pooled = 100.0 * sum(runs[s]["counts"]["truth_unsafe"] for s in SCENES if s in runs) / sum(runs[s]["counts"]["scored"] for s in SCENES if s in runs)
    print("| Unsafe in truth | " + " | ".join(fmt(v) for v in share) + f" | {fmt(sum(share) / len(share))} | {fmt(pooled)} |")
    print("\nPaper style (UNKNOWN left out):\n")
    print("| metric | " + " | ".join(SCENES) + " | average |")
    print("|---|" + "---|" * (len(SCENES) + 1))
    for label, key in [("TP", "tp_pct"), ("TN", "tn_pct"), ("FP", "fp_pct"), ("FN", "fn_pct"), ("PR", "pr_pct"), ("RC", "rc_pct")]:
        row = [fmt(runs[s]["paper_style"][key]) for s in SCENES if s in runs]
        print(f"| {label} | " + " | ".join(row) + f" | {fmt(ev['average']['paper_style'][key])} |")
    print("\nPer scene, from each `report.json`:\n")
    print("| scene | frames | fps (median) | ATE rmse [m] | ramp slope error [deg] | drop-offs detected (lip points within 0.15 m) | latency unsafe cells [frames] |")
    print("|---|---|---|---|---|---|---|")
    for s in SCENES:
        r = json.load(open(f"{out}/maps/{m}/{s}/report.json"))
        ate = r.get("pose", {}).get("ate", {}).get("rmse_m")
        ramp = r.get("ramps", {}).get("median_abs_error_deg")
        drops = ", ".join(f"{d['height_m']:.2f} m: {'yes' if d['detected'] else 'no'} ({d['lip_points_within_0_15m']}/{d['lip_points']})" for d in r.get("dropoffs", [])) or "none"
        lat = r.get("latency", {}).get("median_frames")
        print(f"| {s} | {r['frames_processed']} | {r['frames_per_second_median']:.1f} | {fmt(ate) if ate is None else f'{ate:.3f}'} | {fmt(ramp)} | {drops} | {fmt(lat)} |")
    print("\nPer drop-off instance (2008 §VII): latency = frames from the lip's first sight to its first")
    print("BELOW_GROUND / DROP_OFF_EDGE cell within 0.15 m; detection distance = robot to lip at that frame.\n")
    dropoff_table(m, with_frontal=False)
    if "md" in m:
        print("\nMotion cue per drop-off (the motion grid's instances against the true lips: detected = a motion")
        print("cell within 0.15 m; localization = median distance to the lip of the motion cells within 0.5 m;")
        print("false = motion instances farther than 0.5 m from every lip):\n")
        print("| scene | true drop-offs | detected | frontal (robot drives at the lip) | frontal detected | localization [m] | false drop-offs |")
        print("|---|---|---|---|---|---|---|")
        for s in SCENES:
            r = json.load(open(f"{out}/maps/{m}/{s}/report.json"))
            md = r.get("md_dropoffs")
            if not md:
                continue
            loc = ", ".join(f"{d['localization_error_m']:.2f}" for d in md["per_dropoff"] if d["detected"] and d["localization_error_m"] is not None) or "-"
            print(f"| {s} | {md['true_dropoffs']} | {md['detected']} | {md.get('frontal', '-')} | {md.get('frontal_detected', '-')} | {loc} | {md['false_dropoffs']} |")
    print()

print("## Speed per stage (median ms per frame, from each report.json)\n")
stages = ["rectify", "disparity", "ss_segmentation", "ss_initial_disparity", "ss_plane_fit", "ss_clustering_support", "ss_cost", "ss_graph_cut",
          "points", "voxel_insert", "evidence_insert", "motion", "safety", "safety_columns", "safety_analysis", "frame_total"]
print("| method | " + " | ".join(stages) + " | fps |")
print("|---|" + "---|" * (len(stages) + 1))
for m in methods:
    vals = {k: [] for k in stages}
    fps = []
    for s in SCENES:
        r = json.load(open(f"{out}/maps/{m}/{s}/report.json"))
        fps.append(r["frames_per_second_median"])
        for k in stages:
            if k in r["timing"]:
                vals[k].append(r["timing"][k]["median_ms"])
    med = lambda v: sorted(v)[len(v) // 2] if v else None
    print(f"| {m} | " + " | ".join(fmt(med(vals[k])) for k in stages) + f" | {fmt(med(fps))} |")
print()

print("""## Reading the numbers (CS, December 2026)

- **Pose** is not the problem: ICP-SLAM with the corridor fusion keeps the ATE at 4-57 mm on every
  scene (sidewalk, with one long wall and little else, is the worst).
- **Recall** of hazards is high where the hazard is seen (ramp, fence, office); it drops where a small
  drop-off's lower side is barely visible (auditorium's 12-13 cm steps: the lower floor is partly taken
  for level ground) and on sidewalk, where stereo noise on the 15 cm curb leaves part of the lip unmarked.
  Seen from afar, a lip comes out as a band of cells mixing both levels; fitted by one shallow plane it
  passed for an incline or level floor and carried reachability down. Regions whose cells span more
  height than their plane rises (by 4 cm for inclines, 6 cm for level regions, `[safety]
  incline_excess_m` / `level_excess_m`, December 21) no longer do: auditorium's FN 37.2 -> 28.8 %,
  fence 6.5 -> 4.6, plants 11.5 -> 9.7; the average 14.2 -> 12.5. GROUND specks of up to 5 cells
  amid one hazard now take it (`max_ground_speck_cells`: stray voxels at floor level over stairs'
  landing, 1 m down): stairs 13.1 -> 10.6 %, the average 12.5 -> 11.6. Beyond a lip, stereo blurs
  the lower side up towards the upper level; the 2009 rules called those cells (unreachable, 3-10 cm
  below the reference) level ground cut off from the robot. Those within 0.1 m of BELOW_GROUND now
  take it (`lower_blur_m`, December 22): auditorium's FN 26.5 -> 19.1 %, stairs 10.7 -> 4.1,
  plants 8.4 -> 6.0, the average 11.4 -> 8.9, at a cost of 1.3 points of TN (fence 51.9 -> 48.4).
  Auditorium's remaining FN is mostly its seating floor and foyer taken for level ground where no
  BELOW_GROUND cell is near (the lower side seen only far away). Since the local window reaches
  10 m ahead (below) more of the far foyer is seen at all; unknown before, it counted as marked
  unsafe, and part of it now reads as floor: auditorium's FN 19.1 -> 23.7 %, the average 8.9 -> 9.5.
  Since the end of December 22, SGBM's P1 is 150 instead of OpenCV's 200 (a lower P1 lets the
  floor's slant in disparity and a lip's jump through; `[stereo_cs] sgbm_p1`), the run's map takes
  decayed label votes (`[build] label_vote_decay = 0.8`: a cell's label no longer flips with the
  last window) and a too-steep region that only falls away from the ground is a drop's blurred lip
  (DROP_OFF_EDGE, then BELOW_GROUND), no longer an obstacle: FN 9.5 -> 7.8 % (auditorium 23.7 ->
  14.4), RC 90.5 -> 92.2, pooled FN 5.7, for TN 68.2 -> 67.8, PR unchanged at 51.6. Alone, P1 150
  gave 67.6 / 7.9 / 51.3 (TN / FN / PR), the votes 68.8 / 9.5 / 52.0, the lip rule 68.1 / 9.4 /
  51.6; the truth's DROP_OFF_EDGE cells that the map labels DROP_OFF_EDGE went from 0 to 96 % on
  stairs and 0 to 40 % on ramp (ABOVE_GROUND before).
- **Drop-offs**: every one of at least 0.10 m has BELOW_GROUND or DROP_OFF_EDGE cells within
  0.15 m of its lip, ramp's 0.77 m drop (at the landing's far end, 7 m beyond the route's end,
  behind the railing; 4 of 4 lip points, first at 9.6 m) and plants' lateral 0.15 m drop (4 of 68
  points) included. Until December 22 the local window, 10 m long and centred 4 m ahead, moved only
  when the robot was a quarter window (2.5 m) off, so it reached 6.5-9 m ahead and a lip was marked
  when it came into the window: the 0.77 m drop was never in it while seen. Centred 5 m ahead and
  moved every 0.5 m (`[build] window_ahead_m`, `window_recentre_m`), it reaches 10 m, the truth's
  visibility range: latency of the drop-offs (cs) ramp 12 / -, auditorium 4 / 135, fence 55,
  stairs 77 frames -> 12 / 17, 4 / 62, 9, 3 (and with P1 150, above, 16 / 18, 3 / 14, 14, 5;
  sidewalk 28 / 37 -> 2 / 35); median latency of unsafe cells ramp 57 -> 14,
  auditorium 69 -> 13, fence 64 -> 27 frames. The points seen 8-10 m away carry that gain and also
  the regression: limiting them to 8 m keeps the latency as before (stairs 65, fence 56 frames).
  Sidewalk's curb cut is the price: its lower half now joins the street (241 of its 600 cells
  BELOW_GROUND, 586 GROUND before), and the median slope error of the cut's GROUND cells, half of
  them now flat, went from 0.4 to 4.4 deg; with P1 150 (above) it is 1.1 deg, the ramp scene's
  0.4. Along plants' drop the
  map has a strip of GROUND and then of ABOVE_GROUND (the blurred riser) on the lower side before
  the BELOW_GROUND cells, so it is marked late (133 frames, 4.5 m away); cs+md marks more of it
  (the motion cue). Drop-off edges are also found across a lip's descending blur since December 21
  (README, lsm-build): more lip points with an unsafe cell within 0.15 m (stairs 4 -> 10 of 10,
  sidewalk's second drop 1 -> 10 of 32), the cell metrics unchanged to 0.1.
- **Precision** is the main shortfall. PR counts cells, so it falls with the share of unsafe cells in
  the truth (the `Unsafe in truth` row): on sidewalk about 2 % of the scored cells are unsafe, so
  even a few per cent of safe cells marked unsafe (or left UNKNOWN) bring PR under 10 %, and the
  per-sequence average PR is pulled down by sidewalk and office whatever the other scenes do. Causes,
  in order of cells lost: (1) cells the cameras saw but the map never labelled (UNKNOWN counts as
  marked unsafe in the primary rule; compare the coverage row), mostly surfaces 6-10 m away or seen
  only through gaps (grass behind fence's pickets); (2) on sidewalk the street is reachable through
  the curb cut in the truth, but CS joins the cut to both levels in a minority of the frames that see
  it (it is seen from 3-6 m only, never close), and the street in front of the final pose is seen only
  after the turn, when the cut has left the local window, so the street comes out BELOW_GROUND. The
  run-long memory of reachability verdicts (`prior_seed_fraction`, December 21) keeps surfaces
  reached over a ramp reachable after the ramp leaves the window (ramp: TN 68.6 -> 71.6 %) but cannot
  mend a street that was reached in too few frames; (3) phantom obstacles from stereo mismatches near depth edges (table legs, pickets,
  the ramp's railing) that survive the 3-hit occupancy threshold.
- **Camera mounting** (`[camera_calibration]`, December 22): every run first fits the floor of its
  first 10 frames (matched in SGBM's symmetric `hh4` mode) to check the recorded cameraPose. The
  seven scenes' simulated mounting is exact and the check reads -0.4 to +0.3 deg, inside its
  1 deg dead band, so none of these maps is corrected. Recorded 2 deg off, the average TN falls to
  46.1 % uncorrected; corrected, 68.0 (FN 9.0), as with the true mounting, 68.1 / 8.9 (README, lsm-build).
  The map's own matcher (3way) tilts the floor by up to 1.9 deg (it aggregates from above only);
  matched upside down too (`[stereo_cs] updown_check`) it does not, but the analysis' thresholds
  were set on the tilted floor (FN 11.4 -> 13.8 %, measured before `lower_blur_m`), so that stays off.
  `[stereo_cs] ground_shift` (December 22) shifts each right-image row by the floor's disparity
  before matching, so SGBM follows the floor: on the renderer's disparity 3way's bias goes from
  -0.45 to -0.10 px and its bad pixels from 51.5 to 41.9 % (docs/DISPARITY_SIM.md), at no cost in
  time; but it pulls a drop's lower side up with the floor (plants' FN 5.3 -> 20.8 %, average TN /
  FN 68.2 / 9.5 -> 71.6 / 13.9), so it is off too.
- **Ramps** are GROUND with the right slope since the column heights come from the densest
  range-weighted points (ramp 0.3 deg, sidewalk's curb cut 0.4 deg off; the top voxel's mean gave
  5 cm terraces, 7 deg off, and the ramp and its landing ABOVE_GROUND). The same change blurs a
  drop's lip outwards by a cell or two, which costs auditorium's 12-13 cm drops recall (70 -> 63 %).
- **Latency** (median frames from first sight to the first correct unsafe label) is 4-14 frames on
  five scenes and 27 / 42 on fence / plants, whose hazards are first seen far away and, in plants'
  case, sideways (40-70 frames on four scenes before the window change above).
- **SS+MD** (segmentation stereo, evidence grids, §VI rules, motion cue fused): the plane-based
  depth is far cleaner than CS's per-pixel SGBM on the floor (ramp: PR 86 / RC 94 against CS's
  65 / 99), but the §VI height bands have no reachability: the ramp's upper part and the sidewalk's
  street (reachable through the curb cut in the truth) come out ABOVE / BELOW_GROUND, and walls'
  feet and table undersides cost precision indoors. Rule 7 (GROUND beside BELOW_GROUND ->
  DROP_OFF_EDGE, beyond the paper) raised SS's RC from 83.0 to 85.2 (December 21); SS's planes carry
  the upper floor over the strip a lip hides, so its edges can lie up to ~0.5 m past the lip. Two
  more departures (README, SS; December 21, later): thin segments get the vertical plane facing the
  camera, and segments with under 30 % valid initial disparity get no estimate. Together they took
  SS from PR 60.7 / RC 85.2 to 64.4 / 86.7 (paper style 66.4 / 83.7 -> 72.1 / 85.0): the sky no
  longer takes poles' planes (plants' stars of phantom obstacles), at the cost of later labels for
  far obstacles (fence's and plants' latency of unsafe cells). Which drop-offs SS marks within
  0.15 m hangs on one or two lip cells: this run has ramp's 0.35 m drop at 7.9 m, fence's and
  plants', and misses stairs', ramp's 0.77 m and sidewalk's second. The 10 m window (above) gave SS
  TN 83.4 -> 84.0, PR 64.4 -> 65.6, FN 13.3 -> 13.9 and ramp's median unsafe-cell latency 51 -> 10
  frames.
- **Motion cue** (dense band alignment and parallax-scaled gates, December 15): it detects every
  frontal drop (6 of 6) and no lateral one, as in the paper, localized within 0.05 m except on
  sidewalk, with at most one false drop-off per sequence (the `cs+md` table). Sidewalk's frontal
  drop counts as detected through the curb cut's side, where that drop's polyline begins, hence its
  0.27 m: the stretch of curb the robot turns to face at the end is never in the image while the robot
  moves towards it (the image's lower edge meets the ground 1.27 m ahead of the camera, the lip is
  1.1 m from it after the turn), and a pure rotation gives the cue no parallax. It first flags a drop
  4-11 m away (the `md` table), so its latency from the lip's first sight at the truth's 10 m range is
  tens of frames, far from the issue's 10. A longer frame gap and a lower band-NCC bound did not
  extend the range. On plants (first flag at 3.9 m, target 4 m) the robot turns to face the lip only
  4.5 m from it; from 4.44 m on the lip is measured in every frame with delta_ab 1.0-1.6 px (threshold
  0.37), but the below-side gate rejects 8 of the first 11 frames because the frame's ground offset
  swings between -1.0 and +1.8 px. Relaxing the gate (no offset, or either reference) flags it at
  4.3 m but adds false drop-offs on ramp or sidewalk (2 on sidewalk), so it stays.
- **Speed**: the per-stage table above comes from this results run (2-core host, `[build]
  stereo_jobs = 2`). With two stereo jobs, two frames are prepared at a time, so `disparity` and
  the `ss_*` steps (wall time per frame) overlap each other and show up longer than the frame
  period. lsm-build decodes the rawlog's PNG images on the same two cores (about 4.6 ms per
  640x480 image as lsm-sim writes them since December 21, zlib's RLE strategy; 5.9 ms with the
  default strategy). After the voxel insertion gathered each step's points per voxel (BM_Insert
  18.5-20 -> 14.4 ms, December 21) CS's median frame went from 17.3-21.3 to 20.4-25.0 frames/s
  on the seven scenes in one results run and 18.9-23.9 in the next (same code, the shared host
  busier); this table's run (December 22, later) gives 19.0-24.8 (auditorium's 19.0 the one under
  20; 18.9-25.7 in the day's earlier runs): the 20 frames/s target is met on six scenes of seven
  here, and the rate varies by about 1.5-3 frames/s between runs with the host's load.
  SS went from 15.0-16.2 to 19.0-20.8 frames/s in the same step, mostly because lsm-build now keeps
  freed large blocks instead of unmapping them (`lsm::retainFreedMemory`; on ramp, the same binary
  with and without it: 15.4-16.7 -> 19.5-19.7 frames/s, `ss_segmentation` 80-83 -> 42 ms);
  `bench_pipeline` (docs/BENCHMARKS.md, `scripts/benchmarks.sh`) gives the CS frame rate with the
  images already decoded (a live camera; target 20) and with the decoding sharing the cores.
  Targets: cs 20 frames/s (issue 3, a live camera: see BENCHMARKS.md), ss and ss+md 10 frames/s.
""")
