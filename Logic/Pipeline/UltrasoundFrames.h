#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "Core/Calibration/SingleWallObservation.h"
#include "Core/Calibration/UltrasoundAccuracy.h"
#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceStream.h"
#include "Vision/PointTarget.h"
#include "Vision/ReflectorLine.h"

namespace emtrust {

// A recorded B-scan of a point target, for the accuracy check: the probe pose and where the
// target really is, in the same reference frame.
struct TargetFrame {
  std::size_t frame = 0;
  Rigid3 tipToReference = Rigid3::Identity();
  Eigen::Vector3d target_mm = Eigen::Vector3d::Zero();
};

// What an ultrasound calibration recording gives: a wall observation per frame whose wall line
// is found, and the frames of the accuracy check. A frame belongs to the check when it holds a
// valid target transform and its `Phase` field, if any, is `check`; every other frame is a wall
// frame.
struct UltrasoundFrames {
  std::vector<SingleWallObservation> wall;
  std::vector<TargetFrame> check;
  Eigen::Vector2d imageSize_px = Eigen::Vector2d::Zero();
  int withoutPose = 0;          // the probe transform missing, invalid or not rigid
  int withoutLine = 0;          // wall frames where no line was found
  std::string probeDerivation;  // how the probe transform was computed, empty when stored
};

// Reads them from a recording of 8-bit B-scans with the probe transform (stored, inverted or
// composed, as FindTransformPath finds it; e.g. TipToEmTracker, ProbeToReference). The wall
// line's observation points are the fitted line at its leftmost and rightmost inliers. Throws
// InputError naming `source` for frames that are not 8-bit grayscale or a probe transform the
// recording cannot give; its B-scans are read frame by frame, in order.
UltrasoundFrames UltrasoundFramesOf(SequenceStream& recording, const std::string& source,
                                    const std::string& probeTransform,
                                    const std::string& targetTransform,
                                    const ReflectorLineOptions& lineOptions = {});

// Where the poses are in another recording (PLUS's fCal saves the video and the tracker buffer
// apart): the probe pose of each B-scan is aligned in `poses` at the B-scan's timestamp plus
// `poseTimeOffset_s` as the online logic aligns optical poses (PoseTrack: SLERP between the
// valid poses around it when at most `maxGap_s` apart, else the nearest valid one within
// `maxGap_s`); frames with neither count as without pose.
struct SeparatePoses {
  const Sequence* poses = nullptr;
  std::string source;
  double poseTimeOffset_s = 0.0;
  double maxGap_s = 0.1;
};
UltrasoundFrames UltrasoundFramesOf(SequenceStream& recording, const std::string& source,
                                    const SeparatePoses& poses, const std::string& probeTransform,
                                    const ReflectorLineOptions& lineOptions = {});

struct TargetSegmentation {
  double searchRadius_mm = 5.0;  // around where the calibration predicts the target
  double maxElevation_mm = 2.0;  // a target farther from the image plane is not in the beam
  PointTargetOptions spot;
};

struct SegmentedTargets {
  std::vector<PointTargetObservation> targets;
  int outOfPlane = 0;  // the target farther from the image plane than maxElevation_mm
  int notFound = 0;    // no spot near the predicted position
};

// Segments the check frames' targets in the B-scans: each is sought near where `image` (the
// calibration under test) puts the target's true position, so a wrong calibration shows as
// large errors, not as a search elsewhere.
SegmentedTargets SegmentTargets(SequenceStream& recording, const UltrasoundFrames& frames,
                                const ScaledImagePose& image,
                                const TargetSegmentation& options = {});

}  // namespace emtrust
