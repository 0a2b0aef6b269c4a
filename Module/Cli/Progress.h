#pragma once

#include <cstddef>
#include <string>

namespace emtrust::cli {

// Progress of long work on standard error: a line at every tenth of the way, and only for
// inputs long enough to be worth it, so that scripted runs on small files stay quiet.
class Progress {
 public:
  Progress(std::string label, std::size_t total, std::size_t minimumToReport = 2000);
  void Update(std::size_t done);

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  int lastTenth_ = 0;
};

}  // namespace emtrust::cli
