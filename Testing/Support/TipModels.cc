#include "Support/TipModels.h"

#include "Core/Tracking/RedundancyCorrection.h"

namespace emtrust::testing {

TipModelFitSettings SampleTipModel(double length_mm, unsigned seed) {
  Random random(seed);
  TipModelFitSettings settings;
  settings.model.bendBaseToShaft.linear() = RandomRotationUpTo(random, RadFromDeg(20.0));
  settings.model.bendBaseToShaft.translation() = Eigen::Vector3d(5.85, 0.4, 10.0);
  settings.model.tipToBendEnd.linear() = RandomRotationUpTo(random, RadFromDeg(30.0));
  settings.model.tipToBendEnd.translation() = Eigen::Vector3d(-5.85, 0.3, 8.0);
  settings.model.length_mm = length_mm;
  settings.minimum = {RadFromDeg(-70.0), RadFromDeg(-70.0)};
  settings.maximum = {RadFromDeg(70.0), RadFromDeg(70.0)};
  return settings;
}

Bending RandomBending(Random& random, double limit_deg) {
  std::uniform_real_distribution<double> uniform(RadFromDeg(-limit_deg), RadFromDeg(limit_deg));
  const double a = uniform(random);
  return {a, uniform(random)};
}

SampleResult TipSample(const Rigid3& shaftOptical, const Rigid3& shaftEm, const Rigid3& tipEm,
                       double time_s) {
  SampleResult sample;
  sample.time_s = time_s;
  sample.state = TrustState::kOk;
  sample.hasTip = true;
  sample.shaftCalibratedToTracker = shaftOptical;
  sample.shaftToTracker = shaftEm;
  sample.tipToTracker = tipEm;
  sample.tipRedundToTracker =
      CorrectTipByRedundancy(shaftOptical, shaftEm, tipEm, RedundancyMethod::kRigid);
  return sample;
}

double ChiSquareAt(const TipModelFitSettings& settings, const Rigid3& shaftToTracker,
                   const Rigid3& tipToTracker, const Bending& bending) {
  TipModelFitSettings still = settings;
  still.maxIterations = 0;
  TipModelFit fit;
  FitTipModel(still, shaftToTracker, tipToTracker, bending, &fit);
  return fit.chiSquare;
}

}  // namespace emtrust::testing
