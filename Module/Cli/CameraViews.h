#pragma once

#include <functional>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "Core/Geometry/RigidTransform.h"

namespace emtrust::cli {

// One image for the camera calibration, with the optical poses when it was taken.
struct CameraView {
  std::string name;  // the image file, or the recording and frame
  cv::Mat grey;
  Rigid3 lapBodyToTracker = Rigid3::Identity();
  std::optional<Rigid3> telescopeToTracker;
};

using CameraViewVisitor = std::function<void(const CameraView&)>;

// Visits the views of `input`, one at a time (a video's frames are never all in memory):
// - a folder: its images listed in FOLDER/poses.csv (Image, LapBodyToTracker_m00 … _m33 row-major,
//   optionally TelescopeToTracker_m00 … _m33);
// - a PLUS sequence file: every `everyNth` frame with pixels (grey or RGB) and a valid
//   LapBodyToTracker (and TelescopeToTracker when valid), as `emtrust simulate` writes
//   REC_Laparoscope.igs.mha.
// Throws InputError naming the file, line or frame and field for what cannot be read.
void ForEachCameraView(const std::string& input, int everyNth, const CameraViewVisitor& visit);

}  // namespace emtrust::cli
