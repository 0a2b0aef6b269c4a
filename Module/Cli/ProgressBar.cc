#include "ProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace emtrust::cli {
namespace {

constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(250);

}  // namespace

std::string FormatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  }
  return text;
}

ProgressBar::ProgressBar(std::string label, std::size_t jobs, std::FILE* out)
    : label_(std::move(label)),
      out_(out),
      terminal_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      jobs_(jobs) {}

ProgressBar::~ProgressBar() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) std::fputc('\n', out_);
}

void ProgressBar::Expect(std::size_t job, double units) {
  std::lock_guard<std::mutex> lock(mutex_);
  jobs_.at(job).started = true;
  jobs_[job].expected += units;
  DrawLocked(false);
}

void ProgressBar::Advance(std::size_t job, double units) {
  std::lock_guard<std::mutex> lock(mutex_);
  Job& j = jobs_.at(job);
  j.started = true;
  j.done += units;
  DrawLocked(false);
}

void ProgressBar::Finish(std::size_t job) {
  std::lock_guard<std::mutex> lock(mutex_);
  Job& j = jobs_.at(job);
  j.started = j.finished = true;
  j.expected = std::max(j.expected, j.done);
  j.done = j.expected;
  DrawLocked(false);
}

void ProgressBar::Say(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  EraseLocked();
  std::fprintf(out_, "%s\n", line.c_str());
  DrawLocked(true);
}

double ProgressBar::FractionLocked() const {
  double known = 0.0, done = 0.0;
  std::size_t started = 0;
  for (const Job& j : jobs_) {
    if (!j.started) continue;
    ++started;
    known += std::max(j.expected, j.done);
    done += j.done;
  }
  if (started == 0 || known <= 0.0) return 0.0;
  const double total = known + double(jobs_.size() - started) * known / double(started);
  return std::clamp(done / total, 0.0, 1.0);
}

double ProgressBar::SecondsLeftLocked() const {
  const double fraction = FractionLocked();
  if (fraction <= 0.0) return -1.0;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  return elapsed.count() * (1.0 - fraction) / fraction;
}

double ProgressBar::Fraction() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return FractionLocked();
}

double ProgressBar::SecondsLeft() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return SecondsLeftLocked();
}

void ProgressBar::EraseLocked() {
  if (!terminal_ || !drawn_) return;
  std::fprintf(out_, "\r%*s\r", int(label_.size()) + kBarWidth + 48, "");
  drawn_ = false;
}

void ProgressBar::DrawLocked(bool force) {
  const double fraction = FractionLocked();
  const long finished =
      std::count_if(jobs_.begin(), jobs_.end(), [](const Job& j) { return j.finished; });
  const double left_s = SecondsLeftLocked();
  const std::string left = left_s < 0.0 ? "time left unknown" : FormatDuration(left_s) + " left";
  const int percent = int(std::floor(100.0 * fraction));
  if (!terminal_) {
    // A line at each tenth, and one when the last job is done (its work may reach 100 % first).
    const int tenth = percent / 10;
    const bool allDone = std::size_t(finished) == jobs_.size();
    if ((tenth <= lastTenth_ || tenth == 0) && !(allDone && !saidAllDone_)) return;
    lastTenth_ = tenth;
    saidAllDone_ = allDone;
    std::fprintf(out_, "%s: %d %% (%ld of %zu done), %s\n", label_.c_str(), 10 * tenth, finished,
                 jobs_.size(), left.c_str());
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - lastDrawn_ < kRedrawInterval) return;
  lastDrawn_ = now;
  const int filled = int(std::lround(fraction * kBarWidth));
  std::fprintf(out_, "\r%s [%s%s] %3d %%, %ld of %zu done, %s ", label_.c_str(),
               std::string(std::size_t(filled), '#').c_str(),
               std::string(std::size_t(kBarWidth - filled), ' ').c_str(), percent, finished,
               jobs_.size(), left.c_str());
  std::fflush(out_);
  drawn_ = true;
}

}  // namespace emtrust::cli
