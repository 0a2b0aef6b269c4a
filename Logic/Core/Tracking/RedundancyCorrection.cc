#include "Core/Tracking/RedundancyCorrection.h"

#include <cstring>

namespace emtrust {

bool ParseRedundancyMethod(const char* text, RedundancyMethod* method) {
  if (std::strcmp(text, "Paper") == 0) {
    *method = RedundancyMethod::kPaper;
  } else if (std::strcmp(text, "Rigid") == 0) {
    *method = RedundancyMethod::kRigid;
  } else {
    return false;
  }
  return true;
}

const char* ToString(RedundancyMethod method) {
  return method == RedundancyMethod::kPaper ? "Paper" : "Rigid";
}

Rigid3 CorrectTipByRedundancy(const Rigid3& shaftCalibrated, const Rigid3& shaftMeasured,
                              const Rigid3& tipMeasured, RedundancyMethod method) {
  if (method == RedundancyMethod::kRigid) {
    return shaftCalibrated * shaftMeasured.inverse() * tipMeasured;
  }
  Rigid3 corrected = Rigid3::Identity();
  corrected.linear() =
      shaftMeasured.linear().transpose() * shaftCalibrated.linear() * tipMeasured.linear();
  corrected.translation() =
      -shaftMeasured.translation() + shaftCalibrated.translation() + tipMeasured.translation();
  return corrected;
}

}  // namespace emtrust
