#include "ChildProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <thread>

extern char** environ;

namespace emtrust::testing {

ChildProcess::ChildProcess(const std::string& executable, const std::vector<std::string>& arguments,
                           std::filesystem::path errors, std::chrono::milliseconds wait)
    : errors_(std::move(errors)), wait_(wait) {
  std::vector<std::string> words = {executable};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, errors_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  if (posix_spawn(&pid_, executable.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
    pid_ = -1;
  }
  posix_spawn_file_actions_destroy(&actions);
}

void ChildProcess::Kill(int signal) {
  if (pid_ <= 0) return;
  ::kill(pid_, signal);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

bool ChildProcess::Signal(int signal) const { return pid_ > 0 && ::kill(pid_, signal) == 0; }

int ChildProcess::Wait() {
  const auto deadline = std::chrono::steady_clock::now() + wait_;
  while (pid_ > 0 && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    struct rusage usage {};
    if (::wait4(pid_, &status, WNOHANG, &usage) == pid_) {
      pid_ = -1;
      peakResident_kB_ = static_cast<std::size_t>(usage.ru_maxrss);
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

std::uint16_t ChildProcess::Port() const {
  const std::regex listening(R"(listening on 127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + wait_;
  while (std::chrono::steady_clock::now() < deadline) {
    std::smatch match;
    const std::string text = Errors();
    if (std::regex_search(text, match, listening)) return std::uint16_t(std::stoi(match[1]));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}

std::vector<std::uint16_t> ChildProcess::Ports(std::size_t count) const {
  const std::regex listening(R"(listening on 127\.0\.0\.1:(\d+))");
  const auto deadline = std::chrono::steady_clock::now() + wait_;
  std::vector<std::uint16_t> ports;
  while (std::chrono::steady_clock::now() < deadline) {
    ports.clear();
    const std::string text = Errors();
    for (auto it = std::sregex_iterator(text.begin(), text.end(), listening);
         it != std::sregex_iterator() && ports.size() < count; ++it) {
      ports.push_back(std::uint16_t(std::stoi((*it)[1])));
    }
    if (ports.size() == count) return ports;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ports;
}

std::string ChildProcess::Errors() const {
  std::ifstream in(errors_);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace emtrust::testing
