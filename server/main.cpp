// octotrav-server: the map service over DDS (docs/dds.md).
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

#include "command_line/DomainOrder.h"
#include "command_line/ExitStatus.h"
#include "command_line/ProjectVersion.h"
#include "octree_trav/robot/RobotConfig.h"
#include "server/Logger.h"
#include "server/RefusalLog.h"
#include "server/ServerOptions.h"
#include "server/dds/DdsServer.h"
#include "server/service/MapService.h"

namespace {

/// Waits for SIGINT/SIGTERM (blocked in every thread, taken here), saving every autosave_s.
void waitForShutdown(octotrav::server::MapService& service, double autosave_s,
                     octotrav::server::Logger& log) {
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
    if (sig == SIGINT || sig == SIGTERM) {
      log.info(std::string("stopping on ") + (sig == SIGINT ? "SIGINT" : "SIGTERM"));
      return;
    }
    if (sig < 0 && autosave_s > 0) {
      auto r = service.save("");
      if (!r) {
        log.error("autosave: " + r.status().message());
      } else {
        log.info("autosaved " + r.value() + " (revision " + std::to_string(service.revision()) +
                 ")");
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace octotrav;
  auto opts = server::ServerOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
  if (!opts) {
    std::fprintf(stderr, "%s\n(see octotrav-server --help)\n", opts.status().message().c_str());
    return command_line::kExitBadUsage;
  }
  if (opts->help || opts->version) {
    std::fputs(opts->help ? server::ServerOptions::usage().c_str() : command_line::projectVersion(),
               stdout);
    if (opts->version) std::fputc('\n', stdout);
    return 0;
  }
  server::Logger log(opts->log_level);
  auto domain = command_line::chooseDomain(opts->domain, std::getenv("ROS_DOMAIN_ID"));
  if (!domain) {
    log.error(domain.status().message());
    return command_line::kExitBadUsage;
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
    log.error(params.status().message());
    return command_line::kExitBadUsage;
  }
  try {
    server::MapServiceConfig config;
    config.save_to = opts->save_to;
    config.refresh_every = opts->refresh_every;
    config.refresh_idle_ms = opts->refresh_idle_ms;
    config.threads = opts->threads;
    config.prediction_memo = opts->prediction_memo;
    log.debug("robot " + robot_path + "; settings:\n" + config.print());
    // Before the service: its threads may refuse inputs until it is gone.
    server::RefusalLog refusals(log);
    server::MapService service(params.value(), config);
    if (log.enabled(server::LogLevel::kWarn)) {
      service.setRefusalListener(
          [&refusals](const std::string& reason, const std::string& message) {
            refusals.refused(reason, message);
          });
    }
    if (!opts->map.empty()) {
      auto loaded = service.load(opts->map);
      if (!loaded) {
        log.error("--map: " + loaded.status().message());
        return command_line::kExitBadUsage;
      }
      log.info("loaded " + opts->map);
    }
    dds::DdsServer::Options dds_options;
    dds_options.domain = domain->id;
    dds_options.map_frame = opts->map_frame;
    dds_options.ros2 = opts->ros2;
    dds::DdsServer dds_server(service, dds_options);
    dds_server.start();
    const std::string domain_text = domain->id
                                        ? std::to_string(*domain->id) + " (" + domain->source + ")"
                                        : std::string("of the Cyclone DDS configuration (or 0)");
    log.info("ready (revision " + std::to_string(service.revision()) + ", domain " + domain_text +
             ")");
    waitForShutdown(service, opts->autosave_s, log);
    dds_server.stop();
    service.setRefusalListener({});
    refusals.flush();
    if (!config.save_to.empty()) {
      auto saved = service.save("");
      if (!saved) {
        log.error("save on exit: " + saved.status().message());
        return 1;
      }
      log.info("saved " + saved.value() + " (revision " + std::to_string(service.revision()) + ")");
    }
  } catch (const std::exception& e) {
    log.error(e.what());
    return 1;
  }
  return 0;
}
