#include "support/ServerProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace octotrav::test {

std::string ServerProcess::serverPath() { return OCTOTRAV_SERVER_PATH; }

std::string ServerProcess::loopbackConfigUri() {
  return std::string("file://") + OCTOTRAV_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
}

void ServerProcess::useLoopbackConfig() {
  setenv("CYCLONEDDS_URI", loopbackConfigUri().c_str(), 0);
}

ServerProcess::ServerProcess(uint32_t domain, const std::vector<std::string>& extra_args,
                             const std::string& log_path) {
  std::vector<std::string> args = {"--domain", std::to_string(domain)};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  start(args, {}, log_path);
}

ServerProcess::ServerProcess(const Launch& launch, const std::string& log_path) {
  start(launch.args, launch.env, log_path);
}

void ServerProcess::start(std::vector<std::string> args, const std::vector<std::string>& env,
                          const std::string& log_path) {
  useLoopbackConfig();
  args.insert(args.begin(), serverPath());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_entries = env;  // putenv keeps the pointers: they must live on
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("ServerProcess: fork failed");
  if (pid_ == 0) {
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    for (std::string& e : env_entries) putenv(e.data());
    execv(argv[0], argv.data());
    _exit(127);
  }
}

ServerProcess::~ServerProcess() {
  if (!reaped_ && pid_ > 0) stop(SIGKILL, 5.0);
}

bool ServerProcess::running() {
  if (reaped_) return false;
  const pid_t r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

int ServerProcess::wait(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status_, 0);
      reaped_ = true;
      return -1000;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  if (WIFSIGNALED(status_)) return -WTERMSIG(status_);
  return -999;
}

int ServerProcess::stop(int sig, double timeout_s) {
  if (!reaped_) kill(pid_, sig);
  return wait(timeout_s);
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "octotrav-dds-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("TempDir: mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace octotrav::test
