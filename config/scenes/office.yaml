# "Office": a room with tables (overhangs: the robot cannot pass under a table top), chairs, a
# cabinet, a partition wall with a door frame; wood floor. The robot crosses the room and passes
# through the door.
name: office
description: tables and chairs as overhangs, cabinet, partition with a door frame
seed: 79
extent: [-2, -4, 12, 6]
light: {azimuth_deg: 70, elevation_deg: 70, ambient: 0.6}
exposure: {amplitude: 0.05, period_s: 6}
route:
  waypoints: [[0, 0], [3.6, 0], [3.6, 3.0], [9.0, 3.0]]
  speed_mps: 0.55
  turn_rate_dps: 45
textures:
  floor: {type: wood, color: [150, 112, 75], contrast: 0.8, scale_m: 0.15}
  paint: {type: wall, color: [215, 212, 200]}
objects:
  - {type: ground, rect: [-4, -6, 14, 8], height: 0, texture: floor}
  - {type: wall, from: [-2, -2.2], to: [12, -2.2], thickness: 0.15, height: 2.7, texture: paint}
  - {type: wall, from: [-2, 5.2], to: [12, 5.2], thickness: 0.15, height: 2.7, texture: paint}
  - {type: wall, from: [6, -2.2], to: [6, 2.45], thickness: 0.12, height: 2.7, texture: paint}
  - {type: wall, from: [6, 3.55], to: [6, 5.2], thickness: 0.12, height: 2.7, texture: paint}
  - {type: door_frame, center: [6, 3.0], yaw_deg: 0, width: 0.9, height: 2.1, post_size: 0.1}
  - {type: table, center: [2.0, 1.4], size: [1.6, 0.8], height: 0.74, texture: {type: wood, color: [190, 170, 140]}}
  - {type: table, center: [5.0, -1.2], size: [1.2, 0.7], height: 0.74, texture: {type: wood, color: [190, 170, 140]}}
  - {type: table, center: [8.5, 1.5], size: [1.8, 0.9], height: 0.74, texture: {type: wood, color: [120, 90, 70]}}
  - {type: chair, center: [2.0, 2.2], yaw_deg: -90}
  - {type: chair, center: [1.0, 0.7], yaw_deg: 90}
  - {type: chair, center: [5.0, -0.5], yaw_deg: -90}
  - {type: box, center: [-1.2, 4.6], size: [1.0, 0.5, 1.8], texture: {type: flat, color: [120, 120, 128]}}
  - {type: box, center: [10.5, 4.6], size: [1.2, 0.5, 1.1], texture: wood}
