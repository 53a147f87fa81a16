#include "server/ServerOptions.h"

#include <cmath>
#include <cstdlib>
#include <set>

#include "server/ros2/RosNames.h"

namespace octotrav::server {

const char* ServerOptions::usage() {
  return "usage: octotrav-server [--robot CONFIG] [--map MAP.ot] [--save-to MAP.ot]\n"
         "                       [--autosave SECONDS] [--domain N] [--refresh-every N]\n"
         "                       [--refresh-idle-ms MS] [--threads N|auto]\n"
         "                       [--prediction-memo on|off]\n"
         "                       [--cloud-topic NAME] [--map-frame NAME]\n"
         "                       [--floors NAME:HEIGHT[,...]] [...]\n"
         "  --robot CONFIG      robot YAML (default: the shipped tracked_rescue.yaml)\n"
         "  --map MAP.ot        TravOcTree map loaded at start\n"
         "  --save-to MAP.ot    where save requests, autosave and shutdown write (default: --map)\n"
         "  --autosave SECONDS  save every SECONDS (0: only on SIGINT/SIGTERM)\n"
         "  --domain N          DDS domain id, wins over the Cyclone DDS configuration\n"
         "  --refresh-every N   update the traversability scores once every N scans (default 1:\n"
         "                      after each; 1..1000000). In between, new ground has no score\n"
         "                      yet; every save folds the pending scans in first\n"
         "  --refresh-idle-ms MS  fold pending scans in once MS milliseconds passed since the\n"
         "                      last scan (default 200, 0: off; at most 600000)\n"
         "  --threads N|auto    threads of a scan's insertion and traversability update\n"
         "                      (1..64, default auto: one while one keeps up with the scans\n"
         "                      with room to spare, leaving a core to the queries; two when\n"
         "                      one would be busy more than half the time between scans)\n"
         "  --prediction-memo on|off  keep predictions (columns between LiDAR rings) for the\n"
         "                      queries that follow, until a change near them (default on;\n"
         "                      up to about 10 MB for each of the two copies of the map)\n"
         "ROS 2 robots (standard messages, see docs/ros2.md):\n"
         "  --cloud-topic NAME  sensor_msgs/PointCloud2 input, ROS name without rt/ (e.g.\n"
         "                      velodyne_points); sensor pose from rt/tf and rt/tf_static\n"
         "  --map-frame NAME    frame of the map, of the grids and markers (default map)\n"
         "  --pose-topic NAME   geometry_msgs/PoseStamped input: the pose of --pose-frame in\n"
         "                      the map frame, used as a transform besides rt/tf\n"
         "  --pose-frame NAME   the frame whose pose --pose-topic gives (default base_link)\n"
         "  --tf-wait SECONDS   how long a cloud waits for its transform before it is refused\n"
         "                      and counted (default 0.5)\n"
         "  --floors NAME:HEIGHT[,...]  nav_msgs/OccupancyGrid of each floor on\n"
         "                      rt/octotrav/grid/NAME (transient-local), HEIGHT in metres\n"
         "  --grid-rate HZ      grids a second at most, only when the map changed (default 1,\n"
         "                      0: none)\n"
         "  --marker-rate HZ    visualization_msgs/MarkerArray on rt/octotrav/markers, a second\n"
         "                      at most, only when the map changed (default 1, 0: none)\n";
}

namespace {

/// A number in [lo, hi] or a message naming the option.
Status parseNumber(const std::string& opt, const std::string& v, double lo, double hi,
                   const char* what, double& out) {
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(out) || out < lo || out > hi) {
    return Status::invalid("octotrav-server: " + opt + " '" + v + "' is not " + what);
  }
  return Status::ok();
}

/// A whole number in [lo, hi] (digits only) or a message naming the option.
Status parseWhole(const std::string& opt, const std::string& v, unsigned long lo, unsigned long hi,
                  const char* what, unsigned& out) {
  const bool digits =
      !v.empty() && v.size() <= 10 && v.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long n = digits ? std::stoul(v) : 0;
  if (!digits || n < lo || n > hi) {
    return Status::invalid("octotrav-server: " + opt + " '" + v + "' is not " + what);
  }
  out = static_cast<unsigned>(n);
  return Status::ok();
}

}  // namespace

Result<ServerOptions> ServerOptions::parse(const std::vector<std::string>& args) {
  ServerOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    static const std::set<std::string> kWithValue = {
        "--robot",          "--map",           "--save-to",         "--autosave",
        "--domain",         "--cloud-topic",   "--map-frame",       "--pose-topic",
        "--pose-frame",     "--tf-wait",       "--floors",          "--grid-rate",
        "--marker-rate",    "--refresh-every", "--refresh-idle-ms", "--threads",
        "--prediction-memo"};
    if (kWithValue.count(a) == 0) {
      return Status::invalid("octotrav-server: unknown option '" + a + "'");
    }
    if (i + 1 >= args.size()) return Status::invalid("octotrav-server: " + a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--robot") {
      o.robot = v;
    } else if (a == "--map") {
      o.map = v;
    } else if (a == "--save-to") {
      o.save_to = v;
    } else if (a == "--autosave") {
      char* end = nullptr;
      o.autosave_s = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(o.autosave_s) || o.autosave_s < 0) {
        return Status::invalid("octotrav-server: --autosave '" + v +
                               "' is not a number of seconds >= 0");
      }
    } else if (a == "--refresh-every") {
      if (v == "0") {
        // The core could wait for an explicit refresh; a server has nobody to ask for one,
        // and its scores must not go stale without bound.
        return Status::invalid(
            "octotrav-server: --refresh-every 0 would never update the traversability scores "
            "from scans; give a number of scans >= 1");
      }
      if (Status s = parseWhole(a, v, 1, 1000000, "a whole number of scans in [1, 1000000]",
                                o.refresh_every);
          !s.isOk()) {
        return s;
      }
    } else if (a == "--threads") {
      if (v == "auto") {
        o.threads = 0;
      } else if (Status s = parseWhole(a, v, 1, 64, "auto or a whole number of threads in [1, 64]",
                                       o.threads);
                 !s.isOk()) {
        return s;
      }
    } else if (a == "--prediction-memo") {
      if (v != "on" && v != "off") {
        return Status::invalid("octotrav-server: --prediction-memo '" + v + "' is not on or off");
      }
      o.prediction_memo = v == "on";
    } else if (a == "--refresh-idle-ms") {
      if (Status s =
              parseWhole(a, v, 0, 600000, "a whole number of milliseconds in [0, 600000] (0: off)",
                         o.refresh_idle_ms);
          !s.isOk()) {
        return s;
      }
    } else if (a == "--cloud-topic" || a == "--pose-topic") {
      const std::string problem = ros2::rosTopicProblem(v);
      if (!problem.empty()) {
        return Status::invalid("octotrav-server: " + a + " '" + v + "' " + problem);
      }
      (a == "--cloud-topic" ? o.ros2.cloud_topic : o.ros2.pose_topic) = v;
    } else if (a == "--map-frame" || a == "--pose-frame") {
      const std::string problem = ros2::frameProblem(v);
      if (!problem.empty()) {
        return Status::invalid("octotrav-server: " + a + " '" + v + "' " + problem);
      }
      (a == "--map-frame" ? o.map_frame : o.ros2.pose_frame) = v;
    } else if (a == "--floors") {
      auto floors = ros2::parseFloors(v);
      if (!floors) return Status::invalid("octotrav-server: " + floors.status().message());
      o.ros2.floors = floors.value();
    } else if (a == "--tf-wait") {
      if (Status s = parseNumber(a, v, 0, 60, "a number of seconds in [0, 60]", o.ros2.tf_wait_s);
          !s.isOk()) {
        return s;
      }
    } else if (a == "--grid-rate" || a == "--marker-rate") {
      double& rate = a == "--grid-rate" ? o.ros2.grid_rate_hz : o.ros2.marker_rate_hz;
      if (Status s = parseNumber(a, v, 0, 100, "a rate in [0, 100] Hz", rate); !s.isOk()) return s;
    } else {
      // DDS domain ids are 0..232 (the RTPS port mapping's limit); digits only, as the other
      // whole-number options (strtol took a sign and leading spaces).
      unsigned d = 0;
      if (Status s = parseWhole(a, v, 0, 232, "a domain id 0..232", d); !s.isOk()) return s;
      o.domain = d;
    }
  }
  if (o.save_to.empty()) o.save_to = o.map;
  if (o.ros2.pose_frame == o.map_frame && !o.ros2.pose_topic.empty()) {
    return Status::invalid("octotrav-server: --pose-frame '" + o.ros2.pose_frame +
                           "' is the map frame itself");
  }
  return o;
}

}  // namespace octotrav::server
