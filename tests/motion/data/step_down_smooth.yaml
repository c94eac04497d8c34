# The step of step_down.yaml (0.2 m at x = 3) with the fence scene's smooth surfaces: its path above
# and its parking lot below (config/scenes/fence.yaml), the lot darker so that the lip is an edge
# at the default Canny thresholds. Few corners on either side.
name: step_down_smooth
seed: 5
extent: [-1, -3, 8, 3]
route:
  waypoints: [[0, 0], [1, 0]]
textures:
  path: {type: asphalt, color: [86, 86, 90], contrast: 1.0}
  lot: {type: asphalt, color: [50, 50, 54], contrast: 1.0}
objects:
  - {type: ground, rect: [-2, -6, 3, 6], height: 0, texture: path}
  - {type: ground, rect: [3, -6, 60, 6], height: -0.2, texture: lot}
