#!/usr/bin/env python3
"""Makes docs/figures/sim_<scene>.png: a rendered stereo frame beside the ground-truth safety map
(visible cells in full colour, unseen cells faded, the true route in red).

Usage: lsm-sim --scene config/scenes/ramp.yaml --out /tmp/ramp
       python3 docs/make_sim_figure.py /tmp/ramp ramp 200   (needs Debian's python3-opencv)
"""
import sys
import cv2
import numpy as np
import yaml_lite

def main():
    out, scene, frame = sys.argv[1], sys.argv[2], int(sys.argv[3])
    left = cv2.imread(f"{out}/{scene}_Images/STEREO_{frame:06d}_left.png")
    right = cv2.imread(f"{out}/{scene}_Images/STEREO_{frame:06d}_right.png")
    gt = cv2.imread(f"{out}/gt/safety_map.png")
    vis = cv2.imread(f"{out}/gt/visible.png", cv2.IMREAD_GRAYSCALE)
    meta = yaml_lite.load(f"{out}/gt/safety_map.yaml")
    res, ox, oy = meta["resolution"], meta["origin"][0], meta["origin"][1]
    faded = (gt * 0.35 + 255 * 0.65).astype(np.uint8)
    gt = np.where(vis[..., None] > 0, gt, faded)
    h = gt.shape[0]
    for line in open(f"{out}/gt/trajectory.tum"):
        if line.startswith("#"):
            continue
        t, x, y = map(float, line.split()[:3])
        c, r = int((x - ox) / res), h - 1 - int((y - oy) / res)
        cv2.circle(gt, (c, r), 1, (0, 0, 255), -1)
    scale = left.shape[0] / gt.shape[0]
    gt = cv2.resize(gt, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    cv2.imwrite(f"docs/figures/sim_{scene}.png", np.hstack([left, right, gt]))

if __name__ == "__main__":
    main()
