#include "tactile_layer/SequenceRecords.h"

#include <sys/stat.h>

#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/TactileFuser.h"
#include "tactile_layer/TactileRecords.h"

namespace octotrav::tactile {
namespace {

bool isFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

Result<RecordFusionStats> fuseSequenceRecords(const std::string& folder, const RobotParams& params,
                                              TraversabilityMap& map) {
  const std::string base = folder.empty() || folder.back() == '/' ? folder : folder + "/";
  RecordFusionStats out;
  if (!isFile(base + "tactile.csv")) {
    out.summary = "tactile: no records";
    return out;
  }
  const std::string where = "fuseSequenceRecords: '" + folder + "'";
  if (!isFile(base + "base_poses.csv"))
    return Status::notFound(where +
                            " has tactile.csv but no base_poses.csv (base poses are "
                            "needed to place the contacts in the map)");
  auto frames = TactileRecords::readTactile(base + "tactile.csv");
  if (!frames) return Status(frames.status().code(), where + ": " + frames.status().message());
  PoseBuffer poses;
  if (auto s = TactileRecords::readBasePoses(base + "base_poses.csv", poses); !s)
    return Status(s.code(), where + ": " + s.message());
  FlipperBuffer flippers;
  if (isFile(base + "flippers.csv"))
    if (auto s = TactileRecords::readFlippers(base + "flippers.csv", flippers); !s)
      return Status(s.code(), where + ": " + s.message());

  auto model = robot::RobotModel::fromUrdfFile(params.urdf_path);
  if (!model) return Status(model.status().code(), where + ": " + model.status().message());
  auto fuser = TactileFuser::create(params, model.value());
  if (!fuser) return Status(fuser.status().code(), where + ": " + fuser.status().message());

  for (const auto& f : *frames) {
    auto s = (*fuser)->fuse(f, poses, flippers, map);
    if (!s) return s.status();
  }
  const FusionStats& t = (*fuser)->totals();
  out.frames = t.frames;
  out.refused = t.refused;
  out.duplicates = t.duplicates;
  out.contacts = t.contacts;
  out.touched = t.touched;
  out.filled = t.filled;
  out.summary = t.summary();
  if (!t.messages.empty()) out.summary += "; first refusal: " + t.messages.front();
  return out;
}

}  // namespace octotrav::tactile
