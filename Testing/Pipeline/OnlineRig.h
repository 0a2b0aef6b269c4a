#pragma once

#include <map>
#include <string>
#include <vector>

#include "IO/Config/PlusConfiguration.h"
#include "Pipeline/OnlinePipeline.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {

// A synthetic setup whose streams the online pipeline can be fed with: the shaft moving along
// the transmitter's y axis at `speed_mm_s`, the B-scan held 80 mm in front of the laparoscope
// camera, and every calibration of OnlineSettings known exactly.
struct OnlineRig {
  explicit OnlineRig(std::uint64_t seed = 7);

  Random random;
  SyntheticSetup setup;
  OnlineSettings settings;
  Rigid3 imageToCamera;  // where the B-scan appears to the camera
  double speed_mm_s = 100.0;
  double emLatency_s = 0.0;  // of the EM timestamps (settings.emTimeOffset_s = −latency undoes it)
  Rigid3 emError = Rigid3::Identity();  // applied to both EM sensors, as a field distortion would
  // With settings.telescopeToLapBody set: the telescope turned from that calibration pose by this
  // rotation (about the telescope axis), the camera following it (TelescopeRotation.h), and
  // TelescopeToTracker sent with the tracking.
  Rigid3 telescopeTurn = Rigid3::Identity();

  // A bending model for the rig's rigid tip: a hinge at the tip sensor, straight at its mount
  // (±0.5 rad), TipDistrust_mm's threshold 3 mm; settings.tip takes it.
  TipEstimatorSettings HingeAtTheTip() const;

  Rigid3 TrueShaftToEmTracker(double time_s) const;
  Rigid3 TrueTipToTracker(double time_s) const;
  // The messages of one tracker sample at `time_s`: both optical bodies, the laparoscope, both
  // EM sensors (with emLatency_s and emError).
  std::vector<Message> TrackingSample(double time_s) const;
  // A B-scan of `width` × `height` pixels of value `gray`; a video frame of `gray`.
  ImageMessage BScan(double time_s, int width = 100, int height = 80,
                     std::uint8_t gray = 255) const;
  ImageMessage VideoFrame(double time_s, int width = 720, int height = 576,
                          std::uint8_t gray = 40) const;
};

// The rig's calibration as a file holds it (X, Y, threshold, redundancy method), for the hosts'
// sessions; `withCamera` adds ImageToTip, the camera and CameraToLapBody, so that its video
// frames get the B-scan drawn into them (Overlay).
PlusConfiguration RigCalibrationFile(const OnlineRig& rig, bool withCamera = false);

// Keeps everything a pipeline publishes: the latest transform, scalar and image per name, and
// every state in order.
class SceneRecord : public SceneSink {
 public:
  struct State {
    TrustState state;
    std::string reason;
    double time_s;
  };
  struct Image {
    SceneImage header;
    std::vector<std::uint8_t> pixels;
  };
  void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override;
  void SetScalar(std::string_view name, double value, double time_s) override;
  void SetState(TrustState state, std::string_view reason, double time_s) override;
  void SetImage(std::string_view name, const SceneImage& image) override;

  std::map<std::string, Rigid3, std::less<>> transforms;
  std::map<std::string, double, std::less<>> scalars;
  std::map<std::string, Image, std::less<>> images;
  std::vector<State> states;
};

}  // namespace emtrust::testing
