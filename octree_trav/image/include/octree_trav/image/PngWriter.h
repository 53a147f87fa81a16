#pragma once

#include <string>

#include "octree_trav/Status.h"
#include "octree_trav/image/RgbaImage.h"

namespace octotrav::image {

/// Writes `img` as an 8-bit RGBA PNG through libpng, atomically (temporary file + rename).
/// @retval kInvalidArgument for an empty image, kIoError when the file cannot be written
Status writePng(const RgbaImage& img, const std::string& path);

}  // namespace octotrav::image
