# "Ramp": after the paper's Fig. 4(a). A concrete walkway leads to a wheelchair ramp (8 deg) with a
# railing on its open side; a wall on the left; beside the ramp the walkway drops 0.35 m to a lower
# courtyard (a frontal drop-off with a barely visible lower side).
name: ramp
description: walkway, 8 deg ramp with railing, wall, drop-off beside the ramp
seed: 11
extent: [-2, -5, 16, 5]
light: {azimuth_deg: 40, elevation_deg: 55, ambient: 0.45}
exposure: {amplitude: 0.06, period_s: 8}
route:
  waypoints: [[0, 0], [6.5, 0], [6.5, -1.2], [11.5, -1.2]]
  speed_mps: 0.6
  turn_rate_dps: 30
textures:
  walk: {type: concrete, color: [160, 157, 150], contrast: 0.8}
  court: {type: tiles, color: [150, 140, 130], contrast: 0.9, scale_m: 0.4}
objects:
  - {type: ground, rect: [-4, -1.5, 8, 4], height: 0, texture: walk}
  - {type: ground, rect: [-4, -6, 8, -1.5], height: 0, texture: walk}
  # lower courtyard beyond the walkway's far edge (x > 8, y > -0.3): 0.35 m below
  - {type: ground, rect: [8, -0.3, 20, 8], height: -0.35, texture: court}
  # the ramp rises from the walkway to the upper landing
  - {type: ramp, from: [8, -1.2], to: [11, -1.2], width: 1.6, z_from: 0.0, z_to: 0.42, texture: walk}
  - {type: ground, rect: [8, -6, 20, -2.0], height: 0, texture: walk}
  - {type: ground, rect: [11, -2.0, 20, -0.3], height: 0.42, texture: walk}
  - {type: railing, from: [8, -0.38], to: [11, -0.38], height: 0.9, base_z: 0.0}
  - {type: wall, from: [-2, 3.5], to: [8, 3.5], thickness: 0.2, height: 2.5}
  - {type: wall, from: [8, -2.2], to: [16, -2.2], thickness: 0.2, height: 1.0}
  - {type: box, center: [4, 2.6], size: [1.2, 0.5, 0.8], texture: wood}
