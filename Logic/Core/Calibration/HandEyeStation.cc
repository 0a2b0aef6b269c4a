#include "Core/Calibration/HandEyeStation.h"

#include <string>

namespace emtrust {
namespace {

Rigid3 Checked(const Rigid3& pose, std::size_t index, std::size_t count, const char* field,
               const RigidTolerance& tolerance) {
  const std::string source = "hand-eye station " + std::to_string(index + 1) + " of " +
                             std::to_string(count) + ": " + field;
  return MakeRigid(pose.matrix(), source, tolerance);
}

}  // namespace

std::vector<HandEyeStation> CheckedStations(const std::vector<HandEyeStation>& stations,
                                            const RigidTolerance& tolerance) {
  std::vector<HandEyeStation> checked;
  checked.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const HandEyeStation& s = stations[i];
    checked.push_back(
        {Checked(s.shaftBodyToTracker, i, stations.size(), "shaftBodyToTracker", tolerance),
         Checked(s.emBodyToTracker, i, stations.size(), "emBodyToTracker", tolerance),
         Checked(s.shaftToEmTracker, i, stations.size(), "shaftToEmTracker", tolerance)});
  }
  return checked;
}

}  // namespace emtrust
