#pragma once

#include <dds/dds.h>

#include "octotrav_wire/DdsError.h"

namespace octotrav::dds {

/// The QoS of each kind of endpoint, in one place so that the server and the clients agree.
/// Everything is reliable: on loopback a lost scan or reply costs more than a retransmission.
struct QosProfiles {
  /// Inputs (scan, pose, flippers, tactile) and map updates: reliable, volatile, recent ones.
  static void stream(DdsQos& q, int32_t depth) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, depth);
  }
  /// The status topic: the last one is kept for readers that join later (transient-local).
  static void latched(DdsQos& q) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
  }
  /// Service requests and replies (ROS 2's services default: reliable, volatile).
  static void service(DdsQos& q) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 64);
  }
};

}  // namespace octotrav::dds
