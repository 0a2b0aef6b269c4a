#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "Pipeline/SceneSink.h"

namespace emtrust {

// The simulator's true tip of its recent EM samples, on the pipeline's time base (the messages'
// send stamp plus the EM device's LocalTimeOffsetSec, as the pipeline stamps its results; the
// convention of `emtrust report`). Written by the simulator's thread, read by the tracking
// thread; a fixed ring, allocated once.
class TruthBuffer {
 public:
  explicit TruthBuffer(std::size_t capacity = 4096);

  void Add(double time_s, const Rigid3& tipTrueToTracker);
  // The truth of the sample published at `time_s` (within 0.1 ms); false when there is none.
  bool At(double time_s, Rigid3* tipTrueToTracker) const;

 private:
  struct Sample {
    double time_s;
    Rigid3 tipTrueToTracker;
  };
  mutable std::mutex mutex_;
  std::vector<Sample> ring_;
  std::uint64_t added_ = 0;
};

// Passes everything on to `inner`, and with each TipToTracker that has a truth also the truth
// (TipTrueToTracker) and the raw tip's error (TipError_mm), before the update's state, so that a
// host's plot shows the true error beside the distrust. The scene model's sink only: the
// downstream server sends what `emtrust run` sends, and `run` knows no truth.
class TruthSink : public SceneSink {
 public:
  TruthSink(SceneSink* inner, const TruthBuffer* truth) : inner_(inner), truth_(truth) {}

  void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override;
  void SetScalar(std::string_view name, double value, double time_s) override;
  void SetState(TrustState state, std::string_view reason, double time_s) override;
  void SetImage(std::string_view name, const SceneImage& image) override;

 private:
  SceneSink* inner_;
  const TruthBuffer* truth_;
};

}  // namespace emtrust
