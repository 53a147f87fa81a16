#pragma once

#include <functional>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::image {

/// Writes `path` so that readers see either the old file or the complete new one, never a half
/// written one: `writer` fills a temporary file in the same folder (its name is passed in), which
/// is then flushed to disk and renamed over `path`. On any failure the temporary file is removed
/// and `path` is left as it was.
/// @param what a short name for messages, e.g. "PNG" or "PLY"
Status writeFileAtomically(const std::string& path, const std::string& what,
                           const std::function<Status(const std::string& temp_path)>& writer);

}  // namespace octotrav::image
