# "Ramp" (after the 2008 paper's Fig. 4(a)): a concrete walkway ends in a frontal drop of 0.35 m
# to a tiled courtyard; an 8 deg wheelchair ramp leads up beside it, with a railing on the ramp's
# open side (towards the courtyard) and a low wall on the other; a building wall on the left.
# The robot drives towards the drop, turns right and stops at the foot of the ramp.
name: ramp
description: walkway with a frontal 0.35 m drop, 8 deg ramp with railing, walls
seed: 11
extent: [-3, -5, 15, 5]
light: {azimuth_deg: 40, elevation_deg: 55, ambient: 0.45}
exposure: {amplitude: 0.06, period_s: 8}
route:
  waypoints: [[0, 0], [5.8, 0], [5.8, -1.3], [7.2, -1.3]]
  speed_mps: 0.5
  turn_rate_dps: 30
textures:
  walk: {type: concrete, color: [160, 157, 150], contrast: 0.8}
  court: {type: tiles, color: [150, 140, 130], contrast: 0.9, scale_m: 0.4}
objects:
  # walkway at z = 0 up to x = 8
  - {type: ground, rect: [-5, -7, 8, 6], height: 0, texture: walk}
  # courtyard 0.35 m below, in front of the walkway and north of the ramp
  - {type: ground, rect: [8, -0.6, 20, 8], height: -0.35, texture: court}
  # ramp: 3 m long, 0 -> 0.42 m (8.0 deg), 1.4 m wide, then an upper landing
  - {type: ramp, from: [8, -1.3], to: [11, -1.3], width: 1.4, z_from: 0.0, z_to: 0.42, texture: walk}
  - {type: ground, rect: [11, -2.0, 20, -0.6], height: 0.42, texture: walk}
  # south of the ramp: garden bed level with the walkway, behind a low wall
  - {type: ground, rect: [8, -7, 20, -2.0], height: 0.0, texture: grass}
  - {type: wall, from: [8, -2.1], to: [15, -2.1], thickness: 0.2, height: 0.9, texture: concrete}
  # railing along the ramp's open side and the landing's edge
  - {type: railing, from: [8.1, -0.65], to: [14, -0.65], height: 0.95, base_z: 0.0, post_spacing: 1.0}
  # building wall on the left of the walkway, a bench and a bin
  - {type: wall, from: [-3, 3.2], to: [8, 3.2], thickness: 0.25, height: 3.0}
  - {type: box, center: [3.5, 2.5], size: [1.6, 0.5, 0.45], texture: wood}
  - {type: pole, center: [6.8, 1.8], radius: 0.25, height: 0.9, texture: {type: flat, color: [60, 70, 60]}}
