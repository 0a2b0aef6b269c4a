#pragma once

#include <cstddef>
#include <vector>

#include "Core/Calibration/HandEyeStation.h"

namespace emtrust {

// When a held transducer counts as still. Each tracker's pose jitters by its stated noise from
// sample to sample, so a pose may stray from the window's mean by `motion_*` plus three standard
// deviations of one sample, and the means of the window's two halves may differ by `motion_*`
// plus three standard deviations of that difference (2σ/√n for n samples): a slow drift shows
// in the halves, a quick jerk in the samples.
struct StillLimits {
  double motion_mm = 1.0;
  double motion_deg = 0.5;
  TrackerNoise opticalNoise = kPaperOpticalNoise;  // per body
  TrackerNoise emNoise = kPaperEmNoise;
};

// The recent samples of a transducer being held for hand-eye calibration, and how long it has
// been still: each sample is one EM sample of the shaft sensor with both optical poses looked up
// at its time. Judged still are the shaft body relative to the transmitter body
// (ShaftBodyToEmBody, so a transmitter moved with the transducer does not matter) and the EM
// sensor (ShaftToEmTracker). The window keeps the samples of the last `hold_s` at most, fewer
// while the transducer has not been still that long. Samples are kept in a ring that grows only
// when a hold holds more samples than ever before, so Add allocates nothing once warm.
class HoldWindow {
 public:
  HoldWindow(double hold_s, const StillLimits& limits);

  // Adds the newest sample (time order), drops those older than `hold_s` before it, then the
  // oldest ones until the rest is still: the still run starts over when the transducer moved.
  void Add(double time_s, const HandEyeStation& sample);
  void Clear();

  std::size_t size() const { return count_; }
  double newestTime_s() const;
  // Time from the first sample of the still run (which may have left the window) to the newest;
  // 0 when empty.
  double heldFor_s() const;
  double runStart_s() const { return runStart_s_; }  // that first sample's time
  // The mean of each of the window's poses (translations averaged, rotations by the normalised
  // sum of their quaternions), and the samples themselves.
  HandEyeStation Mean() const;
  std::vector<HandEyeStation> Samples() const;

 private:
  struct Sample {
    double time_s;
    HandEyeStation poses;
    Eigen::Quaterniond relativeRotation;  // ShaftBodyToEmBody
    Eigen::Vector3d relativeTranslation_mm;
    Eigen::Quaterniond emRotation;  // ShaftToEmTracker
    Eigen::Vector3d emTranslation_mm;
  };
  const Sample& Nth(std::size_t index) const;  // 0 = oldest kept
  void DropOldest();
  // Whether the window's `rotation` and `translation_mm` stayed within StillLimits given one
  // sample's `noise`.
  bool StreamStill(Eigen::Quaterniond Sample::*rotation, Eigen::Vector3d Sample::*translation_mm,
                   const TrackerNoise& noise) const;
  bool Still() const;

  double hold_s_;
  StillLimits limits_;
  std::vector<Sample> ring_;
  std::size_t begin_ = 0;
  std::size_t count_ = 0;
  double runStart_s_ = 0.0;
};

}  // namespace emtrust
