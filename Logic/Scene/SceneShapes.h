#pragma once

#include <array>
#include <optional>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// The geometry a 3D view of the scene draws, computed here so that a view only turns it into
// props (Widgets/Views). Millimetres; "ToTracker" poses as the scene model composes them.

// The upstream and calibration nodes a view composes beyond the pipeline's outputs (outputs::,
// Pipeline/OnlinePipeline.h): SceneModel::NodeToTracker of the calibration's CameraToLapBody is
// the camera in the tracker frame, of EmTrackerToEmBody the field generator.
namespace scene_nodes {
inline constexpr const char* kLapBodyToTracker = "LapBodyToTracker";
inline constexpr const char* kCameraToLapBody = "CameraToLapBody";
inline constexpr const char* kEmTrackerToEmBody = "EmTrackerToEmBody";
}  // namespace scene_nodes

// The laparoscopic ultrasound transducer as drawn: its size and where its axis runs in the two
// EM sensors' frames. The defaults are the simulator's transducer
// (PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml: both sensors on the surface of a
// 10 mm shaft, 5.85 mm off the axis, the axis along their z); a calibration's tip axis (b, d)
// replaces tipAxisBase_mm and tipAxisDirection.
struct TransducerShape {
  double diameter_mm = 10.0;
  double shaftLength_mm = 300.0;  // the rigid shaft drawn behind the shaft sensor
  double tipLength_mm = 55.0;     // the rigid tip drawn beyond b, the array's length
  Eigen::Vector3d shaftAxisPoint_mm{5.85, 0.0, 0.0};  // Shaft coordinates, beside the sensor
  Eigen::Vector3d shaftAxisDirection{0.0, 0.0, 1.0};  // Shaft coordinates, towards the tip
  Eigen::Vector3d tipAxisBase_mm{5.85, 0.0, 0.0};     // b: Tip coordinates
  Eigen::Vector3d tipAxisDirection{0.0, 0.0, 1.0};    // d: Tip coordinates, towards the end
};

// The transducer's centre line in the tracker frame, from the shaft's far end to the tip's end:
// the rigid shaft ending beside the shaft sensor, the flexible section bent from there to the
// tip axis's base b, leaving the shaft along its axis and arriving along the tip's axis (a cubic
// Hermite curve: smooth, and straight when the tip is), then the rigid tip. The number of
// points is fixed, so a view keeps one mesh for it.
struct TransducerLine {
  static constexpr int kBendSegments = 16;
  static constexpr int kPoints = kBendSegments + 3;   // shaft start, bend, tip end
  static constexpr int kShaftEnd = 1;                 // index of the first point of the bend
  static constexpr int kTipBase = kBendSegments + 1;  // b, the last point of the bend
  std::array<Eigen::Vector3d, kPoints> points;
};
TransducerLine TransducerCentreLine(const TransducerShape& shape, const Rigid3& shaftToTracker,
                                    const Rigid3& tipToTracker);

// The surface of a tube of `radius_mm` around a polyline: `sides` points on a ring round each
// centre-line point (ring k's points at k·sides ...), with their outward unit normals. Rings are
// perpendicular to the line's mean direction at each point and turned along the line with the
// least twist (parallel transport), so that the quads between them do not shear. Writes into
// the vectors, which keep their storage from call to call.
void TubeSurface(const Eigen::Vector3d* centre, int count, double radius_mm, int sides,
                 std::vector<Eigen::Vector3d>* points, std::vector<Eigen::Vector3d>* normals);

// A camera's view pyramid: the camera centre and the rays through the image's four corners
// (top-left, top-right, bottom-right, bottom-left, as the image is seen) out to `depth_mm`
// along the optical axis, in Camera coordinates (OpenCV axes). The corners are those of the
// image's outer pixel edges, undistorted through the lens, so the pyramid bounds what the
// camera sees. Without a camera, a nominal laparoscope: 70° horizontally, 720 × 576, no lens
// distortion.
struct Frustum {
  Eigen::Vector3d apex_mm = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 4> corners_mm;
};
Frustum CameraFrustum(const CameraModel* camera, double depth_mm);
// How far the view pyramid is drawn: a laparoscope works 50–100 mm from the tissue.
inline constexpr double kFrustumDepth_mm = 100.0;
CameraModel NominalLaparoscope();

// Where a 3D view looks from after a reset, before it frames the scene.
//  - With a placed B-scan: at its face, from the side the laparoscope sees it from, upright as
//    the scanner shows it (its rows going down the screen), turned 20° along its columns so
//    that the transducer and the plane read as bodies, not as a flat picture.
//  - Else, with the laparoscope: over its shoulder (behind its camera, up and to the left in its
//    image), showing the scene as the video does with the telescope off the centre.
//  - Else nothing: the view keeps its direction.
struct ViewDirection {
  Eigen::Vector3d forward;  // unit, from the eye into the scene
  Eigen::Vector3d up;       // unit, perpendicular to forward
};
std::optional<ViewDirection> OverviewDirection(const std::optional<Rigid3>& imageToTracker,
                                               const std::optional<Rigid3>& cameraToTracker);

// An axis-aligned box in some frame.
struct Box {
  Eigen::Vector3d min_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_mm = Eigen::Vector3d::Zero();
};
// A planar EM field generator in its EmTracker frame: 200 × 200 × 70 mm, its face at x = 0
// towards the working volume (x 200–360 mm, ARCHITECTURE and Simulation/World).
Box FieldGeneratorBox();

// The B-scan's rectangle in its image frame: pixel (i, j) is centred at (i·sx, j·sy), so the
// picture's outer edges are half a pixel beyond the first and last centres.
Box ImageRectangle(int width_px, int height_px, const Eigen::Vector3d& spacing_mm);

// The outline of a rectangle in its plane (z = 0) as line segments, end points in pairs: its
// four edges, or for a dashed outline (UNKNOWN's: shown, not verified) dashes of `dash_mm`
// with gaps of the same length, each edge starting and ending with a dash.
std::vector<Eigen::Vector3d> OutlineSegments(const Box& rectangle, bool dashed, double dash_mm);

}  // namespace emtrust
