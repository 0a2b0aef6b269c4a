#include "Pipeline/UltrasoundFrames.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "Core/Geometry/InputError.h"
#include "Core/Temporal/TransformPath.h"
#include "Core/Tracking/PoseTrack.h"

namespace emtrust {
namespace {

// The transform `path` gives in frame `frame` as a rigid pose, if valid there.
bool PoseOf(const TransformPath& path, const SequenceFrame& frame, Rigid3* pose) {
  const auto matrix = Evaluate(path, [&](const std::string& stored) {
    const SequenceTransform* t = FindTransform(frame, stored);
    return t != nullptr && IsValid(t->status) ? &t->matrix : nullptr;
  });
  RigidCheck check;
  return matrix && TryMakeRigid(*matrix, RigidTolerance{}, pose, &check);
}

bool IsCheckPhase(const SequenceFrame& frame) {
  const std::string* phase = FindField(frame.fields, "Phase");
  return phase == nullptr || *phase == "check";
}

TransformPath PathOf(const Sequence& recording, const std::string& source,
                     const std::string& name) {
  try {
    return FindTransformPath(name, recording.TransformNames());
  } catch (const InputError& error) {
    throw InputError(source + ": " + error.what());
  }
}

void RequireGrayscale(const SequenceStream& recording, const std::string& source) {
  const ImageGeometry& geometry = recording.geometry();
  if (!geometry.HasPixels() || geometry.components != 1 ||
      geometry.elementType != ElementType::kUInt8) {
    throw InputError(source, "frames", "8-bit grayscale B-scans",
                     geometry.HasPixels() ? "another pixel type" : "no pixels");
  }
}

// The wall and check frames of `recording`, with the probe pose of frame k from `probePose`.
template <class ProbePose>
UltrasoundFrames Collect(SequenceStream& recording, const ProbePose& probePose,
                         const std::optional<TransformPath>& target,
                         const ReflectorLineOptions& lineOptions) {
  UltrasoundFrames frames;
  const int width = static_cast<int>(recording.geometry().width);
  const int height = static_cast<int>(recording.geometry().height);
  frames.imageSize_px = Eigen::Vector2d(width, height);
  ReflectorLineWorkspace workspace;
  std::string reason;
  for (std::size_t k = 0; k < recording.frameCount(); ++k) {
    const SequenceFrame& frame = recording.frame(k);
    Rigid3 tipToReference, targetToReference;
    if (frame.imageStatus == ImageStatus::kInvalid || !probePose(k, &tipToReference)) {
      ++frames.withoutPose;
      continue;
    }
    if (target && IsCheckPhase(frame) && PoseOf(*target, frame, &targetToReference)) {
      frames.check.push_back({k, tipToReference, targetToReference.translation()});
      continue;
    }
    const auto line = DetectReflectorLine(recording.FramePixels(k), width, height, width,
                                          lineOptions, &reason, workspace);
    if (!line) {
      ++frames.withoutLine;
      continue;
    }
    frames.wall.push_back(
        {tipToReference,
         Eigen::Vector2d(line->firstInlierX_px, line->DepthAt(line->firstInlierX_px)),
         Eigen::Vector2d(line->lastInlierX_px, line->DepthAt(line->lastInlierX_px))});
  }
  return frames;
}

// The poses of `path` over a recording, for alignment as the online logic does it (PoseTrack:
// SLERP between the valid samples around a time, the nearest within the gap otherwise). Frames
// where the path is not valid enter as invalid samples, so a time nearest to them gets no pose.
PoseTrack PoseTrackOf(const Sequence& recording, const TransformPath& path) {
  PoseTrack track(std::max<std::size_t>(recording.frameCount(), 1));
  for (const SequenceFrame& frame : recording.frames()) {
    Rigid3 pose = Rigid3::Identity();
    const bool valid = PoseOf(path, frame, &pose);
    track.Add(frame.timestamp_s, pose, valid ? TransformStatus::kOk : TransformStatus::kInvalid);
  }
  return track;
}

}  // namespace

UltrasoundFrames UltrasoundFramesOf(SequenceStream& recording, const std::string& source,
                                    const std::string& probeTransform,
                                    const std::string& targetTransform,
                                    const ReflectorLineOptions& lineOptions) {
  RequireGrayscale(recording, source);
  const TransformPath probe = PathOf(recording.withoutPixels(), source, probeTransform);
  std::optional<TransformPath> target;
  try {
    target = FindTransformPath(targetTransform, recording.TransformNames());
  } catch (const InputError&) {
    // No target in this recording: every frame is a wall frame.
  }
  UltrasoundFrames frames = Collect(
      recording,
      [&](std::size_t k, Rigid3* pose) { return PoseOf(probe, recording.frame(k), pose); }, target,
      lineOptions);
  if (probe.steps.size() > 1) frames.probeDerivation = probe.Describe();
  return frames;
}

UltrasoundFrames UltrasoundFramesOf(SequenceStream& recording, const std::string& source,
                                    const SeparatePoses& poses, const std::string& probeTransform,
                                    const ReflectorLineOptions& lineOptions) {
  RequireGrayscale(recording, source);
  const TransformPath probe = PathOf(*poses.poses, poses.source, probeTransform);
  const PoseTrack track = PoseTrackOf(*poses.poses, probe);
  UltrasoundFrames frames = Collect(
      recording,
      [&](std::size_t k, Rigid3* pose) {
        const AlignedPose aligned =
            track.At(recording.frame(k).timestamp_s + poses.poseTimeOffset_s, poses.maxGap_s);
        *pose = aligned.pose;
        return aligned.ok();
      },
      std::nullopt, lineOptions);
  if (probe.steps.size() > 1) frames.probeDerivation = probe.Describe();
  return frames;
}

SegmentedTargets SegmentTargets(SequenceStream& recording, const UltrasoundFrames& frames,
                                const ScaledImagePose& image, const TargetSegmentation& options) {
  SegmentedTargets segmented;
  const int width = static_cast<int>(frames.imageSize_px.x());
  const int height = static_cast<int>(frames.imageSize_px.y());
  const double radius_px = options.searchRadius_mm / image.spacing_mm.minCoeff();
  PointTargetWorkspace workspace;
  std::string reason;
  for (const TargetFrame& f : frames.check) {
    const Eigen::Vector3d inImage_mm =
        (f.tipToReference * image.imageToTip).inverse() * f.target_mm;
    if (std::abs(inImage_mm.z()) > options.maxElevation_mm) {
      ++segmented.outOfPlane;
      continue;
    }
    const auto spot = DetectPointTarget(
        recording.FramePixels(f.frame), width, height, width, inImage_mm.x() / image.spacing_mm.x(),
        inImage_mm.y() / image.spacing_mm.y(), radius_px, options.spot, &reason, workspace);
    if (!spot) {
      ++segmented.notFound;
      continue;
    }
    segmented.targets.push_back(
        {f.tipToReference, Eigen::Vector2d(spot->x_px, spot->y_px), f.target_mm});
  }
  return segmented;
}

}  // namespace emtrust
