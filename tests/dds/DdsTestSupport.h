#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "octotrav_client/Client.h"
#include "support/ServerProcess.h"
#include "support/TestDomains.h"
#include "support/TestScenes.h"

namespace octotrav::test {

// Generous: a sanitizer build folds a scan in many times slower than a release build, and a
// condition met early ends every wait at once.
constexpr double kCallTimeoutS = 60.0;

/// A started server and a client that has matched it.
struct LiveServer {
  TempDir dir;
  std::unique_ptr<ServerProcess> server;
  std::unique_ptr<client::Client> client;
  uint32_t domain;

  explicit LiveServer(uint32_t d, std::vector<std::string> args = {}) : domain(d) {
    server = std::make_unique<ServerProcess>(domain, args, dir.file("server.log"));
    client = newClient();
  }

  std::unique_ptr<client::Client> newClient() const {
    ServerProcess::useLoopbackConfig();
    client::ClientOptions o;
    o.domain = domain;
    o.timeout_s = kCallTimeoutS;
    auto c = std::make_unique<client::Client>(o);
    EXPECT_TRUE(c->waitForServer(kCallTimeoutS)) << "server in domain " << domain << " not found";
    return c;
  }

  /// Polls the stats service (each poll a request answered by the server) until the map has
  /// reached revision `rev`. @return the stats of that revision
  client::Stats waitForRevision(uint64_t rev, double timeout_s = kCallTimeoutS) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    client::Stats s = client->stats();
    while (s.revision < rev && std::chrono::steady_clock::now() < deadline) s = client->stats();
    EXPECT_GE(s.revision, rev);
    return s;
  }

  /// Publishes a flat floor scan and waits until it is in the map.
  void insertFloor(double stamp_s = 1.0) {
    const uint64_t before = client->stats().revision;
    client->publishScan(flatFloorScan(), sensorAboveOrigin(), stamp_s);
    waitForRevision(before + 1);
  }
};

}  // namespace octotrav::test
