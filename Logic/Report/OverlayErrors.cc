#include "Report/OverlayErrors.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The undistorted pixel of a Camera-frame point: the pinhole of fx, fy, cx, cy.
std::optional<PixelPoint> PinholePixel(const CameraModel& camera, const Eigen::Vector3d& p_mm) {
  if (!(p_mm.z() > 0.0)) return std::nullopt;
  return camera.UndistortedPixel(NormalisedPoint{p_mm.x() / p_mm.z(), p_mm.y() / p_mm.z()});
}

bool InImage(const CameraModel& camera, const Eigen::Vector3d& p_mm) {
  const std::optional<PixelPoint> pixel = camera.Project(p_mm.x(), p_mm.y(), p_mm.z());
  return pixel && pixel->x_px >= -0.5 && pixel->x_px <= camera.width_px() - 0.5 &&
         pixel->y_px >= -0.5 && pixel->y_px <= camera.height_px() - 0.5;
}

OverlayFrameStatus StatusOf(const CameraModel& camera, const OverlayScale& scale,
                            const OverlayDistanceRange& range) {
  if (!InImage(camera, scale.markerInCamera_mm)) return OverlayFrameStatus::kOutOfView;
  if (scale.distance_mm < range.min_mm) return OverlayFrameStatus::kTooNear;
  if (scale.distance_mm > range.max_mm) return OverlayFrameStatus::kTooFar;
  return OverlayFrameStatus::kAccepted;
}

void CheckUnique(const std::vector<std::string>& names, const char* field) {
  if (names.empty()) throw InputError("overlay error table", field, "at least one name", "none");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty() || names[i].find_first_of(",\"\r\n") != std::string::npos) {
      throw InputError("overlay error table", field,
                       "non-empty names without commas, quotes or line breaks",
                       "\"" + names[i] + "\"");
    }
    if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i) {
      throw InputError("overlay error table", field, "distinct names",
                       "\"" + names[i] + "\" twice");
    }
  }
}

std::optional<int> IndexOf(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

// A figure for JSON: null where undefined.
nlohmann::json Figure(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string Cell(double value) { return std::isfinite(value) ? FormatNumber(value) : ""; }

}  // namespace

const char* OverlayFrameStatusName(OverlayFrameStatus status) {
  switch (status) {
    case OverlayFrameStatus::kAccepted:
      return "accepted";
    case OverlayFrameStatus::kBehindCamera:
      return "behind camera";
    case OverlayFrameStatus::kOutOfView:
      return "out of view";
    case OverlayFrameStatus::kTooNear:
      return "too near";
    case OverlayFrameStatus::kTooFar:
      return "too far";
  }
  return "?";
}

const char* MarkerImageSourceName(MarkerImageSource source) {
  return source == MarkerImageSource::kSegmented ? "segmented" : "projected";
}

std::optional<OverlayScale> OverlayScaleAt(const CameraModel& camera, const Rigid3& cameraToTracker,
                                           const Eigen::Vector3d& markerInTracker_mm) {
  OverlayScale scale;
  scale.markerInCamera_mm = cameraToTracker.inverse() * markerInTracker_mm;  // eq. 10
  const std::optional<PixelPoint> projected = PinholePixel(camera, scale.markerInCamera_mm);
  if (!projected) return std::nullopt;
  scale.distance_mm = scale.markerInCamera_mm.norm();
  const double focal_px = 0.5 * (camera.fx_px() + camera.fy_px());
  scale.distance_px =
      Eigen::Vector3d(projected->x_px - camera.cx_px(), projected->y_px - camera.cy_px(), focal_px)
          .norm();  // eq. 11
  return scale;
}

void ComputeOverlayErrors(const CameraModel& camera, const OverlayFrame& frame,
                          const OverlayDistanceRange& range, OverlayFrameErrors* out) {
  out->error_mm.assign(frame.estimatesInTracker_mm.size(), kNaN);
  const std::optional<OverlayScale> scale =
      OverlayScaleAt(camera, frame.cameraToTracker, frame.markerInTracker_mm);
  if (!scale) {
    out->status = OverlayFrameStatus::kBehindCamera;
    out->scale = OverlayScale{};
    return;
  }
  out->scale = *scale;
  out->markerSource =
      frame.segmentedMarker ? MarkerImageSource::kSegmented : MarkerImageSource::kProjected;
  out->markerImage = frame.segmentedMarker ? *frame.segmentedMarker
                                           : *PinholePixel(camera, scale->markerInCamera_mm);
  out->status = StatusOf(camera, *scale, range);
  if (out->status != OverlayFrameStatus::kAccepted) return;
  const Rigid3 trackerToCamera = frame.cameraToTracker.inverse();
  for (std::size_t i = 0; i < frame.estimatesInTracker_mm.size(); ++i) {
    const std::optional<PixelPoint> pixel =
        PinholePixel(camera, trackerToCamera * frame.estimatesInTracker_mm[i]);
    if (!pixel) continue;
    const double offset_px =
        std::hypot(pixel->x_px - out->markerImage.x_px, pixel->y_px - out->markerImage.y_px);
    out->error_mm[i] = offset_px * scale->mmPerPixel();
  }
}

void OverlayStatistics::Add(double error_mm) {
  ++samples_;
  if (samples_ == 1) {
    min_mm_ = max_mm_ = error_mm;
  } else {
    min_mm_ = std::min(min_mm_, error_mm);
    max_mm_ = std::max(max_mm_, error_mm);
  }
  const double delta = error_mm - mean_mm_;
  mean_mm_ += delta / static_cast<double>(samples_);
  squares_mm2_ += delta * (error_mm - mean_mm_);
  sumOfSquares_mm2_ += error_mm * error_mm;
}

double OverlayStatistics::min_mm() const { return samples_ > 0 ? min_mm_ : kNaN; }
double OverlayStatistics::max_mm() const { return samples_ > 0 ? max_mm_ : kNaN; }
double OverlayStatistics::mean_mm() const { return samples_ > 0 ? mean_mm_ : kNaN; }
double OverlayStatistics::sd_mm() const {
  return samples_ > 0 ? std::sqrt(squares_mm2_ / static_cast<double>(samples_)) : kNaN;
}
double OverlayStatistics::rms_mm() const {
  return samples_ > 0 ? std::sqrt(sumOfSquares_mm2_ / static_cast<double>(samples_)) : kNaN;
}

OverlayErrorTable::OverlayErrorTable(std::vector<std::string> groups,
                                     std::vector<std::string> estimators)
    : groups_(std::move(groups)), estimators_(std::move(estimators)) {
  CheckUnique(groups_, "groups");
  CheckUnique(estimators_, "estimators");
  statistics_.resize(groups_.size() * estimators_.size());
}

std::optional<int> OverlayErrorTable::GroupIndex(std::string_view group) const {
  return IndexOf(groups_, group);
}

std::optional<int> OverlayErrorTable::EstimatorIndex(std::string_view estimator) const {
  return IndexOf(estimators_, estimator);
}

void OverlayErrorTable::Add(int group, int estimator, double error_mm) {
  if (!std::isfinite(error_mm)) return;
  statistics_
      .at(static_cast<std::size_t>(group) * estimators_.size() +
          static_cast<std::size_t>(estimator))
      .Add(error_mm);
}

void OverlayErrorTable::Add(int group, const OverlayFrameErrors& frame) {
  if (frame.error_mm.size() != estimators_.size()) {
    throw InputError("overlay frame", "estimates", std::to_string(estimators_.size()),
                     std::to_string(frame.error_mm.size()));
  }
  if (frame.status != OverlayFrameStatus::kAccepted) return;
  for (std::size_t i = 0; i < frame.error_mm.size(); ++i) {
    Add(group, static_cast<int>(i), frame.error_mm[i]);
  }
}

const OverlayStatistics& OverlayErrorTable::At(int group, int estimator) const {
  return statistics_.at(static_cast<std::size_t>(group) * estimators_.size() +
                        static_cast<std::size_t>(estimator));
}

nlohmann::json OverlayErrorTable::ToJson() const {
  nlohmann::json json = nlohmann::json::object();
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    nlohmann::json& group = json[groups_[g]] = nlohmann::json::object();
    for (std::size_t e = 0; e < estimators_.size(); ++e) {
      const OverlayStatistics& s = At(static_cast<int>(g), static_cast<int>(e));
      group[estimators_[e]] = {{"Samples", s.samples()},      {"Min", Figure(s.min_mm())},
                               {"Mean", Figure(s.mean_mm())}, {"SD", Figure(s.sd_mm())},
                               {"RMS", Figure(s.rms_mm())},   {"Max", Figure(s.max_mm())}};
    }
  }
  return json;
}

void WriteOverlayCsv(const OverlayErrorTable& table, const std::string& path) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "", "a writable CSV file", "cannot create it");
  file << "Group,Estimator,Samples,Min_mm,Mean_mm,SD_mm,RMS_mm,Max_mm\n";
  for (std::size_t g = 0; g < table.groups().size(); ++g) {
    for (std::size_t e = 0; e < table.estimators().size(); ++e) {
      const OverlayStatistics& s = table.At(static_cast<int>(g), static_cast<int>(e));
      file << table.groups()[g] << ',' << table.estimators()[e] << ',' << s.samples() << ','
           << Cell(s.min_mm()) << ',' << Cell(s.mean_mm()) << ',' << Cell(s.sd_mm()) << ','
           << Cell(s.rms_mm()) << ',' << Cell(s.max_mm()) << '\n';
    }
  }
  file.close();
  if (!file) throw InputError(path, "", "a writable CSV file", "writing failed");
}

}  // namespace emtrust
