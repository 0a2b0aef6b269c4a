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

ErrorStatistics& ErrorStatistics::operator+=(const ErrorStatistics& other) {
  count += other.count;
  sum += other.sum;
  sumOfSquares += other.sumOfSquares;
  maximum = std::max(maximum, other.maximum);
  return *this;
}

double ErrorStatistics::mean() const { return count == 0 ? 0.0 : sum / double(count); }

double ErrorStatistics::rms() const {
  return count == 0 ? 0.0 : std::sqrt(sumOfSquares / double(count));
}

void DetectionTable::Add(const std::string& distortion, bool flagged, double trueError_mm,
                         double correctedError_mm) {
  auto row = std::find_if(rows_.begin(), rows_.end(),
                          [&](const DetectionRow& r) { return r.distortion == distortion; });
  if (row == rows_.end()) {
    rows_.push_back(DetectionRow{distortion, {}, {}, {}});
    row = rows_.end() - 1;
  }
  row->counts.Add(flagged, trueError_mm > errorLimit_mm_);
  row->error.Add(trueError_mm);
  row->correctedError.Add(correctedError_mm);
}

DetectionRow DetectionTable::Overall() const {
  DetectionRow overall{"overall", {}, {}, {}};
  for (const DetectionRow& row : rows_) {
    overall.counts += row.counts;
    overall.error += row.error;
    overall.correctedError += row.correctedError;
  }
  return overall;
}

}  // namespace emtrust
