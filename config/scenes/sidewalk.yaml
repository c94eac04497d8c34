# "Sidewalk": a concrete sidewalk with a 0.15 m curb down to an asphalt street, a curb cut (ramp)
# joining both levels, a building wall, lamp posts and a bench. The robot drives along the
# sidewalk, then turns to face the curb.
name: sidewalk
description: sidewalk, 15 cm curb to the street, curb cut, building wall, posts
seed: 53
extent: [-3, -7, 16, 4]
light: {azimuth_deg: 200, elevation_deg: 45, ambient: 0.4}
exposure: {amplitude: 0.08, period_s: 9}
route:
  waypoints: [[0, 0], [11, 0], [11, -0.4]]
  speed_mps: 0.7
textures:
  walk: {type: concrete, color: [165, 162, 155], contrast: 0.7}
  road: {type: asphalt, color: [78, 78, 82], contrast: 1.0}
objects:
  - {type: ground, rect: [-5, -1.25, 18, 5], height: 0, texture: walk}
  - {type: ground, rect: [-5, -9, 18, -1.25], height: -0.15, texture: road}
  # curb cut: 1 m long ramp (8.5 deg) from the street up to the sidewalk
  - {type: ramp, from: [7.5, -2.25], to: [7.5, -1.25], width: 1.5, z_from: -0.15, z_to: 0.0, texture: walk}
  - {type: wall, from: [-3, 2.6], to: [16, 2.6], thickness: 0.3, height: 4.0}
  - {type: pole, center: [3, -0.95], radius: 0.07, height: 4.0}
  - {type: pole, center: [13, -0.95], radius: 0.07, height: 4.0}
  - {type: box, center: [6, 1.9], size: [1.8, 0.55, 0.45], texture: wood}
  - {type: box, center: [14, 4], size: [0.6, 0.6, 1.0], texture: {type: flat, color: [40, 80, 40]}}
