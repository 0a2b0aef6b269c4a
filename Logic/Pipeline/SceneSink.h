#pragma once

#include <cstdint>
#include <string_view>

#include "Core/Geometry/RigidTransform.h"
#include "Core/Tracking/DistrustMonitor.h"
#include "IGTL/Messages.h"

namespace emtrust {

// An image the pipeline publishes, borrowed for the duration of the call: the sink copies what
// it keeps. Pixel (i, j) sits at image-frame point (i·sx, j·sy, 0) mm, as in ImageMessage.
struct SceneImage {
  double time_s = 0.0;
  PixelFormat format = PixelFormat::kGray8;
  int width = 0;
  int height = 0;
  Eigen::Vector3d spacing_mm = Eigen::Vector3d::Ones();
  Rigid3 imageToTracker = Rigid3::Identity();
  const std::uint8_t* pixels = nullptr;  // row-major, packed rows
};

// Where the online pipeline puts its results (ARCHITECTURE §3: the host-neutral interface).
// A Slicer adapter turns them into MRML nodes, the `run` bridge into OpenIGTLink messages.
// All calls come from the thread that pumps the pipeline. Names are the contract names of
// ARCHITECTURE §1 (ShaftToTracker, Distrust, Overlay, ...).
class SceneSink {
 public:
  virtual ~SceneSink() = default;
  virtual void SetTransform(std::string_view name, const Rigid3& transform, double time_s) = 0;
  virtual void SetScalar(std::string_view name, double value, double time_s) = 0;
  // Comes last in every update, after the update's transforms and scalars, so a sink that
  // sends them as one record may do so here.
  virtual void SetState(TrustState state, std::string_view reason, double time_s) = 0;
  virtual void SetImage(std::string_view name, const SceneImage& image) = 0;
};

}  // namespace emtrust
