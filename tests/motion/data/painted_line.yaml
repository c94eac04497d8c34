# Flat ground with a 0.1 m white line painted across at x = 3 (the same textures as step_down.yaml).
name: painted_line
seed: 5
extent: [-1, -3, 8, 3]
route:
  waypoints: [[0, 0], [1, 0]]
objects:
  - {type: ground, rect: [-2, -6, 3, 6], height: 0, texture: {type: concrete, color: [175, 170, 160], contrast: 2.0}}
  - {type: ground, rect: [3, -6, 3.1, 6], height: 0, texture: {type: flat, color: [245, 245, 240]}}
  - {type: ground, rect: [3.1, -6, 60, 6], height: 0, texture: {type: asphalt, contrast: 1.5}}
