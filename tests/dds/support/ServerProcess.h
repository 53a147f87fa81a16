#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace octotrav::test {

/// The real octotrav-server program, started in its own DDS domain with the loopback
/// configuration, and ended by the test (SIGTERM, SIGINT or SIGKILL).
class ServerProcess {
 public:
  /// Starts the server: --domain domain plus extra arguments. Output goes to log_path.
  ServerProcess(uint32_t domain, const std::vector<std::string>& extra_args,
                const std::string& log_path);
  /// The arguments and environment of a server started without the test's --domain.
  struct Launch {
    std::vector<std::string> args;  ///< exactly these (no --domain added)
    std::vector<std::string> env;   ///< "NAME=VALUE" each, on top of this process' environment
  };
  /// Starts the server as `launch` says: to test how the domain is chosen.
  ServerProcess(const Launch& launch, const std::string& log_path);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  /// Sends sig and waits up to timeout_s for the exit. @return the exit code, -signal when
  /// killed, or -1000 when it did not end in time (then it is killed).
  int stop(int sig, double timeout_s = 10.0);
  /// Waits for the process to end by itself. @return as stop()
  int wait(double timeout_s);

  static std::string serverPath();
  static std::string loopbackConfigUri();
  /// Sets CYCLONEDDS_URI for this process when the test environment did not.
  static void useLoopbackConfig();

 private:
  void start(std::vector<std::string> args, const std::vector<std::string>& env,
             const std::string& log_path);

  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
};

/// A fresh temporary folder, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace octotrav::test
