// A client that sends requests (one with a large reply) and exits without waiting for the
// answers and without deleting its DDS entities, as a crashing planner would.
#include <unistd.h>

#include <cstdlib>
#include <exception>

#include "octotrav_client/Client.h"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  try {
    octotrav::client::ClientOptions o;
    o.domain = static_cast<uint32_t>(std::atoi(argv[1]));
    o.timeout_s = 0.001;  // give up at once: the reply arrives after this process is gone
    auto* c = new octotrav::client::Client(o);  // never deleted: no clean goodbye
    if (!c->waitForServer(10.0)) return 3;
    try {
      c->grid2d(0.0, std::array<double, 4>{-30, -30, 30, 30});
    } catch (const octotrav::client::TimeoutError&) {
    }
    try {
      c->queryPoints({{0, 0, 0}});
    } catch (const octotrav::client::TimeoutError&) {
    }
  } catch (const std::exception&) {
    return 4;
  }
  _exit(0);
}
