#include "CommandRun.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace emtrust::testing {

std::filesystem::path TempPath(const std::string& prefix, const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) /
         (prefix + "_" + std::to_string(getpid()) + "_" + name);
}

std::string RunEmtrust(const std::string& arguments, int* exitCode) {
  FILE* pipe = popen((std::string(EMTRUST_EXECUTABLE) + " " + arguments + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

double JsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 3));
}

}  // namespace emtrust::testing
