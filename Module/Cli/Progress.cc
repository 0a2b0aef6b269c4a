#include "Progress.h"

#include <cstdio>

namespace emtrust::cli {

Progress::Progress(std::string label, std::size_t total, std::size_t minimumToReport)
    : label_(std::move(label)), total_(total), enabled_(total >= minimumToReport) {}

void Progress::Update(std::size_t done) {
  if (!enabled_ || total_ == 0) return;
  const int tenth = static_cast<int>(10 * done / total_);
  if (tenth <= lastTenth_) return;
  lastTenth_ = tenth;
  std::fprintf(stderr, "%s: %d%% (%zu of %zu)\n", label_.c_str(), 10 * tenth, done, total_);
}

}  // namespace emtrust::cli
