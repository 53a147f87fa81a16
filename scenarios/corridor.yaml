# A corridor 1.2 m wide between two walls 2.0 m high and 8 m long: wide enough for the robot's
# 0.7 m footprint with 0.25 m to spare on each side. The robot drives through it, from 4 m
# before its entrance to 3 m past its exit. Scored: the floor (the wall tops are not ground the
# robot can reach). The floor reaches 6 m past the scored band's ends: its edge is a drop, which
# the truth counts as a hazard. Resolution 0.1 m to keep the ctest run short.
description: narrow corridor, 1.2 m between walls, driven through
kind: traversable
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 71}
levels:
  - {name: floor, z_max: 1.0, height: 0.0}
path:
  - {x: -4.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 11.0, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-15.0, 22.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - box: {min: [0.0, 0.6, 0.0], max: [8.0, 6.0, 2.0]}
  - box: {min: [0.0, -6.0, 0.0], max: [8.0, -0.6, 2.0]}
