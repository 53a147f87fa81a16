#pragma once

#include <string>

#include "octree_trav/Status.h"
#include "octree_trav/image/RgbaImage.h"

namespace octotrav::image {

/// Reads a PNG of any colour type and bit depth through libpng, converted to 8-bit RGBA.
/// @retval kNotFound when the file cannot be opened, kBadFile when it is not a readable PNG
Result<RgbaImage> readPng(const std::string& path);

}  // namespace octotrav::image
