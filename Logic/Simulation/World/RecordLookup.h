#pragma once

#include <cstddef>

#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {

// The record's tracked poses at any recorded timestamp, as PLUS looks a tool up in its buffer
// (vtkPlusBuffer::INTERPOLATED): between the two neighbouring samples on the tool's own
// recorded times (SLERP for rotation), invalid when a neighbour is invalid or the time lies
// outside the samples. Each tracker keeps a cursor that walks forward, so ask in increasing time
// per tracker for linear cost.
class RecordLookup {
 public:
  explicit RecordLookup(const TrackingRecord& record) : record_(record) {}

  TrackedPose Optical(double time_s, OpticalBody body);
  TrackedPose Shaft(double time_s);
  TrackedPose Tip(double time_s);

 private:
  const TrackingRecord& record_;
  std::size_t nextOptical_ = 0;
  std::size_t nextEm_ = 0;
};

}  // namespace emtrust::world
