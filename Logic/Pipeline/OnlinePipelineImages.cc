// The image half of the online pipeline: B-scans placed by the selected tip, laparoscope frames
// with the B-scan drawn into them (OnlinePipeline.h).
#include <cstring>

#include "Pipeline/OnlinePipeline.h"
#include "Vision/TelescopeRotation.h"

namespace emtrust {

namespace {

std::size_t PixelBytes(const ImageMessage& image) {
  return static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
         static_cast<std::size_t>(ComponentCount(image.format));
}

}  // namespace

void OnlinePipeline::OnUltrasound(const ImageMessage& message) {
  if (message.format != PixelFormat::kGray8 || message.width < 2 || message.height < 2 ||
      message.pixels.size() != PixelBytes(message) || !settings_.imageToTip) {
    ++skippedMessages_;
    return;
  }
  bscan_.present = true;
  bscan_.time_s = message.timestamp_s + settings_.ultrasoundTimeOffset_s;
  bscan_.width = message.width;
  bscan_.height = message.height;
  bscan_.pixels.resize(message.pixels.size());
  std::memcpy(bscan_.pixels.data(), message.pixels.data(), message.pixels.size());
  AlignedPose tip;
  {
    std::lock_guard<std::mutex> lock(shared_);
    tip = selectedTipToTracker_.At(bscan_.time_s, settings_.distrust.maxPoseGap_s);
    bscan_.state = latest_.state;
  }
  bscan_.placed = tip.ok();
  if (!bscan_.placed) return;
  bscan_.imageToTracker = ImageToTracker(tip.pose);
  SceneImage image;
  image.time_s = bscan_.time_s;
  image.format = PixelFormat::kGray8;
  image.width = bscan_.width;
  image.height = bscan_.height;
  image.spacing_mm << settings_.imageToTip->spacing_mm, 1.0;
  image.imageToTracker = bscan_.imageToTracker;
  image.pixels = bscan_.pixels.data();
  imageSink_->SetImage(outputs::kUltrasound, image);
}

bool OnlinePipeline::CopyVideoFrame(const ImageMessage& message) {
  if (message.width <= 0 || message.height <= 0 || message.pixels.size() != PixelBytes(message)) {
    return false;
  }
  frame_.Resize(message.width, message.height);
  if (message.format == PixelFormat::kRgb8) {
    std::memcpy(frame_.pixels.data(), message.pixels.data(), message.pixels.size());
    return true;
  }
  std::uint8_t* out = frame_.pixels.data();
  for (const std::uint8_t gray : message.pixels) {
    out[0] = out[1] = out[2] = gray;
    out += 3;
  }
  return true;
}

// The laparoscope's pose, the telescope's and the state at a frame's time, and the newest EM
// sample into frameLatest_: everything the frame needs of the tracking, taken in one short lock.
OnlinePipeline::FrameContext OnlinePipeline::TakeFrameContext(double time_s, double now_s) {
  FrameContext context;
  char reason[sizeof latest_.reason];
  std::lock_guard<std::mutex> lock(shared_);
  const AlignedPose lap = lapBodyToTracker_.At(time_s, settings_.distrust.maxPoseGap_s);
  context.lapKnown = lap.ok();
  context.lapBodyToTracker = lap.pose;
  if (settings_.telescopeToLapBody) {
    context.telescope = telescopeToTracker_.At(time_s, settings_.distrust.maxPoseGap_s);
  }
  context.stale = Stale(now_s, reason, sizeof reason);
  frameLatest_ = latest_;
  return context;
}

// CameraToLapBody at the telescope's turn when the calibration has the Telescope body's
// reference pose and the body is tracked, else as calibrated.
Rigid3 OnlinePipeline::CameraToLapBodyAt(const FrameContext& context) const {
  if (!settings_.telescopeToLapBody || !context.telescope.ok()) return *settings_.cameraToLapBody;
  return emtrust::CameraToLapBodyAt({*settings_.cameraToLapBody, *settings_.telescopeToLapBody},
                                    context.lapBodyToTracker.inverse() * context.telescope.pose);
}

void OnlinePipeline::OnVideo(const ImageMessage& message, double now_s) {
  if (!CopyVideoFrame(message)) {
    ++skippedMessages_;
    return;
  }
  const double time_s = message.timestamp_s + settings_.videoTimeOffset_s;
  const FrameContext context = TakeFrameContext(time_s, now_s);
  if (overlay_ && context.lapKnown) {
    const Rigid3 cameraToTracker = context.lapBodyToTracker * CameraToLapBodyAt(context);
    TrustState state = context.stale ? TrustState::kUnknown : bscan_.state;
    Rigid3 imageToTracker = bscan_.imageToTracker;
    const bool flagged = frameLatest_.state == TrustState::kDistorted ||
                         frameLatest_.state == TrustState::kCorrected;
    if (vision_ && flagged && !context.stale) {
      const VisionFrame input{time_s, &frame_, &*settings_.camera, cameraToTracker, &frameLatest_};
      if (const std::optional<Rigid3> tip = vision_(input)) {
        {
          std::lock_guard<std::mutex> lock(shared_);
          visionTip_ = {true, time_s, *tip};
        }
        imageSink_->SetTransform(outputs::kTipVisionToTracker, *tip, time_s);
        imageSink_->SetState(TrustState::kCorrected, "", time_s);
        imageToTracker = ImageToTracker(*tip);
        state = TrustState::kCorrected;
      }
    }
    if (bscan_.placed) {
      const GrayView view{bscan_.pixels.data(), bscan_.width, bscan_.height};
      overlay_->Draw(view, settings_.imageToTip->spacing_mm,
                     cameraToTracker.inverse() * imageToTracker, OutlineStyleOf(state), &frame_);
    }
  }
  SceneImage image;
  image.time_s = time_s;
  image.format = PixelFormat::kRgb8;
  image.width = frame_.width;
  image.height = frame_.height;
  image.pixels = frame_.pixels.data();
  imageSink_->SetImage(outputs::kOverlay, image);
}

}  // namespace emtrust
