#pragma once

#include <array>

namespace emtrust {

// The figures EMTrust is judged against: Feuerstein M, Reichl T, Vogel J, Traub J, Navab N.
// "New Approaches to Online Estimation of Electromagnetic Tracking Errors for Laparoscopic
// Ultrasonography", Computer Aided Surgery, 2008, Tables 1–3, typed in once here.
inline constexpr const char* kPaperReference = "Feuerstein et al. 2008";

// Table 1: shares (%) of the distrust's decisions against a 2 mm error limit at δ_thresh = 20.
struct PaperDetectionRow {
  const char* distortion;
  double truePositive_percent, falsePositive_percent, trueNegative_percent, falseNegative_percent;
};
inline constexpr double kPaperDetectionThreshold = 20.0;
inline constexpr double kPaperErrorLimit_mm = 2.0;
// "average" is the mean of the three rows above it, not a pooled share.
inline constexpr std::array<PaperDetectionRow, 4> kPaperTable1{{
    {"without", 40.0, 10.0, 30.0, 20.0},
    {"static", 100.0, 0.0, 0.0, 0.0},
    {"dynamic", 73.8, 13.8, 12.4, 0.0},
    {"average", 71.3, 7.9, 14.1, 6.7},
}};

// Table 2: ROC key figures of the redundancy-based distrust per error criterion.
struct PaperRocRow {
  double criterion_mm, auc, jMax, threshold, truePositiveRate, specificity, falsePositiveMin_mm,
      falseNegativeMax_mm;
};
inline constexpr std::array<PaperRocRow, 4> kPaperTable2{{
    {2.5, 0.65, 0.24, 6.26, 0.91, 0.33, 0.84, 6.44},
    {5.0, 0.74, 0.39, 11.34, 0.74, 0.66, 0.84, 13.69},
    {7.5, 0.83, 0.52, 13.98, 0.78, 0.74, 0.85, 13.69},
    {10.0, 0.86, 0.67, 27.75, 0.72, 0.94, 0.88, 14.29},
}};

// Table 3: overlay errors (mm, in the image plane) per estimator, 207 undistorted and 935
// distorted measurements.
struct PaperOverlayRow {
  const char* estimator;  // the key of the summary's "Overlay" objects
  double min_mm, mean_mm, sd_mm, rms_mm, max_mm;
};
inline constexpr int kPaperOverlayUndistortedSamples = 207;
inline constexpr int kPaperOverlayDistortedSamples = 935;
inline constexpr std::array<PaperOverlayRow, 4> kPaperTable3Undistorted{{
    {"ProjectedOT", 0.11, 2.67, 1.38, 3.00, 7.57},
    {"ProjectedEMT", 0.17, 3.57, 2.49, 4.35, 11.81},
    {"RedundancyCorrection", 0.38, 3.73, 1.99, 4.23, 11.19},
    {"VisionCorrection", 0.20, 2.91, 1.75, 3.39, 9.51},
}};
inline constexpr std::array<PaperOverlayRow, 4> kPaperTable3Distorted{{
    {"ProjectedOT", 0.05, 1.81, 1.02, 2.08, 6.10},
    {"ProjectedEMT", 0.11, 10.03, 7.81, 12.71, 39.84},
    {"RedundancyCorrection", 0.07, 8.55, 7.63, 11.45, 36.66},
    {"VisionCorrection", 0.17, 7.77, 6.60, 10.19, 38.43},
}};

}  // namespace emtrust
