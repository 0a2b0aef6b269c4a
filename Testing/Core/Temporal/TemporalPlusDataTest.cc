// Temporal calibration on PLUS's water-tank recordings (skipped when the data is absent).
#include <gtest/gtest.h>

#include "Core/Temporal/TemporalCalibration.h"
#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/RecordingSignal.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

constexpr const char* kTrackerBuffer = "WaterTankBottomTranslationTrackerBuffer.igs.mha";

// The principal-axis signal of `name`, its timestamps moved by `shift_s`.
MotionSignal SignalOf(const Sequence& sequence, const std::string& name, double shift_s = 0.0) {
  int skipped = 0;
  MotionSignal signal = TransformSignalOf(sequence, kTrackerBuffer, name, &skipped);
  for (double& time_s : signal.time_s) time_s += shift_s;
  return signal;
}

TEST(TemporalPlusDataTest, TrackerBufferAgainstItselfHasNoLag) {
  EMTRUST_REQUIRE_PLUS_DATA(path, kTrackerBuffer);
  const MotionSignal signal = SignalOf(ReadSequence(path), "ProbeToReference");
  const TemporalCalibrationResult result = CalibrateTemporal(signal, signal);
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
