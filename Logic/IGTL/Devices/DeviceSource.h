#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/TransformStatus.h"
#include "IGTL/Messages.h"
#include "IO/Sequence/Sequence.h"

namespace emtrust {

// One tracked transform of a sample, as a tracker reports it: PLUS name ("ShaftToEmTracker"),
// matrix (mm) and status. An invalid pose keeps whatever matrix the device gave.
struct DeviceTransform {
  std::string name;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  TransformStatus status = TransformStatus::kOk;
};

// One video or B-scan frame of a sample. Its coordinate frame (`frame`, PLUS's "Image") is the
// pixel grid itself: pixel (i, j) sits at (i, j, 0), so millimetres come only from a calibration
// such as ImageToProbe, as in PLUS. Pixels are shared, not copied, between messages.
struct DeviceImage {
  std::string frame = "Image";
  PixelFormat format = PixelFormat::kGray8;
  int width = 0;
  int height = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> pixels;  // row-major, as ImageMessage holds
};

// Everything one device set measured at one time (PLUS's tracked frame).
struct DeviceSample {
  double timestamp_s = 0.0;  // on the source's clock; only differences between samples matter
  std::vector<DeviceTransform> transforms;
  std::vector<DeviceImage> images;
  // What a simulator knows of the sample beyond what it measured (TipTrueToTracker, Distortion,
  // ...), in the form of a recording's frame; empty for recordings and real devices. Never
  // served: `emtrust devices --truth` records it beside the stream.
  std::vector<SequenceTransform> truthTransforms;
  std::vector<SequenceField> truthFields;
};

// What feeds `emtrust devices`: a recording (ReplaySource) or a live simulator. The streamer
// asks for samples one after another and sends each when its time has come, so a recording is
// paced by its timestamps and a live source, whose Next() returns when it has measured, is sent
// at once.
class DeviceSource {
 public:
  virtual ~DeviceSource() = default;
  // Names of the transforms the samples may hold, known before the first sample, so that the
  // server can check at start-up that every requested transform can be computed. This and
  // ImageFrames() never change and may be called from any thread, also while Next() runs (the
  // server builds a new plan when the remote control updates a definition).
  virtual std::vector<std::string> TransformNames() const = 0;
  // Frames of the images the samples may hold ("Image").
  virtual std::vector<std::string> ImageFrames() const = 0;
  // The next sample, or nullopt when the source has ended for good.
  virtual std::optional<DeviceSample> Next() = 0;
  // The source as devices that deliver on their own, which the streamer reads each on a thread of
  // its own, as PlusServer's devices acquire (a video grabber that takes long delays no
  // tracker); empty when the source is one device set read as a whole. Called once, before
  // Next(), which gives nothing after it; each lane's samples are in time order, and all lanes
  // are on one clock.
  virtual std::vector<std::unique_ptr<DeviceSource>> TakeLanes() { return {}; }
};

}  // namespace emtrust
