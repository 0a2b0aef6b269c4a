#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Core/Tracking/TrustState.h"
#include "IGTL/Messages.h"

namespace emtrust {

// What a scene node holds, as MRML has node classes for each (ARCHITECTURE §3, Logic/Scene).
enum class NodeKind {
  kFrame,      // a coordinate frame with no pose of its own: the root `Tracker`, or a frame
               // ("EmTracker") whose transform to its parent has not been received
  kTransform,  // a linear transform `AToB`, child of the node of frame B
  kImage,      // a B-scan or video frame; with a pose when it is placed in the tracker frame
  kScalar,     // one number per update (Distrust, DistrustTranslation_mm, TipError_mm, ...)
  kStatus,     // the trust state of the latest update, with its reason and status text
};
const char* ToString(NodeKind kind);

// Where a node's values come from.
enum class NodeOrigin {
  kOutput,       // published by the online pipeline (ShaftToTracker, Overlay, ...)
  kUpstream,     // received from the device server (ShaftBodyToTracker, ShaftToEmTracker, ...)
  kCalibration,  // constant, from the calibration file (ShaftToShaftBody, EmTrackerToEmBody, ...)
  kTruth,        // the simulator's ground truth (TipTrueToTracker, TipError_mm)
};
const char* ToString(NodeOrigin origin);

// The pixels of an image node. Shared between the model and its readers and never changed once
// published: the model writes the next frame into a buffer that no reader holds.
struct NodeImage {
  double time_s = 0.0;
  PixelFormat format = PixelFormat::kGray8;
  int width = 0;
  int height = 0;
  // Pixel (i, j) sits at image-frame point (i·sx, j·sy, 0) mm (SceneImage, ImageMessage).
  Eigen::Vector3d spacing_mm = Eigen::Vector3d::Ones();
  bool placed = false;                         // imageToTracker is meaningful
  Rigid3 imageToTracker = Rigid3::Identity();  // at the image's own time
  std::vector<std::uint8_t> pixels;            // row-major, packed rows, RGB interleaved
};

// The latest value of one published item, as a host reads it (a copy; images shared).
struct SceneNode {
  std::string name;
  NodeKind kind = NodeKind::kFrame;
  NodeOrigin origin = NodeOrigin::kOutput;
  std::string parent;  // the parent node's name; empty for the root and for unplaced items
  // Data time of the latest value (common time base, seconds); NaN before the first value.
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double updatedAt_s = std::numeric_limits<double>::quiet_NaN();  // model clock at that value
  std::uint64_t updates = 0;                                      // values received so far

  Rigid3 toParent = Rigid3::Identity();    // kTransform: maps the node's frame into the parent's
  std::shared_ptr<const NodeImage> image;  // kImage
  double value = std::numeric_limits<double>::quiet_NaN();  // kScalar
  TrustState state = TrustState::kUnknown;                  // kStatus
  std::string reason;                                       // kStatus
  std::string text;  // kStatus: the EMTrustStatus JSON of the update, as `emtrust run` sends it
};

}  // namespace emtrust
