#pragma once

#include <cstdint>
#include <optional>

#include "Simulation/Render/LaparoscopeRenderer.h"
#include "Simulation/Render/UltrasoundRenderer.h"
#include "Simulation/World/World.h"

namespace emtrust::world {

// A video size other than the configured camera's (the same lens, resampled).
struct VideoSize {
  int width_px = 720;
  int height_px = 576;
};

// The world's two imaging devices: B-scans of the scenario's phantom (or, when it scripts none,
// of OverlayPhantom) from the true tip pose, and laparoscope frames of the true tip seen by the
// true camera with a distractor instrument beside it. Renders from the truth query only, so a
// frame shows where things are, whatever the trackers report. Building one costs tens of
// milliseconds (the renderers' tables); rendering is const.
class WorldImaging {
 public:
  WorldImaging(const World& world, std::uint64_t seed, std::optional<VideoSize> video = {});

  // The B-scan at `truth`: pixel frame Image (BScanGeometry), 8-bit grey.
  void RenderBScan(const WorldTruth& truth, Gray8Image& out) const;
  // Where the phantom's structures appear in that B-scan.
  BScanTruth BScanTruthAt(const WorldTruth& truth) const;

  // The laparoscope frame at `truth`, 8-bit RGB.
  LaparoscopeFrameInfo RenderVideo(const WorldTruth& truth, Rgb8Image& out) const;
  // What it shows, in the Camera frame: the rigid tip as a cylinder, the tip body's reference
  // marker (a passive sphere at TipBody's origin), and the rod when the scene has one, else a
  // pencil coming in from the lower left (an instrument through a second trocar, kept in view so
  // that every frame has a distractor).
  LaparoscopeScene VideoSceneAt(const WorldTruth& truth) const;

  const UltrasoundPhantom& phantomInEmTracker() const { return ultrasound_.phantom(); }
  const CameraModel& camera() const { return laparoscope_.camera(); }

 private:
  Rigid3 ImageToEmTracker(const WorldTruth& truth) const;

  Rigid3 imageToTipRigid_;
  TipAxis tipAxis_;
  double tipToBendEnd_mm_;
  UltrasoundRenderer ultrasound_;
  LaparoscopeRenderer laparoscope_;
};

}  // namespace emtrust::world
