# A single step of 0.15 m (below the 0.20 m step limit) across the whole floor; the robot drives
# over it. Resolution 0.1 m to keep the ctest run short (the map keeps sub-voxel heights).
description: 15 cm step, driven over
kind: traversable
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 215}
# Simulated tactile pads at 10 Hz, flippers 20 deg tip down so that their bottom pads
# press on the ground ahead of and behind the tracks (at 0 deg they clear it by 2.5 cm).
tactile: {rate_hz: 10, flipper_deg: 20}
path:
  - {x: 0.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 6.0, y: 0.0, z: 0.15}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - box: {min: [3.0, -8.0, 0.0], max: [14.0, 8.0, 0.15], surface: floor}
