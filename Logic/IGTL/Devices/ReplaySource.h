#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "IGTL/Devices/DeviceSource.h"
#include "IO/Sequence/SequenceStream.h"

namespace emtrust {

// Replays a PLUS recording frame by frame, like PLUS's SavedDataSource with original
// timestamps. With `repeat`, it starts over after the last frame, with timestamps that keep
// increasing by the recording's duration plus one mean frame interval per loop. The frames'
// fields were read with the header; their pixels are read on a thread of its own, a few frames
// ahead of the streamer (as a PLUS device acquires on its own thread), so that a recording of
// any length replays in the memory of a few frames and no read or decompression holds up a
// sample. Pixels that cannot be read end the replay there: Next() throws the stream's InputError,
// naming the frame, after the frames before it.
class ReplaySource : public DeviceSource {
 public:
  // Throws InputError naming `sourceName` when the recording has no frames, or pixels that
  // IMAGE cannot carry (anything but 8-bit grey or RGB).
  ReplaySource(SequenceStream recording, bool repeat, std::string sourceName);
  ~ReplaySource() override;

  std::vector<std::string> TransformNames() const override;
  std::vector<std::string> ImageFrames() const override;
  std::optional<DeviceSample> Next() override;

 private:
  using Pixels = std::shared_ptr<const std::vector<std::uint8_t>>;
  struct Read {
    std::size_t frame = 0;
    Pixels pixels;
    std::exception_ptr error;
  };
  static constexpr std::size_t kFramesAhead = 4;

  bool HasImage(std::size_t frame) const;
  void ReadAhead();
  Pixels TakePixels(std::size_t frame);
  DeviceSample Sample(std::size_t index);

  SequenceStream recording_;
  bool repeat_;
  std::size_t next_ = 0;
  double loopOffset_s_ = 0.0;
  double loopDuration_s_ = 0.0;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Read> ahead_;  // frames with an image, in replay order
  bool stopping_ = false;
  std::thread reader_;
};

}  // namespace emtrust
