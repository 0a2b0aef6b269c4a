#include "Simulation/Live/WorldImaging.h"

#include "Simulation/Live/OverlayPhantom.h"

namespace emtrust::world {
namespace {

// The rigid tip seen from the bending section's end on: the 41 mm of the B-scan's aperture plus
// the cap, as the LAP8-4's tip is long.
constexpr double kRigidTipLength_mm = 52.0;

BScanGeometry BScanOf(const UltrasoundGeometry& us) {
  return BScanGeometry{us.width_px, us.height_px, us.pixelSpacing_mm.x(), us.pixelSpacing_mm.y()};
}

CameraModel CameraOf(const LaparoscopeGeometry& lap, const std::optional<VideoSize>& video) {
  const CameraModel camera(lap.width_px, lap.height_px, lap.focalLength_px.x(),
                           lap.focalLength_px.y(), lap.principalPoint_px.x(),
                           lap.principalPoint_px.y(),
                           LensDistortion{lap.distortion[0], lap.distortion[1], lap.distortion[2],
                                          lap.distortion[3], lap.distortion[4]});
  return video ? camera.Scaled(video->width_px, video->height_px) : camera;
}

UltrasoundPhantom PhantomOf(const World& world) {
  UltrasoundPhantom phantom = world.PhantomInEmTracker();
  if (phantom.planes.empty() && phantom.wires.empty() && phantom.targets.empty()) {
    phantom = OverlayPhantom(world);
  }
  return phantom;
}

ToolCylinder Pencil() {
  ToolCylinder pencil;
  pencil.base_mm = Eigen::Vector3d(-75.0, 50.0, 100.0);
  const Eigen::Vector3d end_mm(-12.0, 12.0, 85.0);
  pencil.direction = (end_mm - pencil.base_mm).normalized();
  pencil.length_mm = (end_mm - pencil.base_mm).norm();
  pencil.diameter_mm = 7.0;
  pencil.material = ToolMaterial::Pencil();
  return pencil;
}

}  // namespace

WorldImaging::WorldImaging(const World& world, std::uint64_t seed, std::optional<VideoSize> video)
    : imageToTipRigid_(world.config().ultrasound.imageToTipRigid),
      tipAxis_(TrueTipAxis(world.config().transducer)),
      ultrasound_(BScanOf(world.config().ultrasound), PhantomOf(world), std::uint32_t(seed)),
      laparoscope_(CameraOf(world.config().laparoscope, video), std::uint32_t(seed) + 1u) {
  const Eigen::Vector3d bendEndInTip =
      world.config().transducer.tipToBendEnd.inverse().translation();
  tipToBendEnd_mm_ = tipAxis_.direction.dot(bendEndInTip);
}

Rigid3 WorldImaging::ImageToEmTracker(const WorldTruth& truth) const {
  return truth.tipToEmTracker * imageToTipRigid_;
}

void WorldImaging::RenderBScan(const WorldTruth& truth, Gray8Image& out) const {
  ultrasound_.Render(ImageToEmTracker(truth), out);
}

BScanTruth WorldImaging::BScanTruthAt(const WorldTruth& truth) const {
  return ultrasound_.Truth(ImageToEmTracker(truth));
}

LaparoscopeScene WorldImaging::VideoSceneAt(const WorldTruth& truth) const {
  const Rigid3 trackerToCamera = truth.cameraToTracker.inverse();
  const Rigid3 tipToCamera = trackerToCamera * truth.tipToTracker;
  LaparoscopeScene scene;
  ToolCylinder tip;
  tip.base_mm = tipToCamera * (tipAxis_.base_mm + tipToBendEnd_mm_ * tipAxis_.direction);
  tip.direction = tipToCamera.linear() * tipAxis_.direction;
  tip.length_mm = kRigidTipLength_mm;
  scene.tip = tip;
  // The tip body's reference marker sits at its origin (the paper's "centered in one of the
  // markers"); the rest of the body is not drawn.
  scene.marker = MarkerSphere{trackerToCamera * truth.tipBodyToTracker.translation()};
  if (truth.rodsInTracker.empty()) {
    scene.distractor = Pencil();
    return scene;
  }
  const Rod& rod = truth.rodsInTracker.front();
  ToolCylinder steel;
  steel.base_mm = trackerToCamera * rod.start_mm;
  const Eigen::Vector3d end_mm = trackerToCamera * rod.end_mm;
  steel.direction = (end_mm - steel.base_mm).normalized();
  steel.length_mm = (end_mm - steel.base_mm).norm();
  steel.diameter_mm = rod.diameter_mm;
  scene.distractor = steel;
  return scene;
}

LaparoscopeFrameInfo WorldImaging::RenderVideo(const WorldTruth& truth, Rgb8Image& out) const {
  return laparoscope_.Render(VideoSceneAt(truth), out);
}

}  // namespace emtrust::world
