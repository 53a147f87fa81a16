#pragma once

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "Ros2Std.h"
#include "octotrav_wire/DdsError.h"

namespace octotrav::test {

/// What a ROS 2 robot puts on the wire, made with plain Cyclone DDS as rmw_cyclonedds would:
/// TF on rt/tf and rt/tf_static, PointCloud2 and PoseStamped on their topics, and readers of
/// the server's grids and markers with the QoS RViz2 asks for.
class RosSide {
 public:
  explicit RosSide(uint32_t domain)
      : participant_(dds::ddsCheck(dds_create_participant(domain, nullptr, nullptr),
                                   "dds_create_participant")) {}

  /// A writer on a topic; reliable, transient_local when latched (tf_static), else volatile.
  dds_entity_t writer(const dds_topic_descriptor_t* desc, const std::string& name, bool latched) {
    dds::DdsQos q;
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(q.get(),
                        latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, latched ? 1 : 10);
    const dds_entity_t t = topic(desc, name);
    return dds::ddsCheck(dds_create_writer(participant_.get(), t, q.get(), nullptr),
                         "dds_create_writer", name);
  }
  /// A reader; reliable, transient_local when latched (to get the last grid on joining).
  dds_entity_t reader(const dds_topic_descriptor_t* desc, const std::string& name, bool latched) {
    dds::DdsQos q;
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(q.get(),
                        latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 8);
    const dds_entity_t t = topic(desc, name);
    return dds::ddsCheck(dds_create_reader(participant_.get(), t, q.get(), nullptr),
                         "dds_create_reader", name);
  }

  /// Waits until a writer has matched a reader (the server's). @return false on timeout
  static bool waitMatched(dds_entity_t writer, double timeout_s) {
    return waitFor(timeout_s, [&] {
      dds_publication_matched_status_t st;
      return dds_get_publication_matched_status(writer, &st) == 0 && st.current_count > 0;
    });
  }
  static bool waitReaderMatched(dds_entity_t reader, double timeout_s) {
    return waitFor(timeout_s, [&] {
      dds_subscription_matched_status_t st;
      return dds_get_subscription_matched_status(reader, &st) == 0 && st.current_count > 0;
    });
  }

  template <typename F>
  static bool waitFor(double timeout_s, F&& cond) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!cond()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

  dds_entity_t participant() const { return participant_.get(); }

 private:
  dds_entity_t topic(const dds_topic_descriptor_t* desc, const std::string& name) {
    // Entities belong to the participant and go with it.
    return dds::ddsCheck(dds_create_topic(participant_.get(), desc, name.c_str(), nullptr, nullptr),
                         "dds_create_topic", name);
  }

  dds::DdsEntity participant_;
};

inline builtin_interfaces_msg_dds__Time_ stampOf(double s) {
  builtin_interfaces_msg_dds__Time_ t;
  t.sec_ = static_cast<int32_t>(std::floor(s));
  t.nanosec_ = static_cast<uint32_t>(std::lround((s - std::floor(s)) * 1e9));
  return t;
}

/// One transform and the strings it points to.
struct Tf {
  std::string parent, child;
  double stamp_s = 0;
  std::array<double, 3> t{};
  std::array<double, 4> q_wxyz{1, 0, 0, 0};
};

/// Publishes transforms as one TFMessage.
inline void publishTf(dds_entity_t writer, const std::vector<Tf>& tfs) {
  std::vector<geometry_msgs_msg_dds__TransformStamped_> ts(tfs.size());
  for (std::size_t i = 0; i < tfs.size(); ++i) {
    ts[i].header_.stamp_ = stampOf(tfs[i].stamp_s);
    ts[i].header_.frame_id_ = const_cast<char*>(tfs[i].parent.c_str());
    ts[i].child_frame_id_ = const_cast<char*>(tfs[i].child.c_str());
    ts[i].transform_.translation_ = {tfs[i].t[0], tfs[i].t[1], tfs[i].t[2]};
    ts[i].transform_.rotation_ = {tfs[i].q_wxyz[1], tfs[i].q_wxyz[2], tfs[i].q_wxyz[3],
                                  tfs[i].q_wxyz[0]};
  }
  tf2_msgs_msg_dds__TFMessage_ m{};
  m.transforms_._buffer = ts.data();
  m.transforms_._length = m.transforms_._maximum = static_cast<uint32_t>(ts.size());
  m.transforms_._release = false;
  dds::ddsCheck(dds_write(writer, &m), "dds_write", "tf");
}

/// A PointCloud2 of x, y, z float32 and an intensity float32 (point_step 16, little-endian,
/// one row), as most LiDAR drivers send it.
struct Cloud {
  std::string frame;
  double stamp_s = 0;
  std::vector<std::array<float, 3>> points;
  uint8_t x_datatype = 7;  // FLOAT32; anything else makes a cloud the server cannot read
};

inline void publishCloud(dds_entity_t writer, const Cloud& c) {
  char kx[] = "x", ky[] = "y", kz[] = "z", ki[] = "intensity";
  std::vector<sensor_msgs_msg_dds__PointField_> fields = {
      {kx, 0, c.x_datatype, 1}, {ky, 4, 7, 1}, {kz, 8, 7, 1}, {ki, 12, 7, 1}};
  std::vector<uint8_t> data(16 * c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    std::memcpy(&data[16 * i], c.points[i].data(), 12);
    const float intensity = 100.f;
    std::memcpy(&data[16 * i + 12], &intensity, 4);
  }
  sensor_msgs_msg_dds__PointCloud2_ m{};
  m.header_.stamp_ = stampOf(c.stamp_s);
  m.header_.frame_id_ = const_cast<char*>(c.frame.c_str());
  m.height_ = 1;
  m.width_ = static_cast<uint32_t>(c.points.size());
  m.fields_._buffer = fields.data();
  m.fields_._length = m.fields_._maximum = static_cast<uint32_t>(fields.size());
  m.fields_._release = false;
  m.is_bigendian_ = false;
  m.point_step_ = 16;
  m.row_step_ = 16 * m.width_;
  m.data_._buffer = data.data();
  m.data_._length = m.data_._maximum = static_cast<uint32_t>(data.size());
  m.data_._release = false;
  m.is_dense_ = true;
  dds::ddsCheck(dds_write(writer, &m), "dds_write", "cloud");
}

/// A flat floor at z_sensor below the sensor over [-half, half]^2 every spacing m.
inline std::vector<std::array<float, 3>> floorPoints(double half, double spacing, float z_sensor) {
  std::vector<std::array<float, 3>> pts;
  const int n = static_cast<int>(std::lround(2 * half / spacing));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      pts.push_back({static_cast<float>(-half + i * spacing),
                     static_cast<float>(-half + j * spacing), z_sensor});
    }
  }
  return pts;
}

/// Takes every sample of a reader into `out` (typed, freed by the caller's desc).
template <typename T>
int takeAll(dds_entity_t reader, std::vector<T>& out, const dds_topic_descriptor_t* desc) {
  int n = 0;
  for (;;) {
    T s{};
    void* samples[1] = {&s};
    dds_sample_info_t info;
    if (dds_take(reader, samples, &info, 1, 1) != 1) break;
    if (!info.valid_data) {
      dds_sample_free(&s, desc, DDS_FREE_CONTENTS);
      continue;
    }
    out.push_back(s);  // shallow: the caller frees each with dds_sample_free
    ++n;
  }
  return n;
}

}  // namespace octotrav::test
