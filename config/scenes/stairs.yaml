# "Stairs": a corridor with low-texture painted walls and a tiled floor ending in a downward flight
# of stairs (six steps of 0.17 m); door frames and a bin along the corridor.
# A corridor is also the degenerate case of laser scan matching (parallel walls).
name: stairs
description: corridor ending in downward stairs, door frames, a bin
seed: 67
extent: [-3, -3, 16, 3]
light: {azimuth_deg: 0, elevation_deg: 85, ambient: 0.65}
exposure: {amplitude: 0.05, period_s: 7}
route:
  waypoints: [[0, 0], [8.6, 0]]
  speed_mps: 0.5
textures:
  floor: {type: tiles, color: [190, 186, 178], contrast: 0.5, scale_m: 0.6}
  paint: {type: wall, color: [222, 218, 205], contrast: 1.0}
objects:
  - {type: ground, rect: [-5, -3, 10, 3], height: 0, texture: floor}
  - {type: stairs, from: [10, 0], direction_deg: 0, width: 2.4, count: 6, rise: -0.17, run: 0.3, landing_m: 4, texture: concrete}
  - {type: wall, from: [-3, 1.3], to: [16, 1.3], thickness: 0.2, height: 2.8, texture: paint}
  - {type: wall, from: [-3, -1.3], to: [16, -1.3], thickness: 0.2, height: 2.8, texture: paint}
  - {type: door_frame, center: [3, 1.15], yaw_deg: 90, width: 0.9, height: 2.1, post_size: 0.08}
  - {type: door_frame, center: [6, -1.15], yaw_deg: 90, width: 0.9, height: 2.1, post_size: 0.08}
  - {type: box, center: [5, 0.95], size: [0.4, 0.4, 0.7], texture: {type: flat, color: [50, 60, 110]}}
