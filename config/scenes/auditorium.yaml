# "Auditorium" (after the paper's Fig. 4(b)): an indoor tiled floor with two small drop-offs,
# 0.12 m down to a seating area (with seat rows) and 0.13 m down to a lower foyer, separated by a
# level walkway; walls with low texture. The robot approaches the first drop, then drives along the
# walkway between the two.
name: auditorium
description: indoor floor with two separate drop-offs of 12 and 13 cm, seat rows, walls
seed: 23
extent: [-3, -5, 16, 5]
light: {azimuth_deg: 10, elevation_deg: 80, ambient: 0.6}
exposure: {amplitude: 0.04, period_s: 6}
route:
  waypoints: [[0, 0], [5.8, 0], [5.8, 0.8], [8.6, 0.8]]
  speed_mps: 0.5
  turn_rate_dps: 45
textures:
  floor: {type: tiles, color: [176, 170, 160], contrast: 0.6, scale_m: 0.5}
  carpet: {type: concrete, color: [120, 70, 65], contrast: 0.7}
objects:
  # level floor (regions must not overlap the lower ones: the highest surface wins)
  - {type: ground, rect: [-5, -6, 7.5, 6], height: 0, texture: floor}
  - {type: ground, rect: [7.5, 0, 20, 1.5], height: 0, texture: floor}
  - {type: ground, rect: [7.5, 1.5, 10.5, 6], height: 0, texture: floor}
  - {type: ground, rect: [7.5, -6, 20, -4.2], height: 0, texture: floor}
  - {type: ground, rect: [16, -4.2, 20, 0], height: 0, texture: floor}
  - {type: ground, rect: [10.5, 4.2, 20, 6], height: 0, texture: floor}
  - {type: ground, rect: [16, 1.5, 20, 4.2], height: 0, texture: floor}
  # seating area 0.12 m lower (south-east) and foyer 0.13 m lower (north-east)
  - {type: ground, rect: [7.5, -4.2, 16, 0], height: -0.12, texture: carpet}
  - {type: ground, rect: [10.5, 1.5, 16, 4.2], height: -0.13, texture: carpet}
  - {type: wall, from: [-3, 4.2], to: [16, 4.2], thickness: 0.2, height: 3.2}
  - {type: wall, from: [-3, -4.2], to: [16, -4.2], thickness: 0.2, height: 3.2}
  - {type: wall, from: [16, -4.2], to: [16, 4.2], thickness: 0.2, height: 3.2}
  # seat rows in the seating area
  - {type: box, center: [10.5, -2.2], size: [0.5, 3.0, 0.45], base_z: -0.12, texture: carpet}
  - {type: box, center: [10.8, -2.2], size: [0.1, 3.0, 0.95], base_z: -0.12, texture: wood}
  - {type: box, center: [12.4, -2.2], size: [0.5, 3.0, 0.45], base_z: -0.12, texture: carpet}
  - {type: box, center: [12.7, -2.2], size: [0.1, 3.0, 0.95], base_z: -0.12, texture: wood}
  - {type: table, center: [-1.5, 3.0], size: [1.4, 0.7], height: 0.74}
