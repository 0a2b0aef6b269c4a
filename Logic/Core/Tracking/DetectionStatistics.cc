#include "Core/Tracking/DetectionStatistics.h"

#include <algorithm>
#include <cmath>

namespace emtrust {

void DetectionCounts::Add(bool flagged, bool erroneous) {
  if (flagged) {
    ++(erroneous ? truePositive : falsePositive);
  } else {
    ++(erroneous ? falseNegative : trueNegative);
  }
}

DetectionCounts& DetectionCounts::operator+=(const DetectionCounts& other) {
  truePositive += other.truePositive;
  falsePositive += other.falsePositive;
  trueNegative += other.trueNegative;
  falseNegative += other.falseNegative;
  return *this;
}

void ErrorStatistics::Add(double error) {
  ++count;
  sum += error;
  sumOfSquares += error * error;
  maximum = std::max(maximum, error);
}

double ErrorStatistics::mean() const { return count == 0 ? 0.0 : sum / double(count); }

double ErrorStatistics::rms() const {
  return count == 0 ? 0.0 : std::sqrt(sumOfSquares / double(count));
}

void DetectionTable::Add(const std::string& distortion, bool flagged, double trueError_mm) {
  auto row = std::find_if(rows_.begin(), rows_.end(),
                          [&](const auto& entry) { return entry.first == distortion; });
  if (row == rows_.end()) {
    rows_.emplace_back(distortion, DetectionCounts{});
    row = rows_.end() - 1;
  }
  row->second.Add(flagged, trueError_mm > errorLimit_mm_);
}

DetectionCounts DetectionTable::Overall() const {
  DetectionCounts overall;
  for (const auto& row : rows_) overall += row.second;
  return overall;
}

}  // namespace emtrust
