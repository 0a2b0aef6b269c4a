#pragma once

#include <memory>

#include "IGTL/Devices/DeviceSource.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// Replays a PLUS recording frame by frame, like PLUS's SavedDataSource with original
// timestamps. With `repeat`, it starts over after the last frame, with timestamps that keep
// increasing by the recording's duration plus one mean frame interval per loop.
class ReplaySource : public DeviceSource {
 public:
  // Throws InputError naming `sourceName` when the recording has no frames, or pixels that
  // IMAGE cannot carry (anything but 8-bit grey or RGB).
  ReplaySource(std::shared_ptr<const Sequence> sequence, bool repeat, std::string sourceName);

  std::vector<std::string> TransformNames() const override;
  std::vector<std::string> ImageFrames() const override;
  std::optional<DeviceSample> Next() override;

 private:
  DeviceSample Sample(std::size_t index) const;

  std::shared_ptr<const Sequence> sequence_;
  bool repeat_;
  std::size_t next_ = 0;
  double loopOffset_s_ = 0.0;
  double loopDuration_s_ = 0.0;
};

}  // namespace emtrust
