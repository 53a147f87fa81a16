# A 10 deg ramp (below the 30 deg slope limit) leading onto a terrace 0.7053 m high; the robot
# drives up it. Ramp and terrace are 12 m wide (their sides, drops, lie 1 m beyond the 5 m score
# band) and the terrace reaches the end of the floor, so the ground within 5 m of the path can
# be seen from it (ground in the shadow of a narrow platform is unknown to any map and would
# measure the scene, not the map). Resolution 0.1 m to keep the ctest run short.
description: 10 deg ramp, driven up onto its terrace
kind: traversable
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 110}
# Simulated tactile pads at 10 Hz, flippers 20 deg tip down so that their bottom pads
# press on the ground ahead of and behind the tracks (at 0 deg they clear it by 2.5 cm).
tactile: {rate_hz: 10, flipper_deg: 20}
path:
  - {x: 0.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 3.0, y: 0.0, z: 0.0}
  - {x: 7.0, y: 0.0, z: 0.7053}
  - {x: 9.0, y: 0.0, z: 0.7053}
solids:
  - slab: {x: [-8.0, 16.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - ramp: {foot: [3.0, 0.0, 0.0], length: 4.0, width: 12.0, angle_deg: 10, yaw_deg: 0}
  - box: {min: [7.0, -6.0, 0.0], max: [16.0, 6.0, 0.7053], surface: floor}
