# Two storeys: a floor and a deck 3 m above it (0.2 m slab on four pillars), reached by a 20 deg
# ramp. The robot drives on the floor, partly under the deck, then up the ramp and along the
# deck, so both levels are scanned from their own height and from the other. Scored per level;
# the floor mix-up rate counts answers taken from the other storey's surface. Resolution 0.1 m
# and 1.5 m/s keep the ctest run short.
description: floor and deck 3 m above it, joined by a ramp; driven on both
kind: multi_level
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 41}
levels:
  - {name: floor, z_max: 1.5, height: 0.0}
  - {name: deck, z_min: 1.5, height: 3.0}
path:
  - {x: 13.0, y: -2.5, z: 0.0, speed: 1.5}
  - {x: -1.5, y: -2.5, z: 0.0}
  - {x: -1.5, y: 0.0, z: 0.0}
  - {x: 0.0, y: 0.0, z: 0.0}
  - {x: 8.2424, y: 0.0, z: 3.0}
  - {x: 12.5, y: 0.0, z: 3.0}
solids:
  - slab: {x: [-8.0, 20.0], y: [-9.0, 9.0], top: 0.0, thickness: 0.2}
  - ramp: {foot: [0.0, 0.0, 0.0], length: 8.2424, width: 2.0, angle_deg: 20, yaw_deg: 0}
  - slab: {x: [8.2424, 15.0], y: [-1.5, 4.0], top: 3.0, thickness: 0.2, surface: deck}
  - cylinder: {centre: [9.0, 3.5], radius: 0.15, z: [0.0, 2.8]}
  - cylinder: {centre: [14.5, 3.5], radius: 0.15, z: [0.0, 2.8]}
  - cylinder: {centre: [9.0, -1.0], radius: 0.15, z: [0.0, 2.8]}
  - cylinder: {centre: [14.5, -1.0], radius: 0.15, z: [0.0, 2.8]}
