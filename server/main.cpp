// octotrav-server: the map service over DDS (DESIGN.md sections 4 and 5).
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

#include "octree_trav/robot/RobotConfig.h"
#include "server/ServerOptions.h"
#include "server/dds/DdsServer.h"
#include "server/service/MapService.h"

namespace {

/// Waits for SIGINT/SIGTERM (blocked in every thread, taken here), saving every autosave_s.
void waitForShutdown(octotrav::server::MapService& service, double autosave_s) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  const double period = autosave_s > 0 ? autosave_s : 3600.0;
  for (;;) {
    timespec ts;
    ts.tv_sec = static_cast<time_t>(period);
    ts.tv_nsec = static_cast<long>((period - std::floor(period)) * 1e9);
    const int sig = sigtimedwait(&set, nullptr, &ts);
    if (sig == SIGINT || sig == SIGTERM) return;
    if (sig < 0 && autosave_s > 0) {
      auto r = service.save("");
      if (!r) std::fprintf(stderr, "octotrav-server: autosave: %s\n", r.status().message().c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace octotrav;
  auto opts = server::ServerOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
  if (!opts) {
    std::fprintf(stderr, "%s\n%s", opts.status().message().c_str(), server::ServerOptions::usage());
    return 2;
  }
  if (opts->help) {
    std::fputs(server::ServerOptions::usage(), stdout);
    return 0;
  }
  // Signals are taken synchronously by the main thread; block them before any thread starts.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  const std::string robot_path =
      opts->robot.empty() ? robot::defaultRobotConfigPath() : opts->robot;
  auto params = robot::loadRobotConfig(robot_path);
  if (!params) {
    std::fprintf(stderr, "octotrav-server: %s\n", params.status().message().c_str());
    return 2;
  }
  try {
    server::MapServiceConfig config;
    config.save_to = opts->save_to;
    config.refresh_every = opts->refresh_every;
    config.refresh_idle_ms = opts->refresh_idle_ms;
    config.threads = opts->threads;
    config.prediction_memo = opts->prediction_memo;
    server::MapService service(params.value(), config);
    if (!opts->map.empty()) {
      auto loaded = service.load(opts->map);
      if (!loaded) {
        std::fprintf(stderr, "octotrav-server: --map: %s\n", loaded.status().message().c_str());
        return 2;
      }
    }
    dds::DdsServer::Options dds_options;
    dds_options.domain = opts->domain;
    dds_options.map_frame = opts->map_frame;
    dds_options.ros2 = opts->ros2;
    dds::DdsServer dds_server(service, dds_options);
    dds_server.start();
    std::fprintf(stderr, "octotrav-server: ready (revision %llu)\n",
                 static_cast<unsigned long long>(service.revision()));
    waitForShutdown(service, opts->autosave_s);
    dds_server.stop();
    if (!config.save_to.empty()) {
      auto saved = service.save("");
      if (!saved) {
        std::fprintf(stderr, "octotrav-server: save on exit: %s\n",
                     saved.status().message().c_str());
        return 1;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "octotrav-server: %s\n", e.what());
    return 1;
  }
  return 0;
}
