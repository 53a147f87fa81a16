#include "server/service/MapService.h"

#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace octotrav::server {
namespace {

bool finite3(double x, double y, double z) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::vector<octomap::OcTreeKey> surfaceKeys(const TraversabilityMap& map) {
  std::vector<octomap::OcTreeKey> keys;
  map.index().forEach([&](const IndexedVoxel& v) {
    if (v.surface()) keys.push_back(v.key());
  });
  return keys;
}

/// A deep copy through the .ot stream format. (Copy-constructing an OcTree would slice the
/// nodes: OctoMap's node copy constructor allocates base-class children.)
Result<std::unique_ptr<TraversabilityMap>> copyMap(const TraversabilityMap& map,
                                                   const RobotParams& params) {
  std::stringstream s;
  if (!map.tree().write(s)) return Status::io("MapService: could not serialise the map");
  auto tree = TravOcTree::readStream(s, "map copy");
  if (!tree) return tree.status();
  return std::make_unique<TraversabilityMap>(params, std::move(tree.value()));
}

/// The same settings for every copy of the map (the copies must stay equal).
void configure(TraversabilityMap& map, const MapServiceConfig& config) {
  map.setRefreshEvery(config.refresh_every);
  // Chosen per scan when 0 (other changes, an idle refresh or a tactile frame, take the last
  // scan's); until the first scan, as many as the choice allows.
  map.setThreads(config.threads == 0 ? MapServiceConfig::kAutoMaxThreads : config.threads);
  map.setPredictionMemo(config.prediction_memo);
}

std::unique_ptr<TraversabilityMap> makeMap(const RobotParams& params,
                                           const MapServiceConfig& config) {
  auto map = std::make_unique<TraversabilityMap>(params);
  configure(*map, config);
  return map;
}

int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

MapService::MapService(const RobotParams& params, MapServiceConfig config)
    : params_(params),
      config_(std::move(config)),
      map_(makeMap(params, config_), makeMap(params, config_)),
      tactile_(std::make_unique<TactileInput>(params)) {
  if (config_.refresh_every == 0) {
    throw std::invalid_argument(
        "MapService: refresh_every 0 would leave the scores to explicit refreshes only");
  }
}

MapService::~MapService() = default;

Status MapService::refuse(const std::string& reason, Status s) const {
  counters_.refused(reason, s.message());
  return s;
}

Status MapService::checkStamp(double stamp_s, std::optional<double>& last, const char* what) {
  if (!std::isfinite(stamp_s)) {
    return refuse("bad_stamp", Status::invalid(std::string(what) + ": time stamp is not finite"));
  }
  std::lock_guard<std::mutex> lock(inputs_mutex_);
  if (last && stamp_s < *last - config_.stamp_backwards_tolerance_s) {
    return refuse("stamp_out_of_order",
                  Status::invalid(std::string(what) + ": time stamp " + fmt(stamp_s) +
                                  " s is more than " + fmt(config_.stamp_backwards_tolerance_s) +
                                  " s older than the last one (" + fmt(*last) + " s)"));
  }
  last = last ? std::max(*last, stamp_s) : stamp_s;
  return Status::ok();
}

Status MapService::checkPose(const PoseIn& p, const char* what) const {
  if (!finite3(p.x, p.y, p.z) || !std::isfinite(p.qw) || !finite3(p.qx, p.qy, p.qz)) {
    return refuse("bad_pose", Status::invalid(std::string(what) + ": pose is not finite"));
  }
  const double n = std::sqrt(p.qw * p.qw + p.qx * p.qx + p.qy * p.qy + p.qz * p.qz);
  if (std::abs(n - 1.0) > config_.quaternion_tolerance) {
    return refuse("bad_quaternion",
                  Status::invalid(std::string(what) + ": quaternion is not unit length (norm " +
                                  fmt(n) + ")"));
  }
  return Status::ok();
}

Status MapService::checkPoint(const TraversabilityMap& map, double x, double y, double z,
                              const char* what) const {
  if (!finite3(x, y, z)) {
    return refuse("nonfinite_point",
                  Status::invalid(std::string(what) + ": point (" + fmt(x) + ", " + fmt(y) + ", " +
                                  fmt(z) + ") is not finite"));
  }
  octomap::OcTreeKey key;
  if (!map.tree().coordToKeyChecked(
          octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
          key)) {
    return refuse("out_of_range_point",
                  Status::outOfRange(std::string(what) + ": point (" + fmt(x) + ", " + fmt(y) +
                                     ", " + fmt(z) + ") is outside the octree's range"));
  }
  return Status::ok();
}

Result<MapChange> MapService::applyChange(const LeftRightMap::Change& change,
                                          bool report_all_surface_before,
                                          const std::function<void()>& on_applied,
                                          bool by_service) {
  // Held from the change to its report: changes from other threads (a scan against a clear, an
  // idle refresh against a save) reach the listener in the order of their revisions.
  auto hold = map_.holdChanges();
  std::vector<octomap::OcTreeKey> before;
  if (report_all_surface_before) {
    before = map_.read([](const TraversabilityMap& m, uint64_t) { return surfaceKeys(m); });
  }
  MapChange out;
  // The second copy applies the same change to the same map: it takes the first's estimates.
  const LeftRightMap::Change shared = [&](std::unique_ptr<TraversabilityMap>& map, bool first) {
    if (first) {
      estimate_log_.clear();
      map->recordEstimatesTo(&estimate_log_);
    } else {
      map->replayEstimatesFrom(&estimate_log_);
    }
    Status st = change(map, first);
    // The change may have replaced the map (a load): the new one never saw the log.
    map->recordEstimatesTo(nullptr);
    map->replayEstimatesFrom(nullptr);
    if (!first) estimate_log_.clear();
    return st;
  };
  Status s = map_.write(shared, [&](const TraversabilityMap& m, uint64_t revision) {
    out.revision = revision;
    out.resolution = m.resolution();
    if (report_all_surface_before) {
      // A whole-map change (load, clear): every surface voxel before and after.
      std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)>
          keys([](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
            return std::lexicographical_compare(&a[0], &a[0] + 3, &b[0], &b[0] + 3);
          });
      keys.insert(before.begin(), before.end());
      for (const auto& k : surfaceKeys(m)) keys.insert(k);
      for (const auto& k : keys) out.changed.push_back(m.answerAt(k));
    } else {
      for (const auto& k : m.lastChangedVoxels()) out.changed.push_back(m.answerAt(k));
    }
    if (on_applied) on_applied();
  });
  if (!s.isOk()) return s;
  out.by_service = by_service;
  report(out);
  return out;
}

Result<MapChange> MapService::insertScan(const ScanIn& scan) {
  if (Status s = checkPose(scan.sensor_pose, "scan"); !s.isOk()) return s;
  if (scan.xyz.size() % 3 != 0) {
    return refuse("bad_scan_size", Status::invalid("scan: " + std::to_string(scan.xyz.size()) +
                                                   " coordinates, not a multiple of 3"));
  }
  if (Status s = checkStamp(scan.stamp_s, last_scan_s_, "scan"); !s.isOk()) return s;
  octomap::Pointcloud cloud;
  cloud.reserve(scan.xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < scan.xyz.size(); i += 3) {
    cloud.push_back(scan.xyz[i], scan.xyz[i + 1], scan.xyz[i + 2]);
  }
  const PoseIn& p = scan.sensor_pose;
  const octomap::pose6d T_W_S(
      octomap::point3d(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)),
      octomath::Quaternion(static_cast<float>(p.qw), static_cast<float>(p.qx),
                           static_cast<float>(p.qy), static_cast<float>(p.qz)));
  ScanInsertStats stats;
  const bool choose_threads = config_.threads == 0;
  const int64_t arrival_ns = steadyNowNs();
  const unsigned threads = choose_threads ? scan_threads_.threadsFor(arrival_ns) : config_.threads;
  auto r = applyChange(
      [&](std::unique_ptr<TraversabilityMap>& map, bool first) {
        if (choose_threads) map->setThreads(threads);
        auto ins = map->insertScan(cloud, T_W_S);
        if (!ins) return ins.status();
        if (first) stats = ins.value();
        return Status::ok();
      },
      false, [&] { counters_.accepted(InputCounters::kScan); });
  if (!r) return refuse("scan_refused", r.status());
  // From the end of the insertion: a scan that took long is not followed by a refresh at once.
  const int64_t done_ns = steadyNowNs();
  last_scan_ns_.store(done_ns);
  if (choose_threads) scan_threads_.finished(threads, done_ns - arrival_ns);
  if (stats.dropped_nonfinite > 0) {
    counters_.refused("nonfinite_point",
                      "scan: " + std::to_string(stats.dropped_nonfinite) +
                          " points with NaN or infinite coordinates dropped",
                      stats.dropped_nonfinite);
  }
  if (stats.refused_out_of_range > 0) {
    counters_.refused("out_of_range_point",
                      "scan: " + std::to_string(stats.refused_out_of_range) +
                          " points outside the octree's range dropped",
                      stats.refused_out_of_range);
  }
  return r;
}

Status MapService::setPose(const PoseStampedIn& pose) {
  if (Status s = checkPose(pose.pose, "pose"); !s.isOk()) return s;
  if (Status s = checkStamp(pose.stamp_s, last_pose_s_, "pose"); !s.isOk()) return s;
  {
    std::lock_guard<std::mutex> lock(inputs_mutex_);
    last_pose_ = pose;
    tactile_->addPose(pose);
  }
  counters_.accepted(InputCounters::kPose);
  return Status::ok();
}

Status MapService::setFlippers(const FlippersIn& flippers) {
  for (double a : flippers.angles_rad) {
    if (!std::isfinite(a)) {
      return refuse("bad_flipper_angle", Status::invalid("flippers: angle is not finite"));
    }
  }
  if (Status s = checkStamp(flippers.stamp_s, last_flippers_s_, "flippers"); !s.isOk()) return s;
  {
    std::lock_guard<std::mutex> lock(inputs_mutex_);
    last_flippers_ = flippers;
    tactile_->addFlippers(flippers);
  }
  counters_.accepted(InputCounters::kFlippers);
  return Status::ok();
}

Result<MapChange> MapService::insertTactile(const TactileIn& frame) {
  const TactileModuleParams* module = nullptr;
  for (const auto& m : params_.tactile_modules) {
    if (m.id == frame.module_id) module = &m;
  }
  if (module == nullptr) {
    return refuse("unknown_module",
                  Status::invalid("tactile: unknown module id '" + frame.module_id +
                                  "' (not in the robot configuration)"));
  }
  if (frame.rows != module->rows || frame.cols != module->cols ||
      frame.raw.size() != static_cast<std::size_t>(module->rows) * module->cols) {
    return refuse("bad_frame_size",
                  Status::invalid("tactile: module '" + frame.module_id + "' (" + module->name +
                                  ") sends " + std::to_string(module->rows) + " x " +
                                  std::to_string(module->cols) + " values, got " +
                                  std::to_string(frame.rows) + " x " + std::to_string(frame.cols) +
                                  " with " + std::to_string(frame.raw.size()) + " values"));
  }
  for (float v : frame.raw) {
    if (!std::isfinite(v)) {
      return refuse("bad_tactile_value", Status::invalid("tactile: a value is not finite"));
    }
  }
  if (Status s = tactile_->availability(); !s.isOk()) {
    return refuse(TactileInput::built() ? "tactile_unavailable" : "tactile_layer_not_built", s);
  }
  // A frame with no contact above the threshold leaves the map as it is: no new revision. The
  // change declines on the first copy (so that no copy takes a revision) and says so here, not
  // in its message; a second copy declining what the first took is LeftRightMap's error.
  bool no_contact = false;
  TactileOutcome outcome;
  auto r = applyChange(
      [&](std::unique_ptr<TraversabilityMap>& map, bool first) {
        std::lock_guard<std::mutex> lock(inputs_mutex_);
        auto o = tactile_->fuse(frame, *map, first);
        if (!o) return o.status();
        if (first) outcome = o.value();
        if (o->refused > 0 && o->touches == 0) return Status::invalid("tactile: " + o->refusal);
        if (o->touches == 0) {
          no_contact = first;
          return Status(StatusCode::kNotFound, "tactile: no contact to fuse");
        }
        return Status::ok();
      },
      false, [&] { counters_.accepted(InputCounters::kTactile); });
  if (!r) {
    if (no_contact) {
      counters_.accepted(InputCounters::kTactile);
      MapChange none;
      none.revision = map_.revision();
      return none;
    }
    return refuse("tactile_refused", r.status());
  }
  return r;
}

Result<VoxelList> MapService::queryPoints(const std::vector<std::array<double, 3>>& points) const {
  if (points.size() > config_.query_max_points) {
    return refuse("request_too_large",
                  Status::invalid("query_points: " + std::to_string(points.size()) +
                                  " points, at most " + std::to_string(config_.query_max_points)));
  }
  return map_.read([&](const TraversabilityMap& m, uint64_t revision) -> Result<VoxelList> {
    VoxelList out;
    out.revision = revision;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      octomap::OcTreeKey key;
      if (finite3(p[0], p[1], p[2]) &&
          m.tree().coordToKeyChecked(
              octomap::point3d(static_cast<float>(p[0]), static_cast<float>(p[1]),
                               static_cast<float>(p[2])),
              key)) {
        continue;  // the common case: no message to build
      }
      const std::string what = "query_points: point " + std::to_string(i);
      if (Status s = checkPoint(m, p[0], p[1], p[2], what.c_str()); !s.isOk()) return s;
    }
    // One batch: the points by index cell, the predictions sharing their reads of the index.
    out.voxels = m.queryPoints(points);
    return out;
  });
}

Result<VoxelList> MapService::queryColumn(double x, double y) const {
  return map_.read([&](const TraversabilityMap& m, uint64_t revision) -> Result<VoxelList> {
    if (Status s = checkPoint(m, x, y, 0.0, "query_column"); !s.isOk()) return s;
    return VoxelList{revision, m.column(x, y)};
  });
}

Result<BoxPage> MapService::queryBox(const std::array<double, 3>& lo,
                                     const std::array<double, 3>& hi, uint32_t offset,
                                     uint32_t limit) const {
  return map_.read([&](const TraversabilityMap& m, uint64_t revision) -> Result<BoxPage> {
    if (Status s = checkPoint(m, lo[0], lo[1], lo[2], "query_box: lo"); !s.isOk()) return s;
    if (Status s = checkPoint(m, hi[0], hi[1], hi[2], "query_box: hi"); !s.isOk()) return s;
    for (int i = 0; i < 3; ++i) {
      if (lo[i] > hi[i]) {
        return refuse("bad_box",
                      Status::invalid("query_box: lo[" + std::to_string(i) + "] = " + fmt(lo[i]) +
                                      " is above hi[" + std::to_string(i) + "] = " + fmt(hi[i])));
      }
    }
    const auto all = m.box(octomap::point3d(static_cast<float>(lo[0]), static_cast<float>(lo[1]),
                                            static_cast<float>(lo[2])),
                           octomap::point3d(static_cast<float>(hi[0]), static_cast<float>(hi[1]),
                                            static_cast<float>(hi[2])));
    BoxPage page;
    page.revision = revision;
    page.total = static_cast<uint32_t>(all.size());
    const uint32_t n =
        limit == 0 ? config_.box_page_limit : std::min(limit, config_.box_page_limit);
    const uint32_t begin = std::min(offset, page.total);
    const uint32_t end = static_cast<uint32_t>(std::min<uint64_t>(uint64_t{begin} + n, page.total));
    page.voxels.assign(all.begin() + begin, all.begin() + end);
    page.next_offset = end;
    page.more = end < page.total;
    return page;
  });
}

Result<PathAnswer> MapService::pathCost(const std::vector<std::array<double, 3>>& polyline) const {
  return map_.read([&](const TraversabilityMap& m, uint64_t revision) -> Result<PathAnswer> {
    // The vertices first, refused under the reasons every query's points are.
    for (std::size_t i = 0; i < polyline.size(); ++i) {
      const auto& p = polyline[i];
      const std::string what = "path_cost: vertex " + std::to_string(i);
      if (Status s = checkPoint(m, p[0], p[1], p[2], what.c_str()); !s.isOk()) return s;
    }
    auto cost = octotrav::pathCost(m, polyline);
    if (!cost) return refuse("bad_path", cost.status());
    return PathAnswer{revision, *cost};
  });
}

Result<GridAnswer> MapService::grid2d(double height,
                                      const std::optional<std::array<double, 4>>& bounds) const {
  if (!std::isfinite(height)) {
    return refuse("bad_grid", Status::invalid("grid2d: height is not finite"));
  }
  return map_.read([&](const TraversabilityMap& m, uint64_t revision) -> Result<GridAnswer> {
    GridAnswer out;
    out.revision = revision;
    const double res = m.resolution();
    if (bounds) {
      const auto& b = *bounds;
      if (Status s = checkPoint(m, b[0], b[1], height, "grid2d: min corner"); !s.isOk()) return s;
      if (Status s = checkPoint(m, b[2], b[3], height, "grid2d: max corner"); !s.isOk()) return s;
      const double cells =
          (std::abs(b[2] - b[0]) / res + 1.0) * (std::abs(b[3] - b[1]) / res + 1.0);
      if (cells > static_cast<double>(config_.grid_max_cells)) {
        return refuse("request_too_large",
                      Status::invalid("grid2d: " + fmt(cells) + " cells, at most " +
                                      std::to_string(config_.grid_max_cells)));
      }
      out.grid = m.project(height, b[0], b[1], b[2], b[3]);
    } else {
      out.grid = m.project(height);
    }
    return out;
  });
}

Result<std::optional<MapChange>> MapService::refreshPending() {
  // Nothing pending: the change declines on the first copy (no revision) and says so here.
  bool nothing_pending = false;
  auto r = applyChange(
      [&](std::unique_ptr<TraversabilityMap>& map, bool first) {
        // Both copies hold the same scans: both decide alike.
        if (!map->traversabilityPending()) {
          nothing_pending = first;
          return Status(StatusCode::kNotFound, "refresh: no scan pending");
        }
        map->refreshTraversability();
        return Status::ok();
      },
      false, {}, true);
  if (!r) {
    if (nothing_pending) return std::optional<MapChange>();
    return r.status();
  }
  return std::optional<MapChange>(std::move(r.value()));
}

std::optional<std::chrono::milliseconds> MapService::untilIdleRefresh() const {
  if (config_.refresh_idle_ms == 0) return std::nullopt;
  const bool pending =
      map_.read([](const TraversabilityMap& m, uint64_t) { return m.traversabilityPending(); });
  if (!pending) return std::nullopt;
  const int64_t due_ns = last_scan_ns_.load() + int64_t{config_.refresh_idle_ms} * 1000000;
  const int64_t left_ns = std::max<int64_t>(0, due_ns - steadyNowNs());
  // Rounded up: a wait of the rounded-down time would wake just before it is due.
  return std::chrono::milliseconds((left_ns + 999999) / 1000000);
}

Status MapService::refreshIfIdle() {
  const auto until = untilIdleRefresh();
  if (!until || until->count() > 0) return Status::ok();
  auto r = refreshPending();  // the change goes to the listener
  if (!r) return r.status();
  return Status::ok();
}

unsigned MapService::pendingScans() const {
  return map_.read([](const TraversabilityMap& m, uint64_t) { return m.pendingScans(); });
}

void MapService::setChangeListener(ChangeListener listener) {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  listener_ = std::move(listener);
}

void MapService::report(const MapChange& change) {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  if (!listener_) return;
  try {
    listener_(change);
  } catch (const std::exception& e) {
    // The change is made either way; the listener's trouble must not fail what caused it.
    counters_.refused("internal_error", std::string("change listener: ") + e.what());
  }
}

Result<std::string> MapService::save(const std::string& path) {
  const std::string target = path.empty() ? config_.save_to : path;
  if (target.empty()) {
    return refuse("bad_path",
                  Status::invalid("save: no path given and the server has no --save-to file"));
  }
  // A loaded map keeps its stored scores: the file must have current ones, so pending scans
  // are folded in first, and no scan may come in before the file is written.
  auto hold = map_.holdChanges();
  // The refresh goes to the listener like every change.
  auto refreshed = refreshPending();
  if (!refreshed) return refuse("save_failed", refreshed.status());
  Status s = map_.read([&](const TraversabilityMap& m, uint64_t) { return m.save(target); });
  if (!s.isOk()) return refuse("save_failed", s);
  return target;
}

Result<MapChange> MapService::load(const std::string& path) {
  if (path.empty()) return refuse("bad_path", Status::invalid("load: no path given"));
  auto first = TraversabilityMap::load(path, params_);
  if (!first) return refuse("bad_map_file", first.status());
  auto second = copyMap(*first.value(), params_);
  if (!second) return refuse("bad_map_file", second.status());
  // Scans pending on the map replaced go with it; the new copies start with none.
  configure(*first.value(), config_);
  configure(*second.value(), config_);
  return applyChange(
      [&](std::unique_ptr<TraversabilityMap>& map, bool is_first) {
        map = is_first ? std::move(first.value()) : std::move(second.value());
        return Status::ok();
      },
      true);
}

Result<MapChange> MapService::clear() {
  return applyChange(
      [](std::unique_ptr<TraversabilityMap>& map, bool) {
        map->clear();
        return Status::ok();
      },
      true);
}

ServiceStats MapService::stats() const {
  ServiceStats s = map_.read([](const TraversabilityMap& m, uint64_t revision) {
    ServiceStats out;
    out.revision = revision;
    out.resolution = m.resolution();
    out.counts = m.counts();
    out.predictions = m.predictionMemoStats();
    return out;
  });
  s.scans = counters_.count(InputCounters::kScan);
  s.poses = counters_.count(InputCounters::kPose);
  s.flipper_states = counters_.count(InputCounters::kFlippers);
  s.tactile_frames = counters_.count(InputCounters::kTactile);
  s.scan_rate_hz = counters_.rateHz(InputCounters::kScan);
  s.pose_rate_hz = counters_.rateHz(InputCounters::kPose);
  s.flipper_rate_hz = counters_.rateHz(InputCounters::kFlippers);
  s.tactile_rate_hz = counters_.rateHz(InputCounters::kTactile);
  s.refused = counters_.refusedByReason();
  s.last_error = counters_.lastError();
  return s;
}

}  // namespace octotrav::server
