#include "server/ServerOptions.h"

#include <cmath>
#include <cstdlib>

namespace octotrav::server {

const char* ServerOptions::usage() {
  return "usage: octotrav-server [--robot CONFIG] [--map MAP.ot] [--save-to MAP.ot]\n"
         "                       [--autosave SECONDS] [--domain N]\n"
         "  --robot CONFIG      robot YAML (default: the shipped tracked_rescue.yaml)\n"
         "  --map MAP.ot        TravOcTree map loaded at start\n"
         "  --save-to MAP.ot    where save requests, autosave and shutdown write (default: --map)\n"
         "  --autosave SECONDS  save every SECONDS (0: only on SIGINT/SIGTERM)\n"
         "  --domain N          DDS domain id, wins over the Cyclone DDS configuration\n";
}

Result<ServerOptions> ServerOptions::parse(const std::vector<std::string>& args) {
  ServerOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    if (a != "--robot" && a != "--map" && a != "--save-to" && a != "--autosave" &&
        a != "--domain") {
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
    } else {
      char* end = nullptr;
      const long d = std::strtol(v.c_str(), &end, 10);
      // DDS domain ids are 0..232 (the RTPS port mapping's limit).
      if (v.empty() || *end != '\0' || d < 0 || d > 232) {
        return Status::invalid("octotrav-server: --domain '" + v + "' is not a domain id 0..232");
      }
      o.domain = static_cast<uint32_t>(d);
    }
  }
  if (o.save_to.empty()) o.save_to = o.map;
  return o;
}

}  // namespace octotrav::server
