#include "ScanGraphReader.h"

#include <sys/stat.h>

#include <fstream>
#include <new>

namespace octotrav::cli {

Result<std::unique_ptr<octomap::ScanGraph>> readScanGraph(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return Status::notFound("scan graph '" + path + "' not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::notFound("scan graph '" + path + "' cannot be opened");
  uint32_t nodes = 0;
  in.read(reinterpret_cast<char*>(&nodes), sizeof nodes);
  // Each node needs at least a point count and a pose: refuse counts the file cannot hold.
  if (!in || nodes == 0 || nodes > static_cast<uint64_t>(st.st_size) / 8) {
    return Status::badFile("'" + path + "' is not an OctoMap scan graph (node count " +
                           std::to_string(nodes) + " in " + std::to_string(st.st_size) + " bytes)");
  }
  in.seekg(0);
  auto graph = std::make_unique<octomap::ScanGraph>();
  try {
    graph->readBinary(in);
  } catch (const std::bad_alloc&) {
    return Status::badFile("'" + path +
                           "' is corrupt: a scan claims more points than fit in memory");
  }
  if (graph->size() != nodes) {
    return Status::badFile("'" + path + "' is truncated or corrupt: read " +
                           std::to_string(graph->size()) + " of " + std::to_string(nodes) +
                           " scans");
  }
  return graph;
}

}  // namespace octotrav::cli
