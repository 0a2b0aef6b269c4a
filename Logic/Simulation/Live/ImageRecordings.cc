#include "Simulation/Live/ImageRecordings.h"

#include "IO/Sequence/SequenceAppender.h"
#include "Simulation/World/RecordLookup.h"
#include "Simulation/World/TrackingSequence.h"

namespace emtrust::world {
namespace {

// The frames a device records: its samples over the scenario, those the scenario records.
std::vector<SampleTime> RecordedTimes(const World& world, const StreamClock& clock,
                                      std::uint64_t seed, RandomStream stream) {
  Random jitter = MakeRandom(seed, stream);
  std::vector<SampleTime> recorded;
  for (const SampleTime& time : SampleTimes(clock, world.duration_s(), jitter)) {
    if (world.Scene(time.true_s).recording) recorded.push_back(time);
  }
  return recorded;
}

ImageGeometry PixelGeometry(int width_px, int height_px, std::size_t components) {
  ImageGeometry geometry;
  geometry.width = std::size_t(width_px);
  geometry.height = std::size_t(height_px);
  geometry.components = components;
  return geometry;
}

SequenceFrame FrameAt(const SampleTime& time, std::size_t index) {
  SequenceFrame frame;
  frame.timestamp_s = time.recorded_s;
  frame.unfilteredTimestamp_s = time.recorded_s;
  frame.frameNumber = std::int64_t(index);
  frame.imageStatus = ImageStatus::kOk;
  return frame;
}

void AddTruth(SequenceFrame* frame, const char* name, const Eigen::Matrix4d& matrix) {
  frame->transforms.push_back(SequenceTransform{name, matrix, TransformStatus::kOk});
}

void AddBodies(SequenceFrame* frame, RecordLookup& lookup, double time_s,
               std::initializer_list<OpticalBody> bodies) {
  for (OpticalBody body : bodies) {
    AddTracked(frame, std::string(ToString(body)) + "ToTracker", lookup.Optical(time_s, body));
  }
}

SequenceFrame UltrasoundFrame(const World& world, const WorldTruth& truth,
                              const UltrasoundPhantom& phantom, const SampleTime& time,
                              std::size_t index, RecordLookup& lookup) {
  SequenceFrame frame = FrameAt(time, index);
  AddBodies(&frame, lookup, time.recorded_s,
            {OpticalBody::kShaftBody, OpticalBody::kEmBody, OpticalBody::kLapBody,
             OpticalBody::kTelescope, OpticalBody::kTipBody});
  AddTracked(&frame, "ShaftToEmTracker", lookup.Shaft(time.recorded_s));
  AddTracked(&frame, "TipToEmTracker", lookup.Tip(time.recorded_s));
  AddTruth(&frame, "TipTrueToTracker", truth.tipToTracker.matrix());
  AddTruth(&frame, "ShaftTrueToTracker", truth.shaftToTracker.matrix());
  AddTruth(&frame, "ImageToTip", truth.imageToTip);
  if (!phantom.targets.empty()) {
    Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
    target.topRightCorner<3, 1>() = phantom.targets.front().centre_mm;
    AddTruth(&frame, "TargetToEmTracker", target);
  }
  frame.fields.push_back({"Distortion", truth.distortion});
  const SceneState scene = world.Scene(time.true_s);
  if (scene.phase != nullptr) frame.fields.push_back({"Phase", scene.phase});
  return frame;
}

SequenceFrame LaparoscopeFrame(const WorldTruth& truth, const SampleTime& time, std::size_t index,
                               RecordLookup& lookup) {
  SequenceFrame frame = FrameAt(time, index);
  // The tip body too, as a PLUS channel holds every tool of the tracker: the evaluation's
  // reference marker is in the frame.
  AddBodies(&frame, lookup, time.recorded_s,
            {OpticalBody::kLapBody, OpticalBody::kTelescope, OpticalBody::kTipBody});
  AddTruth(&frame, "TipTrueToTracker", truth.tipToTracker.matrix());
  AddTruth(&frame, "CameraTrueToTracker", truth.cameraToTracker.matrix());
  frame.fields.push_back({"Distortion", truth.distortion});
  return frame;
}

void Report(const RecordingProgress& progress, std::size_t done, std::size_t total) {
  if (progress) progress(done, total);
}

}  // namespace

ScenarioImages ImagesOf(const std::string& scenario) {
  const bool watched =
      scenario == "paper-protocol" || scenario == "mild-protocol" || scenario == "freehand";
  return ScenarioImages{watched || scenario == "ultrasound-calibration", watched};
}

std::size_t WriteUltrasoundRecording(const std::string& path, const World& world,
                                     const WorldImaging& imaging, const TrackingRecord& record,
                                     std::uint64_t seed, const RecordingProgress& progress) {
  const UltrasoundGeometry& us = world.config().ultrasound;
  const std::vector<SampleTime> times =
      RecordedTimes(world, us.clock, seed, RandomStream::kUltrasoundJitter);
  SequenceAppender out(
      path, PixelGeometry(us.width_px, us.height_px, 1),
      {{"UltrasoundImageOrientation", "MF"}, {"UltrasoundImageType", "BRIGHTNESS"}});
  RecordLookup lookup(record);
  Gray8Image bscan;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const WorldTruth truth = world.Truth(times[i].true_s);
    imaging.RenderBScan(truth, bscan);
    out.Append(UltrasoundFrame(world, truth, imaging.phantomInEmTracker(), times[i], i, lookup),
               bscan.pixels.data());
    Report(progress, i + 1, times.size());
  }
  out.Close();
  return times.size();
}

std::size_t WriteLaparoscopeRecording(const std::string& path, const World& world,
                                      const WorldImaging& imaging, const TrackingRecord& record,
                                      std::uint64_t seed, const RecordingProgress& progress) {
  const CameraModel& camera = imaging.camera();
  const std::vector<SampleTime> times = RecordedTimes(world, world.config().laparoscope.clock, seed,
                                                      RandomStream::kLaparoscopeJitter);
  SequenceAppender out(path, PixelGeometry(camera.width_px(), camera.height_px(), 3),
                       {{"UltrasoundImageType", "RGB_COLOR"}});
  RecordLookup lookup(record);
  Rgb8Image video;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const WorldTruth truth = world.Truth(times[i].true_s);
    imaging.RenderVideo(truth, video);
    out.Append(LaparoscopeFrame(truth, times[i], i, lookup), video.pixels.data());
    Report(progress, i + 1, times.size());
  }
  out.Close();
  return times.size();
}

}  // namespace emtrust::world
