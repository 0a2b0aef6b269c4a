#pragma once

#include <optional>
#include <string>

#include "Core/Calibration/SingleWallObservation.h"
#include "Core/Tracking/DistrustMonitor.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Config/PlusConfiguration.h"
#include "Vision/BScanOverlay.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// PLUS device ids whose LocalTimeOffsetSec the online pipeline applies (the simulator's true
// calibration writes the first three; a laparoscope video device is the fourth).
namespace devices {
inline constexpr const char* kOptical = "OpticalTrackerDevice";
inline constexpr const char* kEm = "EmTrackerDevice";
inline constexpr const char* kUltrasound = "UltrasoundDevice";
inline constexpr const char* kVideo = "VideoDevice";
}  // namespace devices

// Everything the online pipeline needs, most of it from a calibration file.
struct OnlineSettings {
  DistrustSettings distrust;  // its opticalTimeOffset_s is the optical device's offset
  std::optional<TipEstimatorSettings> tip;  // with a bending calibration
  double emTimeOffset_s = 0.0;
  double ultrasoundTimeOffset_s = 0.0;
  double videoTimeOffset_s = 0.0;
  std::optional<ScaledImagePose> imageToTip;  // without it no ImageToTracker nor overlay
  std::optional<Rigid3> cameraToLapBody;      // without it (or the camera) no overlay
  // The Telescope body's pose at camera calibration: with it, the camera follows the oblique
  // telescope's turn (TelescopeRotation.h), read from TelescopeToTracker.
  std::optional<Rigid3> telescopeToLapBody;
  std::optional<CameraModel> camera;
  double staleLimit_s = 0.25;          // a needed stream silent for longer makes the state UNKNOWN
  double staleReportInterval_s = 0.1;  // how often UNKNOWN is repeated while a stream is stale
  // Upstream IMAGE device names, as PlusServer names an image (<Name>_<EmbeddedTransformToFrame>)
  // and as every device set in PlusConfig/ serves the B-scan and the laparoscope video.
  std::string ultrasoundImageName = "Image_Image";
  std::string videoImageName = "Video_Video";
  OverlayOptions overlay;
};

// The camera model of a calibration's intrinsics (OpenCV's model).
CameraModel CameraModelOf(const CameraIntrinsics& intrinsics);

// Reads the calibration (X, Y and threshold required; ImageToTip, CameraToLapBody, camera
// optional) and the devices' LocalTimeOffsetSec from `configuration`. Throws InputError naming
// `source` for what is missing or invalid.
OnlineSettings ReadOnlineSettings(const PlusConfiguration& configuration,
                                  const std::string& source);

}  // namespace emtrust
