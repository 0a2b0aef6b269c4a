// Temporal calibration on PLUS's water-tank recordings (skipped when the data is absent).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "Core/Temporal/TemporalCalibration.h"
#include "Core/Temporal/TransformPath.h"
#include "IO/Sequence/SequenceReader.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

constexpr const char* kTrackerBuffer = "WaterTankBottomTranslationTrackerBuffer.igs.mha";

// The principal-axis signal of `name` over the frames where it can be computed.
MotionSignal SignalOf(const Sequence& sequence, const std::string& name, double shift_s = 0.0) {
  const TransformPath path = FindTransformPath(name, sequence.TransformNames());
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (const SequenceFrame& frame : sequence.frames()) {
    const auto transform = Evaluate(path, [&](const std::string& stored) {
      const SequenceTransform* t = FindTransform(frame, stored);
      return t != nullptr && t->status == TransformStatus::kOk ? &t->matrix : nullptr;
    });
    if (!transform) continue;
    times.push_back(frame.timestamp_s + shift_s);
    positions.push_back(transform->topRightCorner<3, 1>());
  }
  return PrincipalAxisSignal(times, positions);
}

TEST(TemporalPlusDataTest, TrackerBufferAgainstItselfHasNoLag) {
  EMTRUST_REQUIRE_PLUS_DATA(path, kTrackerBuffer);
  const MotionSignal signal = SignalOf(ReadSequence(path), "ProbeToReference");
  const auto start = std::chrono::steady_clock::now();
  const TemporalCalibrationResult result = CalibrateTemporal(signal, signal);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d samples over %.1f s calibrated in %.3f s\n", result.fixedSamples,
              signal.time_s.back() - signal.time_s.front(), elapsed_s);
  RecordProperty("CalibrationTime_ms", static_cast<int>(elapsed_s * 1000.0));
  EXPECT_NEAR(result.movingLag_s, 0.0, 1e-4);
  EXPECT_GT(result.correlation, 0.9999);
  EXPECT_FALSE(result.signFlipped);
  EXPECT_TRUE(result.reliable) << result.warning;
}

TEST(TemporalPlusDataTest, TrackerBufferShiftedByATenthOfASecondLagsByIt) {
  EMTRUST_REQUIRE_PLUS_DATA(path, kTrackerBuffer);
  const Sequence sequence = ReadSequence(path);
  const TemporalCalibrationResult result = CalibrateTemporal(
      SignalOf(sequence, "ProbeToReference"), SignalOf(sequence, "ProbeToReference", 0.1));
  EXPECT_NEAR(result.movingLag_s, 0.1, 1e-3);
  EXPECT_GT(result.correlation, 0.99);
  EXPECT_TRUE(result.reliable) << result.warning;
}

}  // namespace
}  // namespace emtrust
