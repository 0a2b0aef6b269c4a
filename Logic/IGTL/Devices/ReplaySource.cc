#include "IGTL/Devices/ReplaySource.h"

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

void RequireServable(const Sequence& sequence, const std::string& sourceName) {
  if (sequence.frameCount() == 0) {
    throw InputError(sourceName, "frames", "at least one frame to replay", "none");
  }
  const ImageGeometry& g = sequence.geometry();
  if (!g.HasPixels()) return;
  if (g.elementType != ElementType::kUInt8 || (g.components != 1 && g.components != 3)) {
    throw InputError(sourceName, "ElementType/ElementNumberOfChannels",
                     "8-bit unsigned grey or RGB pixels (what IMAGE carries here)",
                     std::to_string(g.components) + " channel(s) of " +
                         std::to_string(ElementSize(g.elementType)) + "-byte elements");
  }
}

}  // namespace

ReplaySource::ReplaySource(std::shared_ptr<const Sequence> sequence, bool repeat,
                           std::string sourceName)
    : sequence_(std::move(sequence)), repeat_(repeat) {
  RequireServable(*sequence_, sourceName);
  const auto& frames = sequence_->frames();
  const double span_s = frames.back().timestamp_s - frames.front().timestamp_s;
  // One mean frame interval between the last frame and the first one of the next loop.
  const double interval_s = frames.size() > 1 ? span_s / double(frames.size() - 1) : 1.0;
  loopDuration_s_ = span_s + interval_s;
}

std::vector<std::string> ReplaySource::TransformNames() const {
  return sequence_->TransformNames();
}

std::vector<std::string> ReplaySource::ImageFrames() const {
  if (!sequence_->geometry().HasPixels()) return {};
  return {"Image"};
}

std::optional<DeviceSample> ReplaySource::Next() {
  if (next_ == sequence_->frameCount()) {
    if (!repeat_) return std::nullopt;
    next_ = 0;
    loopOffset_s_ += loopDuration_s_;
  }
  DeviceSample sample = Sample(next_++);
  sample.timestamp_s += loopOffset_s_;
  return sample;
}

DeviceSample ReplaySource::Sample(std::size_t index) const {
  const SequenceFrame& frame = sequence_->frame(index);
  DeviceSample sample;
  sample.timestamp_s = frame.timestamp_s;
  for (const SequenceTransform& t : frame.transforms) {
    sample.transforms.push_back({t.name, t.matrix, t.status});
  }
  const ImageGeometry& g = sequence_->geometry();
  // PLUS sends no image for a frame it recorded as invalid.
  if (g.HasPixels() && frame.imageStatus != ImageStatus::kInvalid) {
    DeviceImage image;
    image.format = g.components == 3 ? PixelFormat::kRgb8 : PixelFormat::kGray8;
    image.width = static_cast<int>(g.width);
    image.height = static_cast<int>(g.height);
    const std::uint8_t* pixels = sequence_->FramePixels(index);
    image.pixels =
        std::make_shared<const std::vector<std::uint8_t>>(pixels, pixels + g.FrameBytes());
    sample.images.push_back(std::move(image));
  }
  return sample;
}

}  // namespace emtrust
