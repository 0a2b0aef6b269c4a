#pragma once

#include <string>
#include <vector>

namespace emtrust {

// Outcome counts of the distrust detector against a known error (Feuerstein et al. 2008,
// Table 1): "positive" means the detector flagged the sample, "true" that it was right to,
// judged by whether the true error exceeded the error limit (the paper: 2 mm).
struct DetectionCounts {
  long truePositive = 0;   // erroneous and flagged
  long falsePositive = 0;  // correct but flagged
  long trueNegative = 0;   // correct and accepted
  long falseNegative = 0;  // erroneous but accepted
  long total() const { return truePositive + falsePositive + trueNegative + falseNegative; }
  double Share(long count) const { return total() == 0 ? 0.0 : double(count) / double(total()); }
  void Add(bool flagged, bool erroneous);
  DetectionCounts& operator+=(const DetectionCounts& other);
};

// Running mean, RMS and maximum of a non-negative error.
struct ErrorStatistics {
  long count = 0;
  double sum = 0.0;
  double sumOfSquares = 0.0;
  double maximum = 0.0;
  void Add(double error);
  ErrorStatistics& operator+=(const ErrorStatistics& other);
  double mean() const;
  double rms() const;
};

// Detection outcomes and tip errors for one kind of distortion.
struct DetectionRow {
  std::string distortion;
  DetectionCounts counts;
  ErrorStatistics error;           // true error of the raw measurement
  ErrorStatistics correctedError;  // true error after correction
};

// Detection outcomes per kind of distortion ("none", "static", "dynamic", ...), in order of
// first appearance.
class DetectionTable {
 public:
  explicit DetectionTable(double errorLimit_mm = 2.0) : errorLimit_mm_(errorLimit_mm) {}
  void Add(const std::string& distortion, bool flagged, double trueError_mm,
           double correctedError_mm);
  double errorLimit_mm() const { return errorLimit_mm_; }
  const std::vector<DetectionRow>& rows() const { return rows_; }
  DetectionRow Overall() const;  // all rows pooled, named "overall"

 private:
  double errorLimit_mm_;
  std::vector<DetectionRow> rows_;
};

}  // namespace emtrust
