#include "Support/SyntheticUltrasoundRecording.h"

#include "Simulation/Render/UltrasoundRenderer.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {
namespace {

constexpr double kFramePeriod_s = 0.05;
constexpr int kCheckPoses = 4;
constexpr int kCheckFramesPerTarget = 10;
const Eigen::Vector2d kRegions[] = {
    {0.50, 0.50}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};

BScanGeometry GeometryOf(const SingleWallSetup& setup) {
  return {static_cast<int>(setup.imageSize_px.x()), static_cast<int>(setup.imageSize_px.y()),
          setup.truth.spacing_mm.x(), setup.truth.spacing_mm.y()};
}

class Recorder {
 public:
  explicit Recorder(const SingleWallSetup& setup) {
    ImageGeometry geometry;
    geometry.width = static_cast<std::size_t>(setup.imageSize_px.x());
    geometry.height = static_cast<std::size_t>(setup.imageSize_px.y());
    sequence_ = Sequence(geometry);
  }

  void Add(const Gray8Image& bscan, const Rigid3& tipToEmTracker, const char* phase,
           const Eigen::Vector3d* target_mm) {
    SequenceFrame frame;
    frame.timestamp_s = kFramePeriod_s * static_cast<double>(sequence_.frameCount());
    frame.imageStatus = ImageStatus::kOk;
    frame.transforms.push_back({"TipToEmTracker", tipToEmTracker.matrix(), TransformStatus::kOk});
    if (target_mm != nullptr) {
      Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
      target.topRightCorner<3, 1>() = *target_mm;
      frame.transforms.push_back({"TargetToEmTracker", target, TransformStatus::kOk});
    }
    frame.fields.push_back({"Phase", phase});
    sequence_.AddFrame(std::move(frame), bscan.pixels.data());
  }

  Sequence Take() { return std::move(sequence_); }

 private:
  Sequence sequence_;
};

}  // namespace

Sequence MakeUltrasoundCalibrationRecording(const SingleWallSetup& setup, Random& random, int views,
                                            int framesPerView, const TrackerNoise& emNoise) {
  UltrasoundPhantom membrane;
  membrane.planes.push_back({setup.wall.distance_mm * setup.wall.normal, setup.wall.normal});
  const UltrasoundRenderer wallRenderer(GeometryOf(setup), membrane, 1);
  Recorder recorder(setup);
  Gray8Image bscan;
  int viewsMade = 0;
  while (viewsMade < views) {
    const Rigid3 truePose = setup.TipToReference(SingleWallSetup::RandomView(random));
    if (!setup.TrueLine(truePose)) continue;
    ++viewsMade;
    wallRenderer.Render(truePose * setup.truth.imageToTip, bscan);
    for (int k = 0; k < framesPerView; ++k) {
      recorder.Add(bscan, Perturb(random, truePose, emNoise), "calibration", nullptr);
    }
  }
  for (int pose = 0; pose < kCheckPoses; ++pose) {
    const Rigid3 truePose = setup.TipToReference(SingleWallSetup::RandomView(random));
    for (const Eigen::Vector2d& region : kRegions) {
      UltrasoundPhantom bath;
      const Eigen::Vector3d bead_mm =
          truePose * setup.truth.PixelToTip(region.cwiseProduct(setup.imageSize_px));
      bath.targets.push_back({bead_mm, 1.5});
      const UltrasoundRenderer beadRenderer(GeometryOf(setup), bath, 2);
      beadRenderer.Render(truePose * setup.truth.imageToTip, bscan);
      for (int k = 0; k < kCheckFramesPerTarget; ++k) {
        recorder.Add(bscan, Perturb(random, truePose, emNoise), "check", &bead_mm);
      }
    }
  }
  return recorder.Take();
}

}  // namespace emtrust::testing
