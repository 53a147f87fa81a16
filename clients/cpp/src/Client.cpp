#include "octotrav_client/Client.h"

#include <dds/dds.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include "OctoTravMsgs.h"
#include "OctoTravSrvs.h"
#include "ServiceCaller.h"
#include "octotrav_wire/Borrow.h"
#include "octotrav_wire/DdsError.h"
#include "octotrav_wire/Names.h"
#include "octotrav_wire/QosProfiles.h"
#include "octotrav_wire/Services.h"

namespace octotrav::client {
namespace {

using dds::borrow;
using dds::ddsCheck;
using dds::DdsEntity;

builtin_interfaces_msg_dds__Time_ toTime(double stamp_s) {
  builtin_interfaces_msg_dds__Time_ t{};
  if (!std::isfinite(stamp_s)) {
    // The server refuses it; keep the value recognisable rather than undefined.
    t.sec_ = INT32_MIN;
    return t;
  }
  const double sec = std::floor(stamp_s);
  t.sec_ = static_cast<int32_t>(sec);
  t.nanosec_ = static_cast<uint32_t>(std::min(999999999.0, std::round((stamp_s - sec) * 1e9)));
  return t;
}

geometry_msgs_msg_dds__Pose_ toPose(const Pose& p) {
  geometry_msgs_msg_dds__Pose_ out{};
  out.position_ = {p.x, p.y, p.z};
  out.orientation_.w_ = p.qw;
  out.orientation_.x_ = p.qx;
  out.orientation_.y_ = p.qy;
  out.orientation_.z_ = p.qz;
  return out;
}

std::vector<geometry_msgs_msg_dds__Point_> toPoints(const std::vector<Point>& pts) {
  std::vector<geometry_msgs_msg_dds__Point_> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) out[i] = {pts[i].x, pts[i].y, pts[i].z};
  return out;
}

Voxel fromVoxel(const octotrav_msgs_msg_dds__Voxel_& v) {
  Voxel out;
  out.found = v.found_;
  out.key = {v.key_[0], v.key_[1], v.key_[2]};
  out.x = v.center_.x_;
  out.y = v.center_.y_;
  out.z = v.center_.z_;
  out.state = static_cast<State>(v.state_);
  out.t = v.t_;
  out.sigma2 = v.sigma2_;
  out.flags = v.flags_;
  return out;
}

std::vector<Voxel> fromVoxels(const dds_sequence_octotrav_msgs_msg_dds__Voxel_& seq) {
  std::vector<Voxel> out;
  out.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) out.push_back(fromVoxel(seq._buffer[i]));
  return out;
}

Stats fromStatus(const octotrav_msgs_msg_dds__Status_& m) {
  Stats s;
  s.revision = m.revision_;
  s.resolution = m.resolution_;
  s.bounds_min = {m.bounds_min_.x_, m.bounds_min_.y_, m.bounds_min_.z_};
  s.bounds_max = {m.bounds_max_.x_, m.bounds_max_.y_, m.bounds_max_.z_};
  s.leaf_nodes = m.leaf_nodes_;
  s.occupied_voxels = m.occupied_voxels_;
  s.free_voxels = m.free_voxels_;
  s.surface_voxels = m.surface_voxels_;
  s.traversable = m.traversable_;
  s.non_traversable = m.non_traversable_;
  s.unknown_surface = m.unknown_surface_;
  s.touched = m.touched_;
  s.scans = m.scans_;
  s.poses = m.poses_;
  s.flipper_states = m.flipper_states_;
  s.tactile_frames = m.tactile_frames_;
  s.scan_rate_hz = m.scan_rate_hz_;
  s.pose_rate_hz = m.pose_rate_hz_;
  s.flipper_rate_hz = m.flipper_rate_hz_;
  s.tactile_rate_hz = m.tactile_rate_hz_;
  for (uint32_t i = 0; i < m.refused_._length; ++i) {
    const auto& r = m.refused_._buffer[i];
    s.refused[r.reason_ ? r.reason_ : ""] = r.count_;
  }
  s.last_error = m.last_error_ ? m.last_error_ : "";
  return s;
}

/// A writer of one input topic that waits for the server's reader before its first sample.
struct InputWriter {
  std::string name;
  DdsEntity topic, writer;
  void open(dds_entity_t participant, const dds_topic_descriptor_t* desc, const char* topic_name) {
    name = topic_name;
    dds::DdsQos qos;
    dds::QosProfiles::stream(qos, 16);
    topic = DdsEntity(ddsCheck(dds_create_topic(participant, desc, topic_name, nullptr, nullptr),
                               "dds_create_topic", name));
    writer = DdsEntity(ddsCheck(dds_create_writer(participant, topic.get(), qos.get(), nullptr),
                                "dds_create_writer", name));
  }
  void write(const void* sample, double timeout_s) {
    const auto deadline = deadlineAfter(timeout_s);
    for (;;) {
      dds_publication_matched_status_t pm;
      ddsCheck(dds_get_publication_matched_status(writer.get(), &pm),
               "dds_get_publication_matched_status", name);
      if (pm.current_count > 0) break;
      if (Clock::now() >= deadline) {
        throw TimeoutError("octotrav: no server reads '" + name + "' within " +
                           std::to_string(timeout_s) + " s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ddsCheck(dds_write(writer.get(), sample), "dds_write", name);
  }
};

/// A reader of an output topic with a waitset on its data.
struct OutputReader {
  DdsEntity topic, reader, ready, waitset;
  void open(dds_entity_t participant, const dds_topic_descriptor_t* desc, const char* name,
            bool latched) {
    dds::DdsQos qos;
    if (latched) {
      dds::QosProfiles::latched(qos);
    } else {
      dds::QosProfiles::stream(qos, 256);
    }
    topic = DdsEntity(ddsCheck(dds_create_topic(participant, desc, name, nullptr, nullptr),
                               "dds_create_topic", name));
    reader = DdsEntity(ddsCheck(dds_create_reader(participant, topic.get(), qos.get(), nullptr),
                                "dds_create_reader", name));
    ready = DdsEntity(ddsCheck(dds_create_readcondition(reader.get(), DDS_ANY_STATE),
                               "dds_create_readcondition", name));
    waitset = DdsEntity(ddsCheck(dds_create_waitset(participant), "dds_create_waitset"));
    ddsCheck(dds_waitset_attach(waitset.get(), ready.get(), 0), "dds_waitset_attach");
  }
  bool matched() const {
    dds_subscription_matched_status_t sm;
    if (dds_get_subscription_matched_status(reader.get(), &sm) < 0) return false;
    return sm.current_count > 0;
  }
  /// Takes (or, for the latest status, reads) one sample and calls f on it; false on timeout.
  template <typename T, typename F>
  bool next(double timeout_s, bool take, F&& f) {
    const auto deadline = deadlineAfter(timeout_s);
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      const dds_return_t n = take ? dds_take(reader.get(), samples, info, 1, 1)
                                  : dds_read(reader.get(), samples, info, 1, 1);
      if (n > 0) {
        const bool valid = info[0].valid_data;
        if (valid) f(*static_cast<const T*>(samples[0]));
        dds_return_loan(reader.get(), samples, n);
        if (valid) return true;
        continue;
      }
      const dds_duration_t left = remaining(deadline);
      if (left <= 0) return false;
      dds_attach_t triggered[1];
      dds_waitset_wait(waitset.get(), triggered, 1, left);
    }
  }
};

uint64_t foldGuid(const dds_guid_t& g) {
  // FNV-1a over the 16 bytes: a stable 64-bit id for the request header.
  uint64_t h = 1469598103934665603ull;
  for (unsigned char b : g.v) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

struct Client::Impl {
  DdsEntity participant;
  std::unique_ptr<ServiceCaller<octotrav_msgs_srv_dds__QueryPoints_Request_,
                                octotrav_msgs_srv_dds__QueryPoints_Response_>>
      query_points;
  std::unique_ptr<ServiceCaller<octotrav_msgs_srv_dds__QueryBox_Request_,
                                octotrav_msgs_srv_dds__QueryBox_Response_>>
      query_box;
  std::unique_ptr<ServiceCaller<octotrav_msgs_srv_dds__QueryColumn_Request_,
                                octotrav_msgs_srv_dds__QueryColumn_Response_>>
      query_column;
  std::unique_ptr<ServiceCaller<octotrav_msgs_srv_dds__PathCost_Request_,
                                octotrav_msgs_srv_dds__PathCost_Response_>>
      path_cost;
  std::unique_ptr<ServiceCaller<octotrav_msgs_srv_dds__Grid2D_Request_,
                                octotrav_msgs_srv_dds__Grid2D_Response_>>
      grid2d;
  std::unique_ptr<
      ServiceCaller<octotrav_msgs_srv_dds__Save_Request_, octotrav_msgs_srv_dds__Save_Response_>>
      save;
  std::unique_ptr<
      ServiceCaller<octotrav_msgs_srv_dds__Load_Request_, octotrav_msgs_srv_dds__Load_Response_>>
      load;
  std::unique_ptr<
      ServiceCaller<octotrav_msgs_srv_dds__Stats_Request_, octotrav_msgs_srv_dds__Stats_Response_>>
      stats;
  std::unique_ptr<
      ServiceCaller<octotrav_msgs_srv_dds__Clear_Request_, octotrav_msgs_srv_dds__Clear_Response_>>
      clear;
  InputWriter scan, pose, flippers, tactile;
  OutputReader updates, status;

  explicit Impl(const ClientOptions& o) {
    participant = DdsEntity(ddsCheck(
        dds_create_participant(o.domain ? *o.domain : DDS_DOMAIN_DEFAULT, nullptr, nullptr),
        "dds_create_participant"));
    const dds_entity_t p = participant.get();
    query_points =
        dds::makeService<decltype(query_points)::element_type>(p, dds::Services::kQueryPoints);
    query_box = dds::makeService<decltype(query_box)::element_type>(p, dds::Services::kQueryBox);
    query_column =
        dds::makeService<decltype(query_column)::element_type>(p, dds::Services::kQueryColumn);
    path_cost = dds::makeService<decltype(path_cost)::element_type>(p, dds::Services::kPathCost);
    grid2d = dds::makeService<decltype(grid2d)::element_type>(p, dds::Services::kGrid2D);
    save = dds::makeService<decltype(save)::element_type>(p, dds::Services::kSave);
    load = dds::makeService<decltype(load)::element_type>(p, dds::Services::kLoad);
    stats = dds::makeService<decltype(stats)::element_type>(p, dds::Services::kStats);
    clear = dds::makeService<decltype(clear)::element_type>(p, dds::Services::kClear);
    scan.open(p, &octotrav_msgs_msg_dds__Scan__desc, dds::Names::kScan);
    pose.open(p, &geometry_msgs_msg_dds__PoseStamped__desc, dds::Names::kPose);
    flippers.open(p, &octotrav_msgs_msg_dds__FlipperState__desc, dds::Names::kFlippers);
    tactile.open(p, &octotrav_msgs_msg_dds__TactileFrame__desc, dds::Names::kTactile);
    updates.open(p, &octotrav_msgs_msg_dds__MapUpdate__desc, dds::Names::kUpdates, false);
    status.open(p, &octotrav_msgs_msg_dds__Status__desc, dds::Names::kStatus, true);
  }

  bool allMatched() const {
    return query_points->matched() && query_box->matched() && query_column->matched() &&
           path_cost->matched() && grid2d->matched() && save->matched() && load->matched() &&
           stats->matched() && clear->matched() && updates.matched() && status.matched();
  }
};

template <typename Service, typename Req, typename Read>
void Client::request(Service& service, Req& req, Read&& read) {
  service.request(req, guid_, takeSequenceNumber(), timeout_s_, last_revision_,
                  std::forward<Read>(read));
}

Client::Client(ClientOptions options)
    : impl_(std::make_unique<Impl>(options)), timeout_s_(options.timeout_s) {
  dds_guid_t g;
  ddsCheck(dds_get_guid(impl_->participant.get(), &g), "dds_get_guid");
  guid_ = foldGuid(g);
}

Client::~Client() = default;

bool Client::waitForServer(double timeout_s) {
  const auto deadline = deadlineAfter(timeout_s);
  while (!impl_->allMatched()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

std::vector<Voxel> Client::queryPoints(const std::vector<Point>& points) {
  auto pts = toPoints(points);
  octotrav_msgs_srv_dds__QueryPoints_Request_ req{};
  borrow(req.points_, pts);
  std::vector<Voxel> out;
  request(*impl_->query_points, req, [&](const auto& rsp) { out = fromVoxels(rsp.voxels_); });
  return out;
}

std::vector<Voxel> Client::queryColumn(double x, double y) {
  octotrav_msgs_srv_dds__QueryColumn_Request_ req{};
  req.x_ = x;
  req.y_ = y;
  std::vector<Voxel> out;
  request(*impl_->query_column, req, [&](const auto& rsp) { out = fromVoxels(rsp.voxels_); });
  return out;
}

BoxPage Client::queryBox(const Point& lo, const Point& hi, uint32_t offset, uint32_t limit) {
  octotrav_msgs_srv_dds__QueryBox_Request_ req{};
  req.lo_ = {lo.x, lo.y, lo.z};
  req.hi_ = {hi.x, hi.y, hi.z};
  req.offset_ = offset;
  req.limit_ = limit;
  BoxPage out;
  request(*impl_->query_box, req, [&](const auto& rsp) {
    out.revision = rsp.revision_;
    out.voxels = fromVoxels(rsp.voxels_);
    out.total = rsp.total_;
    out.next_offset = rsp.next_offset_;
    out.more = rsp.more_;
  });
  return out;
}

PathCost Client::pathCost(const std::vector<Point>& polyline) {
  auto pts = toPoints(polyline);
  octotrav_msgs_srv_dds__PathCost_Request_ req{};
  borrow(req.polyline_, pts);
  PathCost out;
  request(*impl_->path_cost, req, [&](const auto& rsp) {
    out.revision = rsp.revision_;
    out.cost = rsp.cost_;
    out.max_t = rsp.max_t_;
    out.blocked = rsp.blocked_;
    out.first_blocked = {rsp.first_blocked_.x_, rsp.first_blocked_.y_, rsp.first_blocked_.z_};
    out.touched_share = rsp.touched_share_;
    out.length = rsp.length_;
    out.samples = rsp.samples_;
  });
  return out;
}

Grid Client::grid2d(double height, const std::optional<std::array<double, 4>>& bounds) {
  octotrav_msgs_srv_dds__Grid2D_Request_ req{};
  req.height_ = height;
  req.use_bounds_ = bounds.has_value();
  if (bounds) {
    req.min_x_ = (*bounds)[0];
    req.min_y_ = (*bounds)[1];
    req.max_x_ = (*bounds)[2];
    req.max_y_ = (*bounds)[3];
  }
  Grid out;
  request(*impl_->grid2d, req, [&](const auto& rsp) {
    out.revision = rsp.revision_;
    out.resolution = rsp.resolution_;
    out.origin_x = rsp.origin_.x_;
    out.origin_y = rsp.origin_.y_;
    out.height = rsp.origin_.z_;
    out.width = rsp.width_;
    out.rows = rsp.rows_;
    out.data.assign(rsp.data_._buffer, rsp.data_._buffer + rsp.data_._length);
  });
  return out;
}

std::string Client::save(const std::string& path) {
  octotrav_msgs_srv_dds__Save_Request_ req{};
  req.path_ = borrow(path);
  std::string out;
  request(*impl_->save, req, [&](const auto& rsp) { out = rsp.path_ ? rsp.path_ : ""; });
  return out;
}

uint64_t Client::load(const std::string& path) {
  octotrav_msgs_srv_dds__Load_Request_ req{};
  req.path_ = borrow(path);
  uint64_t out = 0;
  request(*impl_->load, req, [&](const auto& rsp) { out = rsp.surface_voxels_; });
  return out;
}

void Client::clear() {
  octotrav_msgs_srv_dds__Clear_Request_ req{};
  request(*impl_->clear, req, [](const auto&) {});
}

Stats Client::stats() {
  octotrav_msgs_srv_dds__Stats_Request_ req{};
  Stats out;
  request(*impl_->stats, req, [&](const auto& rsp) { out = fromStatus(rsp.stats_); });
  return out;
}

void Client::publishScan(const std::vector<float>& xyz, const Pose& sensor, double stamp_s) {
  std::vector<float> pts = xyz;
  const std::string frame = "map";
  octotrav_msgs_msg_dds__Scan_ msg{};
  msg.header_.stamp_ = toTime(stamp_s);
  msg.header_.frame_id_ = borrow(frame);
  msg.sensor_pose_ = toPose(sensor);
  borrow(msg.points_, pts);
  impl_->scan.write(&msg, timeout_s_);
}

void Client::publishPose(const Pose& base, double stamp_s) {
  const std::string frame = "map";
  geometry_msgs_msg_dds__PoseStamped_ msg{};
  msg.header_.stamp_ = toTime(stamp_s);
  msg.header_.frame_id_ = borrow(frame);
  msg.pose_ = toPose(base);
  impl_->pose.write(&msg, timeout_s_);
}

void Client::publishFlippers(const std::array<double, 4>& angles_rad, double stamp_s) {
  const std::string frame = "base_link";
  octotrav_msgs_msg_dds__FlipperState_ msg{};
  msg.header_.stamp_ = toTime(stamp_s);
  msg.header_.frame_id_ = borrow(frame);
  for (int i = 0; i < 4; ++i) msg.angles_rad_[i] = angles_rad[i];
  impl_->flippers.write(&msg, timeout_s_);
}

void Client::publishTactile(const std::string& module_id, uint16_t rows, uint16_t cols,
                            const std::vector<float>& raw, double stamp_s) {
  std::vector<float> values = raw;
  const std::string frame = module_id;
  octotrav_msgs_msg_dds__TactileFrame_ msg{};
  msg.header_.stamp_ = toTime(stamp_s);
  msg.header_.frame_id_ = borrow(frame);
  msg.module_id_ = borrow(module_id);
  msg.rows_ = rows;
  msg.cols_ = cols;
  borrow(msg.raw_, values);
  impl_->tactile.write(&msg, timeout_s_);
}

std::optional<MapUpdate> Client::nextUpdate(double timeout_s) {
  MapUpdate out;
  const bool got =
      impl_->updates.next<octotrav_msgs_msg_dds__MapUpdate_>(timeout_s, true, [&](const auto& m) {
        out.revision = m.revision_;
        out.resolution = m.resolution_;
        out.voxels = fromVoxels(m.voxels_);
      });
  if (!got) return std::nullopt;
  return out;
}

std::optional<Stats> Client::latestStatus(double timeout_s) {
  Stats out;
  const bool got = impl_->status.next<octotrav_msgs_msg_dds__Status_>(
      timeout_s, false, [&](const auto& m) { out = fromStatus(m); });
  if (!got) return std::nullopt;
  return out;
}

}  // namespace octotrav::client
