#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace emtrust::cli {

// What one job of a long command reports as it goes: its warnings (kept and said in the order of
// the jobs, not as they come), the work it finds it has to do and the work done, in units of the
// caller's choosing.
struct JobReport {
  std::function<void(const std::string&)> warn;
  std::function<void(double units)> expect;
  std::function<void(double units)> advance;
};

// A progress bar on standard error for work done by several jobs at once, with the time left
// estimated from the pace so far: a job's work is counted once it is announced (Expect), and the
// jobs not started yet are taken to be as large as the mean of those that have. On a terminal
// one line is redrawn at most four times a second ("emtrust evaluate [######    ] 62 %, 2 of 4
// done, 1:05 left"); otherwise, for logs, a line at each tenth of the way and one once every job is
// done. Thread-safe.
class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t jobs, std::FILE* out = stderr);
  ~ProgressBar();  // ends the bar's line

  void Expect(std::size_t job, double units);
  void Advance(std::size_t job, double units);
  void Finish(std::size_t job);  // whatever the job announced, it is done
  // Prints `line` (and a line break) above the bar, which is redrawn below it.
  void Say(const std::string& line);

  // The share done, 0..1, and the seconds left by the pace so far (negative while unknown).
  double Fraction() const;
  double SecondsLeft() const;

 private:
  struct Job {
    double expected = 0.0;
    double done = 0.0;
    bool started = false;
    bool finished = false;
  };
  double FractionLocked() const;
  double SecondsLeftLocked() const;
  void DrawLocked(bool force);
  void EraseLocked();

  std::string label_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDrawn_;
  mutable std::mutex mutex_;
  std::vector<Job> jobs_;
  int lastTenth_ = 0;
  bool saidAllDone_ = false;  // without a terminal: the line of every job done is out
  bool drawn_ = false;
};

// "1:05", "12:00", "1:02:03".
std::string FormatDuration(double seconds);

}  // namespace emtrust::cli
