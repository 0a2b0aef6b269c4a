#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emtrust::testing {

// One child process of the `emtrust` binary under test (EMTRUST_EXECUTABLE, unless another is
// named), its standard error
// in a file, for tests of the long-running verbs (devices, run). Killed when destroyed. Every wait
// is bounded by `wait`; none is a timing assertion.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& arguments, std::filesystem::path errors,
               std::chrono::milliseconds wait = std::chrono::milliseconds(20000))
      : ChildProcess(EMTRUST_EXECUTABLE, arguments, std::move(errors), wait) {}
  // Another program than `emtrust` (EMTrustHost, `env` in front of one).
  ChildProcess(const std::string& executable, const std::vector<std::string>& arguments,
               std::filesystem::path errors,
               std::chrono::milliseconds wait = std::chrono::milliseconds(20000));
  ~ChildProcess() { Kill(9); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  // The process id while it runs (for /proc/PID/status), −1 once reaped or when not started.
  pid_t pid() const { return pid_; }
  // Sends `signal` (SIGTERM, SIGINT; 9 = SIGKILL) and reaps the process.
  void Kill(int signal);
  // Sends `signal` without waiting; false when the process is gone.
  bool Signal(int signal) const;
  // Exit status, −1 when it does not exit within the bound or dies of a signal.
  int Wait();
  // The port of "listening on 127.0.0.1:PORT" on standard error, 0 after the bound.
  std::uint16_t Port() const;
  std::string Errors() const;

 private:
  std::filesystem::path errors_;
  std::chrono::milliseconds wait_;
  pid_t pid_ = -1;
};

}  // namespace emtrust::testing
