#pragma once

namespace octotrav {

/// The pass-over rule of both insertions (docs/traversability.md, "Insertion"): a ray crossing a
/// voxel that holds a measured surface at height `surface_z` is evidence against that surface
/// only where it runs below it, its height `ray_z` at the voxel's centre lower than
/// surface_z - resolution / 4; otherwise it passed over the surface. Without it, rays grazing the
/// ground on their way to farther points wear away the ground voxels they cross (the surface
/// lies inside the voxel, the ray above it).
inline bool passesOver(double ray_z, double surface_z, double resolution) {
  return ray_z >= surface_z - 0.25 * resolution;
}

}  // namespace octotrav
