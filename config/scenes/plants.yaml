# "Plants" (after the paper's Fig. 4(d)): a paved plaza with raised planters, low kerbs around a
# flower bed, and the plaza's edge dropping 0.15 m to a street. The robot weaves between them.
name: plants
description: plaza with planters, kerbs, flower bed, edge down to a street
seed: 41
extent: [-3, -7, 14, 5]
light: {azimuth_deg: 120, elevation_deg: 50, ambient: 0.45}
exposure: {amplitude: 0.07, period_s: 7}
route:
  waypoints: [[0, 0], [4.5, 0], [4.5, -2.2], [10, -2.2]]
  speed_mps: 0.6
  turn_rate_dps: 45
textures:
  pave: {type: tiles, color: [168, 160, 150], contrast: 0.7, scale_m: 0.3}
objects:
  - {type: ground, rect: [-5, -4.5, 16, 7], height: 0, texture: pave}
  - {type: ground, rect: [-5, -9, 16, -4.5], height: -0.15, texture: asphalt}
  - {type: planter, center: [2.5, 1.6], size: [1.2, 1.2], height: 0.45, plants: 5}
  - {type: planter, center: [6.8, 0.6], size: [1.5, 1.0], height: 0.5, plants: 6}
  - {type: planter, center: [8.0, -3.6], size: [1.0, 1.0], height: 0.4, plants: 3}
  # a flower bed bordered by 0.12 m kerbs
  - {type: ground, rect: [1.0, -3.4, 3.4, -1.6], height: 0.12, texture: grass}
  - {type: curb, from: [1.0, -1.6], to: [3.4, -1.6], width: 0.1, height: 0.14}
  - {type: curb, from: [1.0, -3.4], to: [3.4, -3.4], width: 0.1, height: 0.14}
  - {type: pole, center: [11.5, -1.0], radius: 0.08, height: 3.0}
  - {type: box, center: [10.5, 2.5], size: [1.8, 0.5, 0.45], texture: wood}
