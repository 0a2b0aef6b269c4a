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
  // After Wait() saw it exit: its peak resident memory (getrusage's ru_maxrss), in kB.
  std::size_t peakResident_kB() const { return peakResident_kB_; }
  // The port of "listening on 127.0.0.1:PORT" on standard error, 0 after the bound.
  std::uint16_t Port() const;
  // The ports of the first `count` such lines (a device set with servers on several ports), in
  // order; fewer after the bound.
  std::vector<std::uint16_t> Ports(std::size_t count) const;
  std::string Errors() const;

 private:
  std::filesystem::path errors_;
  std::chrono::milliseconds wait_;
  pid_t pid_ = -1;
  std::size_t peakResident_kB_ = 0;
};

}  // namespace emtrust::testing
