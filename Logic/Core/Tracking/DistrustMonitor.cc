#include "Core/Tracking/DistrustMonitor.h"

#include <cstdio>

namespace emtrust {

const char* ToString(TrustState state) {
  switch (state) {
    case TrustState::kOk:
      return "OK";
    case TrustState::kDistorted:
      return "DISTORTED";
    case TrustState::kCorrected:
      return "CORRECTED";
    case TrustState::kUnknown:
      return "UNKNOWN";
  }
  return "UNKNOWN";
}

DistrustMonitor::DistrustMonitor(const DistrustSettings& settings, std::size_t historyLength)
    : settings_(settings),
      shaftBodyToTracker_(historyLength, settings.opticalTimeOffset_s),
      emBodyToTracker_(historyLength, settings.opticalTimeOffset_s) {}

bool DistrustMonitor::AddShaftBodyToTracker(double time_s, const Rigid3& pose,
                                            TransformStatus status) {
  return shaftBodyToTracker_.Add(time_s, pose, status);
}

bool DistrustMonitor::AddEmBodyToTracker(double time_s, const Rigid3& pose,
                                         TransformStatus status) {
  return emBodyToTracker_.Add(time_s, pose, status);
}

bool DistrustMonitor::LookUp(const PoseTrack& track, const char* name, double time_s, Rigid3* pose,
                             char* reason) const {
  const AlignedPose aligned = track.At(time_s, settings_.maxPoseGap_s);
  if (aligned.ok()) {
    *pose = aligned.pose;
    return true;
  }
  if (reason == nullptr) return false;
  constexpr std::size_t kSize = sizeof(SampleResult::reason);
  switch (aligned.status) {
    case AlignStatus::kNoData:
      std::snprintf(reason, kSize, "%s not received yet", name);
      break;
    case AlignStatus::kInvalid:
      std::snprintf(reason, kSize, "%s is %s", name,
                    std::string_view(ToString(aligned.sampleStatus)).data());
      break;
    default:
      std::snprintf(reason, kSize, "%s is %.3f s from the EM sample (limit %.3f s)", name,
                    aligned.gap_s, settings_.maxPoseGap_s);
      break;
  }
  return false;
}

void DistrustMonitor::Evaluate(double time_s, const Rigid3& shaftToEmTracker,
                               TransformStatus shaftStatus, const Rigid3* tipToEmTracker,
                               TransformStatus tipStatus, SampleResult* result) const {
  result->time_s = time_s;
  result->state = TrustState::kUnknown;
  result->reason[0] = '\0';
  result->hasTip = false;
  result->hasModel = false;
  if (!IsValid(shaftStatus)) {
    std::snprintf(result->reason, sizeof result->reason, "ShaftToEmTracker is %s",
                  std::string_view(ToString(shaftStatus)).data());
    return;
  }
  Rigid3 shaftBodyToTracker;
  Rigid3 emBodyToTracker;
  const bool shaftBodyKnown = LookUp(shaftBodyToTracker_, "ShaftBodyToTracker", time_s,
                                     &shaftBodyToTracker, result->reason);
  // When both are missing, the reason stays the shaft body's.
  if (!LookUp(emBodyToTracker_, "EmBodyToTracker", time_s, &emBodyToTracker,
              shaftBodyKnown ? result->reason : nullptr)) {
    return;
  }
  const Rigid3 emTrackerToTracker = emBodyToTracker * settings_.emTrackerToEmBody;
  result->shaftToTracker = emTrackerToTracker * shaftToEmTracker;
  if (tipToEmTracker != nullptr && IsValid(tipStatus)) {
    result->hasTip = true;
    result->tipToTracker = emTrackerToTracker * *tipToEmTracker;
    result->tipRedundToTracker = result->tipToTracker;
  }
  // Without the shaft body the sample stays UNKNOWN, but its raw tip is known: a host may show
  // it, marked as not verified.
  if (!shaftBodyKnown) return;
  result->shaftCalibratedToTracker = shaftBodyToTracker * settings_.shaftToShaftBody;
  // eq. 1 written with the two Shaft-to-Tracker chains: T_δ = (EM chain)⁻¹ · (optical chain).
  result->distrust =
      DistrustOfLoop(result->shaftToTracker.inverse() * result->shaftCalibratedToTracker,
                     settings_.rotationWeight_mmPerDeg);
  result->state =
      result->distrust.value > settings_.threshold ? TrustState::kDistorted : TrustState::kOk;
  if (result->hasTip) {
    result->tipRedundToTracker =
        CorrectTipByRedundancy(result->shaftCalibratedToTracker, result->shaftToTracker,
                               result->tipToTracker, settings_.redundancyMethod);
  }
}

}  // namespace emtrust
