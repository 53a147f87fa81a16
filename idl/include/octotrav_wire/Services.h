#pragma once

#include <dds/dds.h>

#include <memory>

#include "OctoTravSrvs.h"

namespace octotrav::dds {

/// One service of the wire: its name (/octotrav/<name>) and its request and reply types. The
/// server's endpoints and the client's callers are both made from this one table.
struct ServiceSpec {
  const char* name;
  const dds_topic_descriptor_t* request;
  const dds_topic_descriptor_t* response;
};

struct Services {
  static constexpr ServiceSpec kQueryPoints{"query_points",
                                            &octotrav_msgs_srv_dds__QueryPoints_Request__desc,
                                            &octotrav_msgs_srv_dds__QueryPoints_Response__desc};
  static constexpr ServiceSpec kQueryBox{"query_box",
                                         &octotrav_msgs_srv_dds__QueryBox_Request__desc,
                                         &octotrav_msgs_srv_dds__QueryBox_Response__desc};
  static constexpr ServiceSpec kQueryColumn{"query_column",
                                            &octotrav_msgs_srv_dds__QueryColumn_Request__desc,
                                            &octotrav_msgs_srv_dds__QueryColumn_Response__desc};
  static constexpr ServiceSpec kPathCost{"path_cost",
                                         &octotrav_msgs_srv_dds__PathCost_Request__desc,
                                         &octotrav_msgs_srv_dds__PathCost_Response__desc};
  static constexpr ServiceSpec kGrid2D{"grid2d", &octotrav_msgs_srv_dds__Grid2D_Request__desc,
                                       &octotrav_msgs_srv_dds__Grid2D_Response__desc};
  static constexpr ServiceSpec kSave{"save", &octotrav_msgs_srv_dds__Save_Request__desc,
                                     &octotrav_msgs_srv_dds__Save_Response__desc};
  static constexpr ServiceSpec kLoad{"load", &octotrav_msgs_srv_dds__Load_Request__desc,
                                     &octotrav_msgs_srv_dds__Load_Response__desc};
  static constexpr ServiceSpec kStats{"stats", &octotrav_msgs_srv_dds__Stats_Request__desc,
                                      &octotrav_msgs_srv_dds__Stats_Response__desc};
  static constexpr ServiceSpec kClear{"clear", &octotrav_msgs_srv_dds__Clear_Request__desc,
                                      &octotrav_msgs_srv_dds__Clear_Response__desc};
};

/// Makes a service endpoint or caller T(participant, name, request type, reply type).
template <typename T>
std::unique_ptr<T> makeService(dds_entity_t participant, const ServiceSpec& s) {
  return std::make_unique<T>(participant, s.name, s.request, s.response);
}

}  // namespace octotrav::dds
