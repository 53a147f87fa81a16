#pragma once

#include <octomap/ScanGraph.h>

#include <memory>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::cli {

/// Reads an OctoMap binary scan graph (.graph). Each node holds a scan in the node's own frame
/// and the node's pose in the map frame, with the sensor at the node's origin: the way OctoMap's
/// graph2tree inserts them.
/// @retval kNotFound missing file, kBadFile unreadable, empty or corrupt graph
Result<std::unique_ptr<octomap::ScanGraph>> readScanGraph(const std::string& path);

}  // namespace octotrav::cli
