// A planner's view of OctoTrav: it loads no map itself, it asks the running octotrav-server
// what a candidate path costs and prints the answer.
//
//   octotrav_example_planner [--domain N] [--timeout SECONDS] [X,Y,Z X,Y,Z ...]
//
// With no points, the path is a 2 m straight line along x from the origin.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "octotrav_client/Client.h"

int main(int argc, char** argv) {
  using namespace octotrav::client;
  ClientOptions options;
  std::vector<Point> path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc) {
      options.domain = static_cast<uint32_t>(std::strtoul(argv[++i], nullptr, 10));
      continue;
    }
    if (a == "--timeout" && i + 1 < argc) {
      options.timeout_s = std::strtod(argv[++i], nullptr);  // also the wait for the server
      continue;
    }
    Point p;
    if (std::sscanf(a.c_str(), "%lf,%lf,%lf", &p.x, &p.y, &p.z) != 3) {
      std::fprintf(stderr, "example_planner: '%s' is not a point X,Y,Z\n", a.c_str());
      return 2;
    }
    path.push_back(p);
  }
  if (path.empty()) path = {{0, 0, 0}, {2, 0, 0}};
  try {
    Client client(options);
    const PathCost c = client.pathCost(path);
    std::printf("length %.3f m, %u samples, cost %.4f, max_t %.4f, %s", c.length, c.samples, c.cost,
                c.max_t, c.blocked ? "blocked" : "free");
    if (c.blocked) {
      std::printf(" at (%.3f, %.3f, %.3f)", c.first_blocked.x, c.first_blocked.y,
                  c.first_blocked.z);
    }
    std::printf(", touched share %.2f, map revision %llu\n", c.touched_share,
                static_cast<unsigned long long>(c.revision));
  } catch (const ServiceError& e) {
    std::fprintf(stderr, "example_planner: server: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_planner: %s\n", e.what());
    return 1;
  }
  return 0;
}
