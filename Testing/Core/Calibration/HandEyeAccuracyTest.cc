#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <opencv2/calib3d.hpp>

#include "Support/HandEyeAccuracy.h"
#include "Support/PoseMatchers.h"
#include "Support/SyntheticSetup.h"

namespace emtrust::testing {
namespace {

// Noise-free stations tell whether the OpenCV conventions are mapped right: every method must
// then return the true X, except where the method itself breaks down (TSAI and DANIILIDIS once
// relative rotations reach ~180°, HORAUD at full range; see the accuracy table).
void ExpectOpenCvRecoversX(double maxRotation_rad, const std::vector<HandEyeMethod>& methods) {
  for (int seed = 1; seed <= 10; ++seed) {
    Random random(seed);
    const SyntheticSetup setup = SyntheticSetup::Make(random);
    const auto stations = setup.Stations(random, 20, maxRotation_rad, true);
    for (HandEyeMethod method : methods) {
      EXPECT_TRUE(
          PosesNear(EstimateShaftToShaftBody(method, stations), setup.shaftToShaftBody, 1e-9, 1e-9))
          << NameOf(method) << " seed " << seed;
    }
    Rigid3 x, y;
    OpenCvRobotWorldHandEye(stations, &x, &y);
    EXPECT_TRUE(PosesNear(y, setup.emTrackerToEmBody, 1e-9, 1e-9)) << "SHAH Y, seed " << seed;
  }
}

TEST(OpenCvBaselineTest, EveryMethodRecoversXFromNoiseFreeStationsWithin60Degrees) {
  ExpectOpenCvRecoversX(RadFromDeg(60.0),
                        {HandEyeMethod::kOpenCvTsai, HandEyeMethod::kOpenCvPark,
                         HandEyeMethod::kOpenCvHoraud, HandEyeMethod::kOpenCvAndreff,
                         HandEyeMethod::kOpenCvDaniilidis, HandEyeMethod::kOpenCvShah});
}

TEST(OpenCvBaselineTest, ParkAndreffAndShahRecoverXFromNoiseFreeStationsAtFullRange) {
  ExpectOpenCvRecoversX(
      kPi, {HandEyeMethod::kOpenCvPark, HandEyeMethod::kOpenCvAndreff, HandEyeMethod::kOpenCvShah});
}

const MethodAccuracy& AccuracyOf(const std::vector<MethodAccuracy>& accuracies,
                                 HandEyeMethod method) {
  return *std::find_if(accuracies.begin(), accuracies.end(),
                       [method](const MethodAccuracy& a) { return a.method == method; });
}

double BestOpenCvRotation_deg(const std::vector<MethodAccuracy>& accuracies) {
  double best = std::numeric_limits<double>::infinity();
  for (const MethodAccuracy& a : accuracies) {
    if (IsOpenCv(a.method)) best = std::min(best, a.medianRotation_deg);
  }
  return best;
}

struct StudyResult {
  std::vector<MethodAccuracy> accuracies;
  MethodAccuracy movingBound, staticBound;
};

StudyResult RunAndPrint(double maxRotation_rad) {
  AccuracyStudy study;
  study.maxRotation_rad = maxRotation_rad;
  StudyResult result{RunAccuracyStudy(study, AllHandEyeMethods()),
                     CramerRaoBound(study, TransmitterModel::kMoving),
                     CramerRaoBound(study, TransmitterModel::kStatic)};
  std::vector<MethodAccuracy> table = result.accuracies;
  table.push_back(result.movingBound);
  table.push_back(result.staticBound);
  std::cout << FormatAccuracyTable(study, table);
  const MethodAccuracy& best = BestOpenCv(result.accuracies);
  for (HandEyeMethod method : {HandEyeMethod::kEmTrustStatic, HandEyeMethod::kEmTrust}) {
    const MethodAccuracy& ours = AccuracyOf(result.accuracies, method);
    std::cout << ours.name << " / best OpenCV (" << best.name
              << ") median translation: " << ours.medianTranslation_mm / best.medianTranslation_mm
              << "\n";
  }
  return result;
}

// 200 trials of 20 stations with the paper's noise and a static transmitter. The issue asked
// for a median X translation error of at most 0.85× (±60°) and 0.95× (full range) the best
// OpenCV method's (SHAH). At full range the static model reaches it (0.88×). At ±60° no unbiased
// estimator can: the static Cramér–Rao bound of these very trials is 0.678 mm against SHAH's
// 0.756 mm, 0.90×, and ours (0.689 mm, 0.91×) is within 2% of it. What is required, each with a
// margin of a few per cent over what is achieved: never NaN; X translation within 5% of the
// static bound and at most `maxRatioToOpenCv` the best OpenCV method; better than our own moving
// model by 3% and more; the static bound below the moving one (the EmBody noise taken out of the
// loops must show); X rotation within 5% of the static bound and at most
// `maxRotationRatioToOpenCv` the best OpenCV rotation.
void ExpectEfficient(double maxRotation_rad, double maxRatioToOpenCv,
                     double maxRotationRatioToOpenCv) {
  const StudyResult result = RunAndPrint(maxRotation_rad);
  const MethodAccuracy& ours = AccuracyOf(result.accuracies, HandEyeMethod::kEmTrustStatic);
  const MethodAccuracy& moving = AccuracyOf(result.accuracies, HandEyeMethod::kEmTrust);
  const MethodAccuracy& best = BestOpenCv(result.accuracies);
  EXPECT_EQ(ours.nanCount, 0);
  EXPECT_LE(ours.medianTranslation_mm, 1.05 * result.staticBound.medianTranslation_mm);
  EXPECT_LE(ours.medianTranslation_mm, maxRatioToOpenCv * best.medianTranslation_mm);
  EXPECT_LE(ours.medianTranslation_mm, 0.97 * moving.medianTranslation_mm);
  EXPECT_LE(result.staticBound.medianTranslation_mm,
            0.95 * result.movingBound.medianTranslation_mm);
  EXPECT_LE(ours.medianRotation_deg, 1.05 * result.staticBound.medianRotation_deg);
  EXPECT_LE(ours.medianRotation_deg,
            maxRotationRatioToOpenCv * BestOpenCvRotation_deg(result.accuracies));
}

TEST(HandEyeAccuracyTest, StaticTransmitterNearTheBoundAndBeatsOpenCvAt60Degrees) {
  ExpectEfficient(RadFromDeg(60.0), 0.94, 0.78);
}

TEST(HandEyeAccuracyTest, StaticTransmitterNearTheBoundAndBeatsOpenCvAtFullRange) {
  ExpectEfficient(kPi, 0.92, 1.0);
}

}  // namespace
}  // namespace emtrust::testing
