#include "Support/HandEyeAccuracy.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <sstream>

#include "Core/Calibration/HandEyeCalibration.h"
#include "Core/Calibration/HandEyeClosedForm.h"
#include "Core/Calibration/HandEyeLoopNoise.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Rigid3 NaNPose() {
  Rigid3 pose;
  pose.matrix().setConstant(kNaN);
  return pose;
}

cv::Mat RotationMat(const Rigid3& pose) {
  cv::Mat r;
  cv::eigen2cv(Eigen::Matrix3d(pose.linear()), r);
  return r;
}

cv::Mat TranslationMat(const Rigid3& pose) {
  cv::Mat t;
  cv::eigen2cv(Eigen::Vector3d(pose.translation()), t);
  return t;
}

Rigid3 PoseOf(const cv::Mat& rotation, const cv::Mat& translation) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  cv::cv2eigen(rotation, r);
  cv::cv2eigen(translation, t);
  Rigid3 pose = Rigid3::Identity();
  pose.linear() = r;
  pose.translation() = t;
  return pose;
}

// Sorted ascending with NaN as +∞; the nearest-rank percentile.
double Percentile(std::vector<double> values, double fraction) {
  for (double& v : values) {
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
  }
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * values.size()));
  return values[std::max<std::size_t>(rank, 1) - 1];
}

double TranslationError_mm(const Rigid3& estimate, const Rigid3& truth) {
  return (estimate.translation() - truth.translation()).norm();
}

double RotationError_deg(const Rigid3& estimate, const Rigid3& truth) {
  return DegFromRad(RotationAngle(Eigen::Matrix3d(estimate.linear().transpose() * truth.linear())));
}

std::vector<HandEyeStation> StudyStations(const AccuracyStudy& study, int trial, bool noiseFree,
                                          SyntheticSetup* setup) {
  Random random(study.seed * 100003u + static_cast<std::uint64_t>(trial));
  *setup = SyntheticSetup::Make(random);
  return setup->Stations(random, study.stations, study.maxRotation_rad, noiseFree);
}

MethodAccuracy Summarise(std::string name, const std::vector<double>& translation_mm,
                         const std::vector<double>& rotation_deg) {
  MethodAccuracy a;
  a.name = std::move(name);
  a.medianTranslation_mm = Percentile(translation_mm, 0.5);
  a.p90Translation_mm = Percentile(translation_mm, 0.9);
  a.medianRotation_deg = Percentile(rotation_deg, 0.5);
  a.p90Rotation_deg = Percentile(rotation_deg, 0.9);
  return a;
}

using Vector18d = Eigen::Matrix<double, 18, 1>;
using Matrix18d = Eigen::Matrix<double, 18, 18>;

// `pose` moved by δ = (δt, δr): translation added, rotation applied on the right (in the frame's
// own axes), so that δt is the translation error and ‖δr‖ the angle, as SyntheticSetup's noise.
Rigid3 Perturbed(const Rigid3& pose, const Vector6d& delta) {
  const double angle = delta.tail<3>().norm();
  Rigid3 moved = pose;
  moved.translation() += delta.head<3>();
  if (angle > 0.0) {
    moved.linear() = pose.linear() * Eigen::AngleAxisd(angle, delta.tail<3>() / angle).matrix();
  }
  return moved;
}

// A true station's loop residual with X, Y and the transmitter body E of the setup moved by
// δ = (δX, δY, δE); E is every station's one EmBodyToTracker (SyntheticSetup's is fixed).
Vector6d PerturbedLoop(HandEyeStation station, const SyntheticSetup& setup,
                       const Vector18d& delta) {
  station.emBodyToTracker = Perturbed(setup.emBodyToTracker, delta.segment<6>(12));
  return LoopResidual(station, Perturbed(setup.shaftToShaftBody, delta.segment<6>(0)),
                      Perturbed(setup.emTrackerToEmBody, delta.segment<6>(6)));
}

// Fisher information of (X, Y, E) from noise-free stations at the truth: Σᵢ Jᵢᵀ Σᵢ⁻¹ Jᵢ over
// the loop residuals (numerical Jacobians). Moving model: Σᵢ is LoopCovariance with every body's
// noise and E is no parameter (its 6 rows and columns are left out by the caller). Static model:
// Σᵢ without the EmBody terms, plus the n measurements E_i of E, each with Jacobian −I and
// covariance diag(σ²_t I, σ²_r I) of the optical noise, adding n · diag(1/σ²_t, 1/σ²_r) to E.
Matrix18d FisherInformation(const std::vector<HandEyeStation>& stations,
                            const SyntheticSetup& setup, bool staticTransmitter) {
  constexpr double kStep = 1e-6;
  const StationNoise noise = staticTransmitter ? WithStaticEmBody(StationNoise{}) : StationNoise{};
  Matrix18d information = Matrix18d::Zero();
  for (const HandEyeStation& station : stations) {
    Eigen::Matrix<double, 6, 18> jacobian;
    for (int k = 0; k < 18; ++k) {
      const Vector18d delta = kStep * Vector18d::Unit(k);
      jacobian.col(k) =
          (PerturbedLoop(station, setup, delta) - PerturbedLoop(station, setup, -delta)) /
          (2.0 * kStep);
    }
    const Matrix6d covariance =
        LoopCovariance(station, setup.shaftToShaftBody, setup.emTrackerToEmBody, noise);
    information += jacobian.transpose() * covariance.inverse() * jacobian;
  }
  if (staticTransmitter) {
    const TrackerNoise emBody = StationNoise{}.emBody;
    const double position = 3.0 / std::pow(emBody.position_mm, 2);
    const double rotation = 3.0 / std::pow(RadFromDeg(emBody.rotation_deg), 2);
    const double n = static_cast<double>(stations.size());
    information.diagonal().segment<3>(12) += Eigen::Vector3d::Constant(n * position);
    information.diagonal().segment<3>(15) += Eigen::Vector3d::Constant(n * rotation);
  }
  return information;
}

// Covariance of X's 6 parameters by the Cramér–Rao bound, from the information of X and Y
// (moving model) or X, Y and E (static model).
Matrix6d CovarianceOfX(const Matrix18d& information, bool staticTransmitter) {
  if (staticTransmitter) return information.inverse().topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 12, 12> xy = information.topLeftCorner<12, 12>();
  return xy.inverse().topLeftCorner<6, 6>();
}

}  // namespace

bool IsOpenCv(HandEyeMethod method) {
  return method != HandEyeMethod::kEmTrust && method != HandEyeMethod::kEmTrustStatic &&
         method != HandEyeMethod::kEmTrustClosedForm;
}

const std::vector<HandEyeMethod>& AllHandEyeMethods() {
  static const std::vector<HandEyeMethod> methods{
      HandEyeMethod::kEmTrustStatic,     HandEyeMethod::kEmTrust,
      HandEyeMethod::kEmTrustClosedForm, HandEyeMethod::kOpenCvTsai,
      HandEyeMethod::kOpenCvPark,        HandEyeMethod::kOpenCvHoraud,
      HandEyeMethod::kOpenCvAndreff,     HandEyeMethod::kOpenCvDaniilidis,
      HandEyeMethod::kOpenCvShah};
  return methods;
}

std::string NameOf(HandEyeMethod method) {
  switch (method) {
    case HandEyeMethod::kEmTrust:
      return "EMTrust refined, moving";
    case HandEyeMethod::kEmTrustStatic:
      return "Ours, static transmitter";
    case HandEyeMethod::kEmTrustClosedForm:
      return "EMTrust closed form";
    case HandEyeMethod::kOpenCvTsai:
      return "OpenCV TSAI";
    case HandEyeMethod::kOpenCvPark:
      return "OpenCV PARK";
    case HandEyeMethod::kOpenCvHoraud:
      return "OpenCV HORAUD";
    case HandEyeMethod::kOpenCvAndreff:
      return "OpenCV ANDREFF";
    case HandEyeMethod::kOpenCvDaniilidis:
      return "OpenCV DANIILIDIS";
    case HandEyeMethod::kOpenCvShah:
      return "OpenCV SHAH (robot-world)";
  }
  return "?";
}

Rigid3 OpenCvHandEye(const std::vector<HandEyeStation>& stations, int cvMethod) {
  std::vector<cv::Mat> rGripperToBase, tGripperToBase, rTargetToCam, tTargetToCam;
  for (const HandEyeStation& station : stations) {
    const Rigid3 gripperToBase = ShaftBodyToEmBody(station);
    const Rigid3 targetToCam = station.shaftToEmTracker.inverse();
    rGripperToBase.push_back(RotationMat(gripperToBase));
    tGripperToBase.push_back(TranslationMat(gripperToBase));
    rTargetToCam.push_back(RotationMat(targetToCam));
    tTargetToCam.push_back(TranslationMat(targetToCam));
  }
  cv::Mat rCamToGripper, tCamToGripper;
  try {
    cv::calibrateHandEye(rGripperToBase, tGripperToBase, rTargetToCam, tTargetToCam, rCamToGripper,
                         tCamToGripper, static_cast<cv::HandEyeCalibrationMethod>(cvMethod));
  } catch (const cv::Exception&) {
    return NaNPose();
  }
  return PoseOf(rCamToGripper, tCamToGripper);
}

void OpenCvRobotWorldHandEye(const std::vector<HandEyeStation>& stations, Rigid3* shaftToShaftBody,
                             Rigid3* emTrackerToEmBody) {
  std::vector<cv::Mat> rWorldToCam, tWorldToCam, rBaseToGripper, tBaseToGripper;
  for (const HandEyeStation& station : stations) {
    const Rigid3 worldToCam = ShaftBodyToEmBody(station);
    rWorldToCam.push_back(RotationMat(worldToCam));
    tWorldToCam.push_back(TranslationMat(worldToCam));
    rBaseToGripper.push_back(RotationMat(station.shaftToEmTracker));
    tBaseToGripper.push_back(TranslationMat(station.shaftToEmTracker));
  }
  cv::Mat rBaseToWorld, tBaseToWorld, rGripperToCam, tGripperToCam;
  try {
    cv::calibrateRobotWorldHandEye(rWorldToCam, tWorldToCam, rBaseToGripper, tBaseToGripper,
                                   rBaseToWorld, tBaseToWorld, rGripperToCam, tGripperToCam,
                                   cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH);
  } catch (const cv::Exception&) {
    *shaftToShaftBody = NaNPose();
    *emTrackerToEmBody = NaNPose();
    return;
  }
  *shaftToShaftBody = PoseOf(rBaseToWorld, tBaseToWorld);
  *emTrackerToEmBody = PoseOf(rGripperToCam, tGripperToCam);
}

Rigid3 EstimateShaftToShaftBody(HandEyeMethod method, const std::vector<HandEyeStation>& stations) {
  switch (method) {
    case HandEyeMethod::kEmTrust: {
      HandEyeOptions moving;
      moving.transmitter = TransmitterModel::kMoving;
      return CalibrateHandEye(stations, moving).shaftToShaftBody;
    }
    case HandEyeMethod::kEmTrustStatic:
      return CalibrateHandEye(stations).shaftToShaftBody;
    case HandEyeMethod::kEmTrustClosedForm:
      return SolveHandEyeClosedForm(stations).shaftToShaftBody;
    case HandEyeMethod::kOpenCvTsai:
      return OpenCvHandEye(stations, cv::CALIB_HAND_EYE_TSAI);
    case HandEyeMethod::kOpenCvPark:
      return OpenCvHandEye(stations, cv::CALIB_HAND_EYE_PARK);
    case HandEyeMethod::kOpenCvHoraud:
      return OpenCvHandEye(stations, cv::CALIB_HAND_EYE_HORAUD);
    case HandEyeMethod::kOpenCvAndreff:
      return OpenCvHandEye(stations, cv::CALIB_HAND_EYE_ANDREFF);
    case HandEyeMethod::kOpenCvDaniilidis:
      return OpenCvHandEye(stations, cv::CALIB_HAND_EYE_DANIILIDIS);
    case HandEyeMethod::kOpenCvShah: {
      Rigid3 x, y;
      OpenCvRobotWorldHandEye(stations, &x, &y);
      return x;
    }
  }
  return NaNPose();
}

std::vector<MethodAccuracy> RunAccuracyStudy(const AccuracyStudy& study,
                                             const std::vector<HandEyeMethod>& methods) {
  std::vector<std::vector<double>> translation_mm(methods.size()), rotation_deg(methods.size());
  std::vector<int> nanCounts(methods.size(), 0);
  for (int trial = 0; trial < study.trials; ++trial) {
    SyntheticSetup setup;
    const auto stations = StudyStations(study, trial, false, &setup);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Rigid3 x = EstimateShaftToShaftBody(methods[m], stations);
      const double t = TranslationError_mm(x, setup.shaftToShaftBody);
      const double r = RotationError_deg(x, setup.shaftToShaftBody);
      if (std::isnan(t) || std::isnan(r)) ++nanCounts[m];
      translation_mm[m].push_back(t);
      rotation_deg[m].push_back(r);
    }
  }
  std::vector<MethodAccuracy> accuracies;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    accuracies.push_back(Summarise(NameOf(methods[m]), translation_mm[m], rotation_deg[m]));
    accuracies.back().method = methods[m];
    accuracies.back().nanCount = nanCounts[m];
  }
  return accuracies;
}

MethodAccuracy CramerRaoBound(const AccuracyStudy& study, TransmitterModel model) {
  constexpr int kSamplesPerTrial = 50;
  const bool staticTransmitter = model == TransmitterModel::kStatic;
  Random sampler(study.seed);
  std::normal_distribution<double> gauss;
  std::vector<double> translation_mm, rotation_deg;
  for (int trial = 0; trial < study.trials; ++trial) {
    SyntheticSetup setup;
    const auto stations = StudyStations(study, trial, true, &setup);
    const Matrix6d covariance =
        CovarianceOfX(FisherInformation(stations, setup, staticTransmitter), staticTransmitter);
    const Matrix6d factor = covariance.llt().matrixL();
    for (int s = 0; s < kSamplesPerTrial; ++s) {
      Vector6d z;
      for (int k = 0; k < 6; ++k) z(k) = gauss(sampler);
      const Vector6d error = factor * z;
      translation_mm.push_back(error.head<3>().norm());
      rotation_deg.push_back(DegFromRad(error.tail<3>().norm()));
    }
  }
  return Summarise(staticTransmitter ? "Cramer-Rao bound, static" : "Cramer-Rao bound, moving",
                   translation_mm, rotation_deg);
}

const MethodAccuracy& BestOpenCv(const std::vector<MethodAccuracy>& accuracies) {
  const MethodAccuracy* best = nullptr;
  for (const MethodAccuracy& a : accuracies) {
    if (IsOpenCv(a.method) &&
        (best == nullptr || a.medianTranslation_mm < best->medianTranslation_mm)) {
      best = &a;
    }
  }
  return *best;
}

std::string FormatAccuracyTable(const AccuracyStudy& study,
                                const std::vector<MethodAccuracy>& accuracies) {
  std::ostringstream text;
  const bool fullRange = study.maxRotation_rad >= kPi;
  text << "X error over " << study.trials << " trials, " << study.stations
       << " stations, rotations " << (fullRange ? "full range" : "±")
       << (fullRange
               ? ""
               : std::to_string(static_cast<int>(std::lround(DegFromRad(study.maxRotation_rad)))) +
                     "°")
       << ", paper noise\n";
  text << std::left << std::setw(28) << "method" << std::right << std::setw(12) << "median mm"
       << std::setw(10) << "p90 mm" << std::setw(12) << "median deg" << std::setw(10) << "p90 deg"
       << std::setw(6) << "NaN"
       << "\n";
  text << std::fixed;
  for (const MethodAccuracy& a : accuracies) {
    text << std::left << std::setw(28) << a.name << std::right << std::setprecision(3)
         << std::setw(12) << a.medianTranslation_mm << std::setw(10) << a.p90Translation_mm
         << std::setw(12) << a.medianRotation_deg << std::setw(10) << a.p90Rotation_deg
         << std::setw(6) << a.nanCount << "\n";
  }
  return text.str();
}

}  // namespace emtrust::testing
