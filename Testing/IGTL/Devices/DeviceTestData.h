#pragma once

#include <Eigen/Core>
#include <string>

#include "IO/Sequence/Sequence.h"

namespace emtrust::testing {

// A small recording whose every number is known, for the device-server tests: frames every
// 0.1 s with constant ProbeToTracker and ReferenceToTracker, a StylusToTracker that is valid on
// even frames only, and an 8x6 grey image whose pixels all hold the frame index.
constexpr int kImageWidth = 8;
constexpr int kImageHeight = 6;
constexpr double kFrameInterval_s = 0.1;
constexpr double kFirstTimestamp_s = 100.0;
constexpr double kPixelSize_mm = 0.5;

Eigen::Matrix4d ProbeToTracker();      // 90° about z, then (10, 20, 30) mm
Eigen::Matrix4d ReferenceToTracker();  // 90° about x, then (-5, 40, 7) mm
Eigen::Matrix4d StylusToTracker();
Eigen::Matrix4d
ImageToProbe();  // 0.5 mm pixels, −90° about z (as PLUS's N-wire file), (3, -2, 1) mm

Sequence SmallRecording(int frames);

// A PLUS device set replaying `sequenceFile` with PlusServer's usual requests: ProbeToTracker,
// ProbeToReference (computed), StylusToTracker, and Image embedded to Reference through the
// ImageToProbe calibration.
std::string SmallDeviceSet(const std::string& sequenceFile, bool sendValidTransformsOnly = true);

}  // namespace emtrust::testing
