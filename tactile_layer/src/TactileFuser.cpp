#include "tactile_layer/TactileFuser.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace octotrav::tactile {
namespace {

void note(FusionStats& s, Refusal r, const Status& status) {
  ++s.refused;
  s.reasons.add(r);
  if (s.messages.size() < FusionStats::kMaxMessages) s.messages.push_back(status.message());
}

// Columns (x and y keys) of the map: one module frame touches a column once.
using ColumnKey = std::pair<uint16_t, uint16_t>;

}  // namespace

void FusionStats::add(const FusionStats& o) {
  frames += o.frames;
  accepted += o.accepted;
  refused += o.refused;
  duplicates += o.duplicates;
  off_ground += o.off_ground;
  contacts += o.contacts;
  touches += o.touches;
  touched += o.touched;
  filled += o.filled;
  touches_refused += o.touches_refused;
  reasons.unknown_module += o.reasons.unknown_module;
  reasons.wrong_size += o.reasons.wrong_size;
  reasons.stamp_outlier += o.reasons.stamp_outlier;
  reasons.value_out_of_range += o.reasons.value_out_of_range;
  reasons.no_pose += o.reasons.no_pose;
  reasons.no_flipper_angle += o.reasons.no_flipper_angle;
  for (const auto& m : o.messages)
    if (messages.size() < kMaxMessages) messages.push_back(m);
}

std::string FusionStats::summary() const {
  std::ostringstream s;
  s << "tactile: " << frames << " module frames, " << accepted << " accepted, " << refused
    << " refused";
  if (refused) {
    s << " (";
    const std::pair<const char*, std::size_t> parts[] = {
        {"unknown module", reasons.unknown_module},
        {"wrong size", reasons.wrong_size},
        {"stamp outlier", reasons.stamp_outlier},
        {"value out of range", reasons.value_out_of_range},
        {"no pose", reasons.no_pose},
        {"no flipper angle", reasons.no_flipper_angle}};
    bool first = true;
    for (const auto& p : parts) {
      if (!p.second) continue;
      s << (first ? "" : ", ") << p.second << " " << p.first;
      first = false;
    }
    s << ")";
  }
  s << ", " << duplicates << " duplicates, " << off_ground << " off-ground, " << contacts
    << " contacts above threshold, " << touches << " touches, " << touched << " voxels touched, "
    << filled << " filled";
  return s.str();
}

Result<std::unique_ptr<TactileFuser>> TactileFuser::create(
    const RobotParams& params, std::shared_ptr<const robot::RobotModel> model) {
  if (params.calibration_path.empty())
    return Status::invalid("TactileFuser: the robot config names no calibration file");
  auto cal = PadCalibration::loadCsv(params.calibration_path);
  if (!cal) return cal.status();
  Config config;
  config.pressure_threshold_kpa = params.tactile_pressure_threshold_kpa;
  return create(params, std::move(model), std::move(cal.value()), config);
}

Result<std::unique_ptr<TactileFuser>> TactileFuser::create(
    const RobotParams& params, std::shared_ptr<const robot::RobotModel> model,
    PadCalibration calibration, Config config) {
  auto reg = ModuleRegistry::fromParams(params);
  if (!reg) return reg.status();
  auto kin = ContactKinematics::create(std::move(model), *reg);
  if (!kin) return kin.status();
  return std::unique_ptr<TactileFuser>(
      new TactileFuser(FrameValidator(std::move(reg.value()), config.validator),
                       std::move(calibration), std::move(kin.value()), config));
}

TactileFuser::TactileFuser(FrameValidator validator, PadCalibration calibration,
                           ContactKinematics kinematics, Config config)
    : validator_(std::move(validator)),
      calibration_(std::move(calibration)),
      kinematics_(std::move(kinematics)),
      config_(config) {}

bool TactileFuser::seenBefore(const std::string& id, double stamp_s) const {
  const auto it = seen_.find(ModuleRegistry::normaliseId(id));
  if (it == seen_.end()) return false;
  return std::find(it->second.begin(), it->second.end(), stamp_s) != it->second.end();
}

void TactileFuser::remember(const std::string& id, double stamp_s) {
  auto& q = seen_[ModuleRegistry::normaliseId(id)];
  q.push_back(stamp_s);
  while (q.size() > config_.duplicate_memory) q.pop_front();
}

std::vector<FusedContact> TactileFuser::selectContacts(const RobotFrame& frame,
                                                       const PoseBuffer& poses,
                                                       const FlipperBuffer& flippers,
                                                       const TraversabilityMap& map,
                                                       FusionStats* stats_out) {
  FusionStats stats;
  std::vector<FusedContact> out;
  const std::vector<FrameCheck> checks = validator_.check(frame);
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const ModuleFrame& mf = frame.modules[i];
    ++stats.frames;
    if (!checks[i].pad) {
      note(stats, checks[i].refusal, checks[i].status);
      continue;
    }
    const PadInfo& pad = *checks[i].pad;
    if (seenBefore(mf.module_id, mf.stamp_s)) {
      ++stats.duplicates;
      continue;
    }
    FlipperAngles angles{};
    if (pad.kind == PadKind::kFlipper || flippers.size() > 0) {
      auto a = flippers.lookup(mf.stamp_s);
      if (a) {
        angles = *a;
      } else if (pad.kind == PadKind::kFlipper) {
        note(stats, Refusal::kNoFlipperAngle,
             Status::notFound("tactile frame from module '" + mf.module_id + "' (pad '" + pad.name +
                              "'): " + a.status().message()));
        continue;
      }
    }
    auto T_W_B = poses.lookup(mf.stamp_s);
    if (!T_W_B) {
      note(stats, Refusal::kNoPose,
           Status::notFound("tactile frame from module '" + mf.module_id + "' (pad '" + pad.name +
                            "'): " + T_W_B.status().message()));
      continue;
    }
    remember(mf.module_id, mf.stamp_s);
    ++stats.accepted;
    if (pad.kind == PadKind::kFlipper) {
      const double angle = angles[static_cast<std::size_t>(flipperIndex(pad.flipper))];
      if (ContactKinematics::groundFacingSide(angle) != pad.side) {
        ++stats.off_ground;
        continue;
      }
    }
    const PressureMatrix pm = calibration_.calibrate(mf, pad);
    auto p_B = kinematics_.contactPointsBase(pad, angles);
    if (!p_B) {
      note(stats, Refusal::kNoFlipperAngle, p_B.status());
      continue;
    }
    std::set<ColumnKey> columns;
    for (int r = 0; r < pm.rows; ++r) {
      for (int c = 0; c < pm.cols; ++c) {
        const std::size_t k = static_cast<std::size_t>(r * pm.cols + c);
        if (!(pm.pressure_kpa[k] > config_.pressure_threshold_kpa)) continue;
        ++stats.contacts;
        const Eigen::Vector3d p_W = T_W_B.value() * p_B.value()[k];
        octomap::OcTreeKey key;
        // A contact outside the octree's range still goes in: the map refuses and counts it.
        if (map.tree().coordToKeyChecked(
                octomap::point3d(static_cast<float>(p_W.x()), static_cast<float>(p_W.y()),
                                 static_cast<float>(p_W.z())),
                key) &&
            !columns.insert(ColumnKey(key[0], key[1])).second)
          continue;
        out.push_back(FusedContact{pad.name, mf.stamp_s, r, c, p_W, pm.pressure_kpa[k],
                                   pm.saturated[k] != 0});
      }
    }
  }
  stats.touches = out.size();
  if (stats_out) *stats_out = stats;
  return out;
}

Result<FusionStats> TactileFuser::fuse(const RobotFrame& frame, const PoseBuffer& poses,
                                       const FlipperBuffer& flippers, TraversabilityMap& map) {
  FusionStats stats;
  const std::vector<FusedContact> contacts = selectContacts(frame, poses, flippers, map, &stats);
  if (!contacts.empty()) {
    std::vector<TouchObservation> obs;
    obs.reserve(contacts.size());
    for (const auto& c : contacts)
      obs.push_back(TouchObservation{c.p_W.x(), c.p_W.y(), c.p_W.z(), c.stamp_s});
    auto ts = map.applyTouches(obs);
    if (!ts) {
      totals_.add(stats);
      return Status(ts.status().code(), "TactileFuser::fuse: " + ts.status().message());
    }
    stats.touched = ts->touched;
    stats.filled = ts->filled;
    stats.touches_refused = ts->refused;
  }
  totals_.add(stats);
  return stats;
}

}  // namespace octotrav::tactile
