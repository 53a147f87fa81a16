#pragma once

#include <string>

#include "octree_trav/VoxelAnswer.h"

namespace octotrav::cli {

/// One answer as `octotrav query` prints it (docs/design.md section 5), without the newline:
/// `x y z state t sigma2 flags` with x y z to three decimals, t to four, sigma2 to six (or
/// `nan`), flags `-` or a comma list.
std::string formatAnswerText(const VoxelAnswer& a);

/// Same as one JSON object: keys x y z state t sigma2 flags, null for nan, flags a list.
std::string formatAnswerJson(const VoxelAnswer& a);

}  // namespace octotrav::cli
