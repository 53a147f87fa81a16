#include "server/dds/Ros2Bridge.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "Ros2Std.h"
#include "octotrav_wire/DdsError.h"
#include "octotrav_wire/QosProfiles.h"
#include "server/dds/Conversions.h"
#include "server/dds/Ros2Messages.h"
#include "server/ros2/PendingClouds.h"
#include "server/ros2/RosNames.h"
#include "server/ros2/TransformBuffer.h"

namespace octotrav::dds {
namespace {

constexpr const char* kTf = "rt/tf";
constexpr const char* kTfStatic = "rt/tf_static";
constexpr const char* kMarkers = "rt/octotrav/markers";

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

/// A reader with its read condition.
struct Reader {
  DdsEntity topic, reader, ready;
  void open(dds_entity_t p, const dds_topic_descriptor_t* desc, const std::string& name,
            const DdsQos& qos) {
    topic = DdsEntity(ddsCheck(dds_create_topic(p, desc, name.c_str(), nullptr, nullptr),
                               "dds_create_topic", name));
    reader = DdsEntity(
        ddsCheck(dds_create_reader(p, topic.get(), qos.get(), nullptr), "dds_create_reader", name));
    ready = DdsEntity(ddsCheck(dds_create_readcondition(reader.get(), DDS_ANY_STATE),
                               "dds_create_readcondition", name));
  }
  /// Takes every pending sample (loaned) and calls f(const T&) for each. @return samples taken
  template <typename T, typename F>
  int drain(F&& f) {
    if (reader.get() == 0) return 0;
    int taken = 0;
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      const dds_return_t n = dds_take(reader.get(), samples, info, 1, 1);
      if (n <= 0) return taken;
      ++taken;
      if (info[0].valid_data) f(*static_cast<const T*>(samples[0]));
      dds_return_loan(reader.get(), samples, n);
    }
  }
};

struct Writer {
  DdsEntity topic, writer;
  void open(dds_entity_t p, const dds_topic_descriptor_t* desc, const std::string& name) {
    // Transient-local and reliable, as ROS 2's map_server: RViz2 gets the last one on joining,
    // and readers of any reliability or durability match.
    DdsQos qos;
    QosProfiles::latched(qos);
    topic = DdsEntity(ddsCheck(dds_create_topic(p, desc, name.c_str(), nullptr, nullptr),
                               "dds_create_topic", name));
    writer = DdsEntity(
        ddsCheck(dds_create_writer(p, topic.get(), qos.get(), nullptr), "dds_create_writer", name));
  }
};

}  // namespace

struct Ros2Bridge::Impl {
  server::MapService& service;
  std::string map_frame;
  ros2::Ros2Options options;
  Reader cloud, tf, tf_static, pose;
  std::vector<Writer> grids;
  Writer markers;
  // Input thread only.
  ros2::TransformBuffer buffer;
  ros2::PendingClouds pending;
  // Output thread only.
  double next_grid_s = 0, next_marker_s = 0;
  std::optional<uint64_t> grid_revision, marker_revision;

  Impl(dds_entity_t p, server::MapService& s, std::string frame, ros2::Ros2Options o)
      : service(s),
        map_frame(std::move(frame)),
        options(std::move(o)),
        pending(options.tf_wait_s, options.max_waiting_clouds) {
    if (!options.cloud_topic.empty()) {
      // Best effort: it matches sensor drivers' SensorDataQoS (best effort) and reliable
      // publishers alike; a reliable reader would not see the former at all.
      DdsQos q;
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 4);
      cloud.open(p, &sensor_msgs_msg_dds__PointCloud2__desc, ros2::ddsTopicOf(options.cloud_topic),
                 q);
      DdsQos tq;
      QosProfiles::stream(tq, 100);  // tf2's broadcasters: reliable, volatile, depth 100
      tf.open(p, &tf2_msgs_msg_dds__TFMessage__desc, kTf, tq);
      DdsQos sq;
      QosProfiles::stream(sq, 100);
      // tf_static is latched: transient-local, so transforms sent before we started arrive.
      dds_qset_durability(sq.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      tf_static.open(p, &tf2_msgs_msg_dds__TFMessage__desc, kTfStatic, sq);
    }
    if (!options.pose_topic.empty()) {
      DdsQos q;
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 64);
      pose.open(p, &geometry_msgs_msg_dds__PoseStamped__desc, ros2::ddsTopicOf(options.pose_topic),
                q);
    }
    grids.resize(options.floors.size());
    for (std::size_t i = 0; i < options.floors.size(); ++i) {
      grids[i].open(p, &nav_msgs_msg_dds__OccupancyGrid__desc,
                    "rt/octotrav/grid/" + options.floors[i].name);
    }
    if (options.marker_rate_hz > 0) {
      markers.open(p, &visualization_msgs_msg_dds__MarkerArray__desc, kMarkers);
    }
  }

  // --- inputs ---------------------------------------------------------------------------------
  void addTransforms(const tf2_msgs_msg_dds__TFMessage_& m, bool is_static) {
    for (uint32_t i = 0; i < m.transforms_._length; ++i) {
      const auto& t = m.transforms_._buffer[i];
      Status s = buffer.add(t.header_.frame_id_ ? t.header_.frame_id_ : "",
                            t.child_frame_id_ ? t.child_frame_id_ : "", toSeconds(t.header_.stamp_),
                            toRigid(t.transform_), is_static);
      if (!s.isOk()) service.countRefusal("bad_transform", s.message());
    }
  }

  void addPose(const geometry_msgs_msg_dds__PoseStamped_& p) {
    const std::string parent = p.header_.frame_id_ ? p.header_.frame_id_ : "";
    Status s = buffer.add(parent.empty() ? map_frame : parent, options.pose_frame,
                          toSeconds(p.header_.stamp_), toRigid(p.pose_), false);
    if (!s.isOk()) service.countRefusal("bad_pose", "pose topic: " + s.message());
  }

  void takeCloud(const sensor_msgs_msg_dds__PointCloud2_& c) {
    const std::string frame = c.header_.frame_id_ ? c.header_.frame_id_ : "";
    const double stamp = toSeconds(c.header_.stamp_);
    auto decoded = ros2::decodePointCloud(toPointCloudIn(c), options.max_cloud_points);
    if (!decoded) {
      service.countRefusal("bad_cloud", decoded.status().message());
      return;
    }
    if (frame.empty()) {
      service.countRefusal("bad_cloud", "PointCloud2: header.frame_id is empty");
      return;
    }
    if (decoded->points == 0) {
      // Nothing to insert; taking it would only make a new map revision.
      service.countRefusal("bad_cloud", "PointCloud2 in frame '" + frame + "' has no points");
      return;
    }
    ros2::PendingCloud pc;
    pc.frame = frame;
    pc.stamp_s = stamp;
    pc.arrived_s = steadyNow();
    pc.xyz = std::move(decoded->xyz);
    pending.push(std::move(pc),
                 [&](ros2::PendingCloud&& old, const std::string& why) { refuseCloud(old, why); });
  }

  void refuseCloud(const ros2::PendingCloud& c, const std::string& why) {
    service.countRefusal("no_transform", "PointCloud2 in frame '" + c.frame + "' at " +
                                             fmt(c.stamp_s) + " s: no transform from '" +
                                             map_frame + "' within " + fmt(options.tf_wait_s) +
                                             " s: " + why);
  }

  bool poll() {
    int taken = tf_static.drain<tf2_msgs_msg_dds__TFMessage_>(
        [&](const auto& m) { addTransforms(m, true); });
    taken +=
        tf.drain<tf2_msgs_msg_dds__TFMessage_>([&](const auto& m) { addTransforms(m, false); });
    taken += pose.drain<geometry_msgs_msg_dds__PoseStamped_>([&](const auto& m) { addPose(m); });
    taken += cloud.drain<sensor_msgs_msg_dds__PointCloud2_>([&](const auto& m) { takeCloud(m); });
    const std::size_t before = pending.size();
    bool inserted = false;
    pending.poll(
        steadyNow(),
        [&](const std::string& frame, double stamp) {
          return buffer.lookup(map_frame, frame, stamp);
        },
        [&](ros2::PendingCloud&& c, const ros2::Rigid& T) {
          // The same path as a Scan sample: the service checks, inserts and counts.
          server::ScanIn scan;
          scan.stamp_s = c.stamp_s;
          scan.sensor_pose = {T.t.x(), T.t.y(), T.t.z(), T.q.w(), T.q.x(), T.q.y(), T.q.z()};
          scan.xyz = std::move(c.xyz);
          (void)service.insertScan(scan);  // its change goes to the service's listener
          inserted = true;
        },
        [&](ros2::PendingCloud&& c, const std::string& why) { refuseCloud(c, why); });
    return taken > 0 || inserted || pending.size() != before;
  }

  // --- outputs --------------------------------------------------------------------------------
  void publishGrids() {
    const uint64_t rev = service.revision();
    if (grid_revision && *grid_revision == rev) return;
    const auto stamp = nowStamp();
    std::optional<uint64_t> published;
    for (std::size_t i = 0; i < grids.size(); ++i) {
      auto r = service.grid2d(options.floors[i].height, std::nullopt);
      if (!r || r->grid.width == 0 || r->grid.rows == 0) continue;  // nothing mapped yet
      GridSample sample;
      fillGrid(ros2::toOccupancyGrid(r->grid), map_frame, stamp, sample);
      ddsCheck(dds_write(grids[i].writer.get(), &sample.msg), "dds_write", "grid");
      published = r->revision;
    }
    if (published) grid_revision = rev;
  }

  void publishMarkers() {
    const server::ServiceStats st = service.stats();
    if (marker_revision && *marker_revision == st.revision) return;
    if (st.counts.surface_voxels == 0) {
      // A map emptied (clear, load) after markers were sent: delete them in RViz.
      if (marker_revision) publish(ros2::SurfaceMarkers{}, st.revision);
      return;
    }
    const double pad = 0.5 * st.resolution;
    const std::array<double, 3> lo = {st.counts.min[0] - pad, st.counts.min[1] - pad,
                                      st.counts.min[2] - pad};
    const std::array<double, 3> hi = {st.counts.max[0] + pad, st.counts.max[1] + pad,
                                      st.counts.max[2] + pad};
    std::vector<VoxelAnswer> voxels;
    uint32_t offset = 0;
    uint64_t revision = 0;
    for (;;) {
      auto page = service.queryBox(lo, hi, offset, 0);
      if (!page) return;  // counted by the service; tried again at the next change
      if (offset == 0) revision = page->revision;
      if (page->revision != revision) return;  // changed while paging: the next tick retries
      voxels.insert(voxels.end(), page->voxels.begin(), page->voxels.end());
      if (!page->more || voxels.size() >= options.marker_max_voxels) break;
      offset = page->next_offset;
    }
    publish(ros2::buildSurfaceMarkers(voxels, st.resolution, options.marker_max_voxels), revision);
  }

  void publish(const ros2::SurfaceMarkers& m, uint64_t revision) {
    MarkerArraySample sample;
    fillMarkers(m, map_frame, nowStamp(), sample);
    ddsCheck(dds_write(markers.writer.get(), &sample.msg), "dds_write", kMarkers);
    marker_revision = revision;
  }

  void publishDue() {
    const double now = steadyNow();
    if (!grids.empty() && options.grid_rate_hz > 0 && now >= next_grid_s) {
      next_grid_s = now + 1.0 / options.grid_rate_hz;
      publishGrids();
    }
    if (markers.writer.get() != 0 && now >= next_marker_s) {
      next_marker_s = now + 1.0 / options.marker_rate_hz;
      publishMarkers();
    }
  }
};

Ros2Bridge::Ros2Bridge(dds_entity_t participant, server::MapService& service, std::string map_frame,
                       ros2::Ros2Options options)
    : impl_(
          std::make_unique<Impl>(participant, service, std::move(map_frame), std::move(options))) {}

Ros2Bridge::~Ros2Bridge() = default;

std::vector<dds_entity_t> Ros2Bridge::conditions() const {
  std::vector<dds_entity_t> out;
  for (const Reader* r : {&impl_->cloud, &impl_->tf, &impl_->tf_static, &impl_->pose}) {
    if (r->ready.get() != 0) out.push_back(r->ready.get());
  }
  return out;
}

bool Ros2Bridge::pollInputs() { return impl_->poll(); }

bool Ros2Bridge::waiting() const { return !impl_->pending.empty(); }

void Ros2Bridge::publishDue() { impl_->publishDue(); }

double Ros2Bridge::period_s() const {
  double p = 1.0;
  if (!impl_->grids.empty() && impl_->options.grid_rate_hz > 0)
    p = std::min(p, 1.0 / impl_->options.grid_rate_hz);
  if (impl_->options.marker_rate_hz > 0) p = std::min(p, 1.0 / impl_->options.marker_rate_hz);
  return p;
}

}  // namespace octotrav::dds
