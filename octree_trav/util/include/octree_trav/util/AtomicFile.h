#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "octree_trav/Status.h"

namespace octotrav::util {

/// Writes `path` so that readers see either the old file or the complete new one, never a half
/// written one, and so that the new one survives a crash once this returns ok: `writer` fills a
/// temporary file in the same directory (its name is passed in; it exists, empty), which is
/// then fsynced, renamed over `path`, and the directory fsynced. On any failure the temporary
/// file is removed and `path` is left as it was. The file gets the usual mode (0666 less the
/// umask).
/// @param what a short name for messages, e.g. "PNG" or "map"
Status writeFileAtomically(const std::string& path, const std::string& what,
                           const std::function<Status(const std::string& temp_path)>& writer);

/// The same for bytes already in memory.
Status writeFileAtomically(const std::string& path, const std::string& what,
                           std::string_view bytes);

/// write(2) of all of [data, data + n), through EINTR and short writes; false with errno set.
bool writeAll(int fd, const char* data, std::size_t n);

}  // namespace octotrav::util
