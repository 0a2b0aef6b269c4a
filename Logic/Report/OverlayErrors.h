#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "Core/Geometry/RigidTransform.h"
#include "Vision/CameraModel.h"

namespace emtrust {

// The overlay errors of the paper's Table 3 (section "Overlay", eq. 10–11): how far, in
// millimetres in the image plane, each estimator's projection of the tip body's reference marker
// lies from the marker's position in the laparoscope image.
//
// Per frame, m_C = CameraToTracker⁻¹ · m_OT (eq. 10: CameraToTracker is C_T_LapB · LapB_T_OT
// inverted), d = ‖m_C‖; the pinhole projection of m_C lies d̂x, d̂y pixels from the principal
// point, and d̂ = ‖(d̂x, d̂y, f̂)‖ with f̂ = (fx + fy) / 2 (eq. 11). d / d̂ is the millimetres per
// pixel at the marker: for fx = fy it is Z / f, the scale of the plane through the marker
// perpendicular to the optical axis, whatever the marker's place in the image. An estimator's
// error is the pixel distance between its projection and the marker's image position times d / d̂.
// All pixels are undistorted (the pinhole of fx, fy, cx, cy; the camera's lens distortion is not
// applied), as CameraModel::UndistortedPixel gives them and MarkerSegmenter reports them.

// The laparoscope-to-marker distances the paper accepted (5 to 20 cm).
struct OverlayDistanceRange {
  double min_mm = 50.0;
  double max_mm = 200.0;
};

// Whether a frame counts, and why not.
enum class OverlayFrameStatus {
  kAccepted,
  kBehindCamera,  // m_C has Z ≤ 0
  kOutOfView,     // m_OT projects outside the image (through the lens model)
  kTooNear,       // d < min_mm
  kTooFar,        // d > max_mm
};
// "accepted", "behind camera", "out of view", "too near", "too far".
const char* OverlayFrameStatusName(OverlayFrameStatus status);

// Where the marker's image position came from.
enum class MarkerImageSource {
  kSegmented,  // found in the frame (MarkerSegmenter)
  kProjected,  // the projection of m_OT, where segmentation found no marker
};
// "segmented", "projected".
const char* MarkerImageSourceName(MarkerImageSource source);

// One laparoscope frame's input, all in Tracker coordinates (the optical tracker, mm).
struct OverlayFrame {
  Rigid3 cameraToTracker = Rigid3::Identity();
  Eigen::Vector3d markerInTracker_mm = Eigen::Vector3d::Zero();  // m_OT: TipBodyToTracker's origin
  std::optional<PixelPoint> segmentedMarker;  // undistorted pixels; nullopt: not segmented
  // The marker as each estimator places it (TipToTracker · TipToTipBody⁻¹ applied to the
  // origin), in the order of OverlayErrorTable's estimators. "ProjectedOT" is m_OT itself.
  std::vector<Eigen::Vector3d> estimatesInTracker_mm;
};

// Eq. 10–11 at one frame.
struct OverlayScale {
  Eigen::Vector3d markerInCamera_mm = Eigen::Vector3d::Zero();  // m_C
  double distance_mm = 0.0;                                     // d = ‖m_C‖
  double distance_px = 0.0;                                     // d̂
  double mmPerPixel() const { return distance_mm / distance_px; }
};

// One frame's result. error_mm has one entry per estimate, NaN for a frame not accepted and for
// an estimate behind the camera (no projection).
struct OverlayFrameErrors {
  OverlayFrameStatus status = OverlayFrameStatus::kBehindCamera;
  OverlayScale scale;
  MarkerImageSource markerSource = MarkerImageSource::kProjected;
  PixelPoint markerImage;  // undistorted pixels
  std::vector<double> error_mm;
};

// Eq. 10–11: nullopt when m_OT is not in front of the camera.
std::optional<OverlayScale> OverlayScaleAt(const CameraModel& camera, const Rigid3& cameraToTracker,
                                           const Eigen::Vector3d& markerInTracker_mm);

// The frame's status, scale and errors into `out` (its vector is reused: no allocation once it
// has held as many estimates).
void ComputeOverlayErrors(const CameraModel& camera, const OverlayFrame& frame,
                          const OverlayDistanceRange& range, OverlayFrameErrors* out);

// Min, mean, SD, RMS and max of one estimator's errors in one group. SD is the population's
// (divided by n), as RMS² = mean² + SD² holds for it (and for the paper's Table 3).
class OverlayStatistics {
 public:
  void Add(double error_mm);

  long long samples() const { return samples_; }
  // NaN while there are no samples.
  double min_mm() const;
  double max_mm() const;
  double mean_mm() const;
  double sd_mm() const;
  double rms_mm() const;

 private:
  long long samples_ = 0;
  double min_mm_ = 0.0;
  double max_mm_ = 0.0;
  double mean_mm_ = 0.0;      // Welford's running mean
  double squares_mm2_ = 0.0;  // Welford's sum of squared deviations
  double sumOfSquares_mm2_ = 0.0;
};

// Table 3: statistics per group ("Undistorted", "Distorted", as the caller chooses) and
// estimator, both fixed at construction, so that adding frames allocates nothing.
//
//   OverlayErrorTable table({"Undistorted", "Distorted"},
//                           {"ProjectedOT", "ProjectedEMT", "RedundancyCorrection",
//                            "VisionCorrection"});
//   OverlayFrameErrors errors;
//   for (...) {
//     ComputeOverlayErrors(camera, frame, {}, &errors);  // frame.estimatesInTracker_mm: 4
//     table.Add(distorted ? 1 : 0, errors);
//   }
//   summary["Overlay"] = table.ToJson();
//   WriteOverlayCsv(table, folder / "overlay.csv");
class OverlayErrorTable {
 public:
  // Throws InputError for an empty list, a repeated name or one that is empty or holds a comma,
  // a quote or a line break (names are CSV cells as they are).
  OverlayErrorTable(std::vector<std::string> groups, std::vector<std::string> estimators);

  const std::vector<std::string>& groups() const { return groups_; }
  const std::vector<std::string>& estimators() const { return estimators_; }
  // Index of a name; nullopt when absent.
  std::optional<int> GroupIndex(std::string_view group) const;
  std::optional<int> EstimatorIndex(std::string_view estimator) const;

  // One error (ignored when not finite).
  void Add(int group, int estimator, double error_mm);
  // One frame's errors, when accepted; throws InputError when it holds another number of
  // estimates than the table has estimators.
  void Add(int group, const OverlayFrameErrors& frame);

  const OverlayStatistics& At(int group, int estimator) const;

  // {"Undistorted": {"ProjectedOT": {"Samples": n, "Min": x, "Mean": x, "SD": x, "RMS": x,
  // "Max": x}, ...}, "Distorted": {...}} in millimetres; null figures where there are no samples.
  nlohmann::json ToJson() const;

 private:
  std::vector<std::string> groups_;
  std::vector<std::string> estimators_;
  std::vector<OverlayStatistics> statistics_;  // group-major
};

// The same table as CSV: a header Group,Estimator,Samples,Min_mm,Mean_mm,SD_mm,RMS_mm,Max_mm and
// one row per group × estimator (empty cells where there are no samples). Throws InputError
// naming the path when it cannot be written.
void WriteOverlayCsv(const OverlayErrorTable& table, const std::string& path);

}  // namespace emtrust
