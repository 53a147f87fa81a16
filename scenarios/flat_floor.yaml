# A flat concrete floor and nothing else: the baseline every other scene is compared with.
# Resolution 0.1 m (the robot's default is 0.05 m) keeps the ctest run short; the scores are
# taken on a truth grid of the same resolution.
description: flat floor, 6 m straight drive
kind: traversable
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 11}
# Simulated tactile pads at 10 Hz, flippers 20 deg tip down so that their bottom pads
# press on the ground ahead of and behind the tracks (at 0 deg they clear it by 2.5 cm).
tactile: {rate_hz: 10, flipper_deg: 20}
path:
  - {x: 0.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 6.0, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
