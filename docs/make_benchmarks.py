#!/usr/bin/env python3
"""Renders the measured tables of docs/BENCHMARKS.md from the benchmark binaries' --report JSON files.

    python3 docs/make_benchmarks.py docs/benchmarks/bench_pipeline.report.json docs/benchmarks/bench_voxels.report.json

prints the markdown that scripts/benchmarks.sh puts between the BEGIN/END markers of docs/BENCHMARKS.md.
"""
import json
import sys

STAGES = ["prepare_wait", "image_load", "rectify", "disparity", "points", "voxel_insert", "safety", "safety_columns",
          "safety_analysis", "safety_update", "frame_total"]
MODES = [("prefetch", "prefetch (as lsm-build)"), ("disk", "disk"), ("preloaded", "preloaded (live camera)")]
MAPS = ["octomap", "octomap_discretize", "mrpt", "ours", "ours_no_decorrelate", "ours_no_margin"]


def fmt(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def ratio_range(v, num, den):
    """min-max over the four cloud/state rows of time(num) / time(den)."""
    r = [v["insertion"][c][st][num]["median_ms"] / v["insertion"][c][st][den]["median_ms"]
         for c in ("gt", "sgbm") for st in ("fresh", "steady")]
    return f"{min(r):.1f}-{max(r):.1f}x"


def verdict(p, v):
    pipe = p["pipeline"]
    out = ["### Where the targets stand", ""]
    out.append("- Pipeline >= 20 frames/s: " + "; ".join(
        f"{name} {pipe[k]['frames_per_s_median']:.1f} median ({pipe[k]['frames_per_s_end_to_end']:.1f} end to end, "
        f"{'met' if pipe[k]['met'] else '**not met**'})" for k, name in MODES) + ".")
    t = v["targets"]
    met = all(t[c][st][k]["met"] for c in t for st in t[c] for k in t[c][st])
    out.append(f"- Voxel insertion: OctoMap / ours {ratio_range(v, 'octomap', 'ours')}, MRPT / ours "
               f"{ratio_range(v, 'mrpt', 'ours')} ({'met' if met else '**not met**'} in every cloud and state).")
    out.append(f"- Like for like: `octomap_discretize` / `ours` (one ray per end cell) {ratio_range(v, 'octomap_discretize', 'ours')}; "
               f"`octomap` / `ours_no_decorrelate` (one ray per point) {ratio_range(v, 'octomap', 'ours_no_decorrelate')}; "
               f"`ours_no_decorrelate` / `mrpt` (MRPT's cheaper ray) {ratio_range(v, 'ours_no_decorrelate', 'mrpt')}; "
               f"`ours_no_margin` / `ours` {ratio_range(v, 'ours_no_margin', 'ours')}.")
    return out


def pipeline_section(p):
    out = ["### Whole CS pipeline (`bench_pipeline`, 3 runs of 60 ramp frames per mode)", ""]
    pipe = p["pipeline"]
    out.append("| stage [ms, median (p95)] | " + " | ".join(name for _, name in MODES) + " |")
    out.append("|---|" + "---|" * len(MODES))
    for s in STAGES:
        cells = []
        for key, _ in MODES:
            st = pipe.get(key, {}).get("stages", {}).get(s)
            cells.append("-" if st is None else f"{st['median_ms']:.1f} ({st['p95_ms']:.1f})")
        if any(c != "-" for c in cells):
            out.append(f"| {s} | " + " | ".join(cells) + " |")
    out.append("| **frames/s (median frame)** | " + " | ".join(
        f"**{pipe[k]['frames_per_s_median']:.1f}**" for k, _ in MODES) + " |")
    out.append("| frames/s end to end | " + " | ".join(f"{pipe[k]['frames_per_s_end_to_end']:.1f}" for k, _ in MODES) + " |")
    out.append("| target >= 20 frames/s | " + " | ".join("met" if pipe[k]["met"] else "**not met**" for k, _ in MODES) + " |")
    ss = p.get("safety_steps", {})
    if ss:
        out += ["", f"Safety stage alone on the run's last window (`BM_SafetySteps`): extractColumns "
                    f"{ss['extract_columns_median_ms']:.2f} ms, analyze {ss['analyze_median_ms']:.2f} ms (median)."]
    return out


def voxel_section(v):
    out = ["### Voxel-map insertion (`bench_voxels`, one frame's cloud, same run for every map)", ""]
    fr = v["frames"]
    out.append(f"Clouds: `gt` {fr['gt_points']:,} points, `sgbm` {fr['sgbm_points']:,} points; window "
               f"{v['window']['nx']} x {v['window']['ny']} x {v['window']['nz']} voxels of {v['window']['resolution_m']} m.")
    out += ["", "Median [ms] and time / time of `ours`:", ""]
    out.append("| cloud, state | " + " | ".join(MAPS) + " |")
    out.append("|---|" + "---|" * len(MAPS))
    for cloud in ("gt", "sgbm"):
        for state in ("fresh", "steady"):
            row = v["insertion"][cloud][state]
            cells = []
            for m in MAPS:
                r = row.get(m)
                if r is None:
                    cells.append("-")
                elif m == "ours":
                    cells.append(f"**{r['median_ms']:.1f}**")
                else:
                    cells.append(f"{r['median_ms']:.1f} ({r['ratio_to_ours']:.2f}x)")
            out.append(f"| {cloud}, {state} | " + " | ".join(cells) + " |")
    out += ["", "| cloud, state | OctoMap / ours (target >= 10) | MRPT / ours (target > 1) |", "|---|---|---|"]
    for cloud in ("gt", "sgbm"):
        for state in ("fresh", "steady"):
            t = v["targets"][cloud][state]
            o, m = t["octomap_over_ours"], t["mrpt_over_ours"]
            out.append(f"| {cloud}, {state} | {o['ratio']:.1f}x ({'met' if o['met'] else '**not met**'}) | "
                       f"{m['ratio']:.2f}x ({'met' if m['met'] else '**not met**'}) |")
    mem = {m: v["insertion"]["sgbm"]["steady"][m]["memory_bytes"] / 1e6 for m in ("ours", "mrpt", "octomap")}
    out += ["", f"Memory after the insertion (sgbm, steady): ours {mem['ours']:.1f} MB, MRPT {mem['mrpt']:.1f} MB, "
                f"OctoMap {mem['octomap']:.1f} MB. Window recentre (a quarter-window move): {v['recentre_median_ms']:.2f} ms median."]
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make_benchmarks.py PIPELINE_REPORT.json VOXELS_REPORT.json")
    p = json.load(open(sys.argv[1]))
    v = json.load(open(sys.argv[2]))
    m = p.get("machine", {})
    lines = [f"Machine: {m.get('cpus', '?')} cores ({m.get('cpu', '?')}); 1-minute load average before / after: "
             f"pipeline {p.get('load_average_1min_before', '?')} / {p.get('load_average_1min_after', '?')}, "
             f"voxels {v.get('load_average_1min_before', '?')} / {v.get('load_average_1min_after', '?')}.", ""]
    lines += verdict(p, v) + [""] + pipeline_section(p) + [""] + voxel_section(v)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
