#pragma once

#include "Core/Geometry/RigidTransform.h"

namespace emtrust {

// How the shaft sensor's deviation is carried over to the tip sensor.
enum class RedundancyMethod {
  // Feuerstein et al. 2008, eq. 3 and the second form of eq. 4, as printed:
  //   R_tip,corr = R_shaft,measᵀ · R_shaft,calib · R_tip,meas
  //   t_tip,corr = −t_shaft,meas + t_shaft,calib + t_tip,meas
  // The translation is shifted by the shaft's position error alone, so a rotational error
  // about the shaft sensor is not corrected at the tip's lever arm.
  kPaper,
  // The whole rigid deviation, lever arm included:
  //   TipRedundToTracker = ShaftToTracker(calib) · ShaftToTracker(meas)⁻¹ · TipToTracker(meas)
  // Exact when both sensors see the same rigid distortion.
  kRigid,
};

// Parses "Paper" or "Rigid" (the names used in calibration files and on the command line).
bool ParseRedundancyMethod(const char* text, RedundancyMethod* method);
const char* ToString(RedundancyMethod method);

// The tip pose corrected by the shaft sensor's deviation. All three poses are in Tracker
// coordinates: `shaftCalibrated` through the optical chain (ShaftBodyToTracker · X),
// `shaftMeasured` and `tipMeasured` through the EM chain (EmBodyToTracker · Y · ...ToEmTracker).
Rigid3 CorrectTipByRedundancy(const Rigid3& shaftCalibrated, const Rigid3& shaftMeasured,
                              const Rigid3& tipMeasured, RedundancyMethod method);

}  // namespace emtrust
