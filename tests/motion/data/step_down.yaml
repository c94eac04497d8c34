# A single frontal step down (curb-like, 0.2 m) at x = 3: light concrete above, dark asphalt below.
name: step_down
seed: 5
extent: [-1, -3, 8, 3]
route:
  waypoints: [[0, 0], [1, 0]]
objects:
  - {type: ground, rect: [-2, -6, 3, 6], height: 0, texture: {type: concrete, color: [175, 170, 160], contrast: 2.0}}
  - {type: ground, rect: [3, -6, 60, 6], height: -0.2, texture: {type: asphalt, contrast: 1.5}}
