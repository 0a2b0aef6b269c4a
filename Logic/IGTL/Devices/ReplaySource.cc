#include "IGTL/Devices/ReplaySource.h"

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

void RequireServable(const SequenceStream& recording, const std::string& sourceName) {
  if (recording.frameCount() == 0) {
    throw InputError(sourceName, "frames", "at least one frame to replay", "none");
  }
  const ImageGeometry& g = recording.geometry();
  if (!g.HasPixels()) return;
  if (g.elementType != ElementType::kUInt8 || (g.components != 1 && g.components != 3)) {
    throw InputError(sourceName, "ElementType/ElementNumberOfChannels",
                     "8-bit unsigned grey or RGB pixels (what IMAGE carries here)",
                     std::to_string(g.components) + " channel(s) of " +
                         std::to_string(ElementSize(g.elementType)) + "-byte elements");
  }
}

}  // namespace

ReplaySource::ReplaySource(SequenceStream recording, bool repeat, std::string sourceName)
    : recording_(std::move(recording)), repeat_(repeat) {
  RequireServable(recording_, sourceName);
  const auto& frames = recording_.frames();
  const double span_s = frames.back().timestamp_s - frames.front().timestamp_s;
  // One mean frame interval between the last frame and the first one of the next loop.
  const double interval_s = frames.size() > 1 ? span_s / double(frames.size() - 1) : 1.0;
  loopDuration_s_ = span_s + interval_s;
  if (recording_.geometry().HasPixels()) reader_ = std::thread([this] { ReadAhead(); });
}

ReplaySource::~ReplaySource() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (reader_.joinable()) reader_.join();
}

std::vector<std::string> ReplaySource::TransformNames() const {
  return recording_.TransformNames();
}

std::vector<std::string> ReplaySource::ImageFrames() const {
  if (!recording_.geometry().HasPixels()) return {};
  return {"Image"};
}

// PLUS sends no image for a frame it recorded as invalid.
bool ReplaySource::HasImage(std::size_t frame) const {
  return recording_.geometry().HasPixels() &&
         recording_.frame(frame).imageStatus != ImageStatus::kInvalid;
}

// The reader thread: the images of the frames in replay order (over and over with repeat), each
// in a buffer of its own that its messages share, at most kFramesAhead ahead.
void ReplaySource::ReadAhead() {
  std::size_t frame = 0;
  while (true) {
    if (frame == recording_.frameCount()) {
      if (!repeat_) return;
      frame = 0;
    }
    if (!HasImage(frame)) {
      ++frame;
      continue;
    }
    Read read{frame, nullptr, nullptr};
    try {
      const std::uint8_t* pixels = recording_.FramePixels(frame);
      read.pixels = std::make_shared<const std::vector<std::uint8_t>>(
          pixels, pixels + recording_.geometry().FrameBytes());
    } catch (...) {
      read.error = std::current_exception();
    }
    const bool failed = read.error != nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || ahead_.size() < kFramesAhead; });
      if (stopping_) return;
      ahead_.push_back(std::move(read));
    }
    changed_.notify_all();
    if (failed) return;
    ++frame;
  }
}

ReplaySource::Pixels ReplaySource::TakePixels(std::size_t frame) {
  Read read;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !ahead_.empty(); });
    read = std::move(ahead_.front());
    ahead_.pop_front();
  }
  changed_.notify_all();
  if (read.error) std::rethrow_exception(read.error);
  if (read.frame != frame) throw std::logic_error("ReplaySource: frames read out of order");
  return read.pixels;
}

std::optional<DeviceSample> ReplaySource::Next() {
  if (next_ == recording_.frameCount()) {
    if (!repeat_) return std::nullopt;
    next_ = 0;
    loopOffset_s_ += loopDuration_s_;
  }
  DeviceSample sample = Sample(next_++);
  sample.timestamp_s += loopOffset_s_;
  return sample;
}

DeviceSample ReplaySource::Sample(std::size_t index) {
  const SequenceFrame& frame = recording_.frame(index);
  DeviceSample sample;
  sample.timestamp_s = frame.timestamp_s;
  for (const SequenceTransform& t : frame.transforms) {
    sample.transforms.push_back({t.name, t.matrix, t.status});
  }
  if (HasImage(index)) {
    const ImageGeometry& g = recording_.geometry();
    DeviceImage image;
    image.format = g.components == 3 ? PixelFormat::kRgb8 : PixelFormat::kGray8;
    image.width = static_cast<int>(g.width);
    image.height = static_cast<int>(g.height);
    image.pixels = TakePixels(index);
    sample.images.push_back(std::move(image));
  }
  return sample;
}

}  // namespace emtrust
