# "Fence" (after the paper's Fig. 4(c)): an asphalt path between a lawn and a picket fence, lamp
# poles, and a curb at the end where the path meets a parking lot 0.16 m lower.
name: fence
description: asphalt path, picket fence, poles, curb down to a parking lot
seed: 37
extent: [-3, -6, 18, 6]
light: {azimuth_deg: -60, elevation_deg: 40, ambient: 0.4}
exposure: {amplitude: 0.08, period_s: 10}
route:
  waypoints: [[0, 0], [10.8, 0]]
  speed_mps: 0.6
textures:
  path: {type: asphalt, color: [86, 86, 90], contrast: 1.0}
  lot: {type: asphalt, color: [70, 70, 74], contrast: 1.0}
objects:
  - {type: ground, rect: [-5, -2, 13, 2.2], height: 0, texture: path}
  - {type: ground, rect: [-5, 2.2, 13, 8], height: 0, texture: grass}
  - {type: ground, rect: [-5, -8, 13, -2], height: 0, texture: grass}
  - {type: ground, rect: [13, -8, 22, 8], height: -0.16, texture: lot}
  - {type: fence, from: [1, 2.4], to: [12.5, 2.4], height: 1.2}
  - {type: fence, from: [1, -2.4], to: [6, -2.4], height: 1.0}
  - {type: pole, center: [4, -2.0], radius: 0.06, height: 3.5}
  - {type: pole, center: [9, -2.0], radius: 0.06, height: 3.5}
  - {type: box, center: [16, 3], size: [4.2, 1.8, 1.4], texture: {type: flat, color: [90, 40, 40]}}
