#include "server/ServerOptions.h"

#include <cmath>
#include <cstdlib>
#include <map>

#include "command_line/CommandLineParse.h"
#include "command_line/DomainOrder.h"
#include "server/ros2/RosNames.h"

namespace octotrav::server {

namespace {

constexpr const char* kRos2Group = "ROS 2 robots (standard messages, docs/ros2.md)";

/// One option of the server: its name, what its value is called in the help, the help.
struct OptionDecl {
  const char* name;
  const char* value_name;
  const char* help;
  bool ros2;  ///< listed under kRos2Group
};

// The one list of options: the parse and the help both come from it.
constexpr OptionDecl kOptions[] = {
    {"--robot", "CONFIG", "robot YAML (default: the shipped tracked_rescue.yaml)", false},
    {"--map", "MAP.ot", "TravOcTree map loaded at start", false},
    {"--save-to", "MAP.ot", "where save requests, autosave and shutdown write (default: --map)",
     false},
    {"--autosave", "SECONDS", "save every SECONDS (default 0: only on SIGINT/SIGTERM)", false},
    {"--domain", "N",
     "DDS domain id 0..232; without it ROS_DOMAIN_ID, then the Cyclone DDS configuration, then 0",
     false},
    {"--refresh-every", "N",
     "update the traversability scores once every N scans (default 1: after each; 1..1000000); "
     "in between new ground has no score yet, and every save folds the pending scans in first",
     false},
    {"--refresh-idle-ms", "MS",
     "fold pending scans in once MS milliseconds passed since the last scan (default 200, "
     "0: off; at most 600000)",
     false},
    {"--threads", "N|auto",
     "threads of a scan's insertion and traversability update (1..64, default auto: one while "
     "one keeps up with the scans with room to spare, leaving a core to the queries; two when "
     "one would be busy more than half the time between scans)",
     false},
    {"--prediction-memo", "on|off",
     "keep predictions (columns between LiDAR rings) for the queries that follow, until a change "
     "near them (default on; up to about 10 MB for each of the two copies of the map)",
     false},
    {"--log-level", "LEVEL",
     "error, warn (also refused inputs, at most a line per reason every 10 s), info (default: "
     "also start, loads, saves, shutdown) or debug (also the settings)",
     false},
    {"--cloud-topic", "NAME",
     "sensor_msgs/PointCloud2 input, ROS name without rt/ (e.g. velodyne_points); sensor pose "
     "from rt/tf and rt/tf_static",
     true},
    {"--map-frame", "NAME", "frame of the map, of the grids and markers (default map)", true},
    {"--pose-topic", "NAME",
     "geometry_msgs/PoseStamped input: the pose of --pose-frame in the map frame, used as a "
     "transform besides rt/tf",
     true},
    {"--pose-frame", "NAME", "the frame whose pose --pose-topic gives (default base_link)", true},
    {"--tf-wait", "SECONDS",
     "how long a cloud waits for its transform before it is refused and counted (default 0.5)",
     true},
    {"--floors", "NAME:HEIGHT[,...]",
     "nav_msgs/OccupancyGrid of each floor on rt/octotrav/grid/NAME (transient-local), HEIGHT in "
     "metres",
     true},
    {"--grid-rate", "HZ", "grids a second at most, only when the map changed (default 1, 0: none)",
     true},
    {"--marker-rate", "HZ",
     "visualization_msgs/MarkerArray on rt/octotrav/markers, a second at most, only when the map "
     "changed (default 1, 0: none)",
     true},
};

/// The values as written on the command line, checked after the parse so that every message
/// names the option and the value as the user gave them.
struct GivenValues {
  std::map<std::string, std::string> text;
  std::map<std::string, const CLI::Option*> options;
  const std::string* operator[](const std::string& name) const {
    return options.at(name)->count() > 0 ? &text.at(name) : nullptr;
  }
};

/// The parser of the server's command line, filling `given`.
struct ServerApp {
  CLI::App app{
      "The OctoTrav map service over DDS: loads --map at start, takes scans, poses and "
      "tactile frames, answers queries, and saves to --save-to every --autosave seconds "
      "and on SIGINT/SIGTERM (atomically), then exits 0 (1 when that save fails; 2 on "
      "bad usage or a --map that is not a map).",
      "octotrav-server"};
  GivenValues given;

  ServerApp() {
    command_line::prepareApp(app);
    for (const OptionDecl& d : kOptions) {
      CLI::Option* opt =
          app.add_option(d.name, given.text[d.name], d.help)->type_name(d.value_name);
      if (d.ros2) opt->group(kRos2Group);
      given.options[d.name] = opt;
    }
  }
};

Status refusedValue(const std::string& opt, const std::string& v, const std::string& what) {
  return Status::invalid("octotrav-server: " + opt + " '" + v + "' is not " + what);
}

/// A number in [lo, hi] or a message naming the option.
Status parseNumber(const std::string& opt, const std::string& v, double lo, double hi,
                   const char* what, double& out) {
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(out) || out < lo || out > hi) {
    return refusedValue(opt, v, what);
  }
  return Status::ok();
}

/// A whole number in [lo, hi] (digits only) or a message naming the option.
Status parseWhole(const std::string& opt, const std::string& v, unsigned long lo, unsigned long hi,
                  const char* what, unsigned& out) {
  const bool digits =
      !v.empty() && v.size() <= 10 && v.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long n = digits ? std::stoul(v) : 0;
  if (!digits || n < lo || n > hi) return refusedValue(opt, v, what);
  out = static_cast<unsigned>(n);
  return Status::ok();
}

/// Checks and converts the values given; the first bad one is refused.
Status convert(const GivenValues& given, ServerOptions& o) {
  if (const std::string* v = given["--robot"]) o.robot = *v;
  if (const std::string* v = given["--map"]) o.map = *v;
  if (const std::string* v = given["--save-to"]) o.save_to = *v;
  if (const std::string* v = given["--autosave"]) {
    if (Status s =
            parseNumber("--autosave", *v, 0, HUGE_VAL, "a number of seconds >= 0", o.autosave_s);
        !s.isOk()) {
      return s;
    }
  }
  if (const std::string* v = given["--domain"]) {
    o.domain = command_line::parseDomainId(*v);
    if (!o.domain) return refusedValue("--domain", *v, "a domain id 0..232");
  }
  if (const std::string* v = given["--refresh-every"]) {
    if (*v == "0") {
      // The core could wait for an explicit refresh; a server has nobody to ask for one,
      // and its scores must not go stale without bound.
      return Status::invalid(
          "octotrav-server: --refresh-every 0 would never update the traversability scores "
          "from scans; give a number of scans >= 1");
    }
    if (Status s = parseWhole("--refresh-every", *v, 1, 1000000,
                              "a whole number of scans in [1, 1000000]", o.refresh_every);
        !s.isOk()) {
      return s;
    }
  }
  if (const std::string* v = given["--refresh-idle-ms"]) {
    if (Status s =
            parseWhole("--refresh-idle-ms", *v, 0, 600000,
                       "a whole number of milliseconds in [0, 600000] (0: off)", o.refresh_idle_ms);
        !s.isOk()) {
      return s;
    }
  }
  if (const std::string* v = given["--threads"]) {
    if (*v == "auto") {
      o.threads = 0;
    } else if (Status s = parseWhole("--threads", *v, 1, 64,
                                     "auto or a whole number of threads in [1, 64]", o.threads);
               !s.isOk()) {
      return s;
    }
  }
  if (const std::string* v = given["--prediction-memo"]) {
    if (*v != "on" && *v != "off") return refusedValue("--prediction-memo", *v, "on or off");
    o.prediction_memo = *v == "on";
  }
  if (const std::string* v = given["--log-level"]) {
    const std::optional<LogLevel> level = parseLogLevel(*v);
    if (!level) return refusedValue("--log-level", *v, "error, warn, info or debug");
    o.log_level = *level;
  }
  // ROS names: topics and frames, each checked by its rule.
  struct RosName {
    const char* option;
    std::string (*problem)(const std::string&);
    std::string* target;
  };
  for (const RosName& n : {RosName{"--cloud-topic", ros2::rosTopicProblem, &o.ros2.cloud_topic},
                           RosName{"--pose-topic", ros2::rosTopicProblem, &o.ros2.pose_topic},
                           RosName{"--map-frame", ros2::frameProblem, &o.map_frame},
                           RosName{"--pose-frame", ros2::frameProblem, &o.ros2.pose_frame}}) {
    const std::string* v = given[n.option];
    if (v == nullptr) continue;
    const std::string problem = n.problem(*v);
    if (!problem.empty()) {
      return Status::invalid("octotrav-server: " + std::string(n.option) + " '" + *v + "' " +
                             problem);
    }
    *n.target = *v;
  }
  if (const std::string* v = given["--floors"]) {
    auto floors = ros2::parseFloors(*v);
    if (!floors) return Status::invalid("octotrav-server: " + floors.status().message());
    o.ros2.floors = floors.value();
  }
  if (const std::string* v = given["--tf-wait"]) {
    if (Status s =
            parseNumber("--tf-wait", *v, 0, 60, "a number of seconds in [0, 60]", o.ros2.tf_wait_s);
        !s.isOk()) {
      return s;
    }
  }
  for (const char* opt : {"--grid-rate", "--marker-rate"}) {
    const std::string* v = given[opt];
    if (v == nullptr) continue;
    double& rate = std::string(opt) == "--grid-rate" ? o.ros2.grid_rate_hz : o.ros2.marker_rate_hz;
    if (Status s = parseNumber(opt, *v, 0, 100, "a rate in [0, 100] Hz", rate); !s.isOk()) return s;
  }
  return Status::ok();
}

}  // namespace

std::string ServerOptions::usage() { return ServerApp().app.help(); }

Result<ServerOptions> ServerOptions::parse(const std::vector<std::string>& args) {
  ServerApp parser;
  const command_line::ParseOutcome parsed = command_line::parseArgs(parser.app, args);
  ServerOptions o;
  if (parsed.kind == command_line::ParseOutcome::kBadUsage) {
    return Status::invalid("octotrav-server: " + parsed.text);
  }
  o.help = parsed.kind == command_line::ParseOutcome::kHelp;
  o.version = parsed.kind == command_line::ParseOutcome::kVersion;
  if (o.help || o.version) return o;
  if (Status s = convert(parser.given, o); !s.isOk()) return s;
  if (o.save_to.empty()) o.save_to = o.map;
  if (o.ros2.pose_frame == o.map_frame && !o.ros2.pose_topic.empty()) {
    return Status::invalid("octotrav-server: --pose-frame '" + o.ros2.pose_frame +
                           "' is the map frame itself");
  }
  return o;
}

}  // namespace octotrav::server
