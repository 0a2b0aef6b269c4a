#include "Report/ThresholdSentence.h"

#include <cmath>
#include <cstdio>

namespace emtrust {

std::string ThresholdSentence(double threshold, double catchRate, double falseAlarmRate,
                              double errorLimit_mm, bool tipDistrust) {
  if (!std::isfinite(threshold) || !std::isfinite(catchRate) || !std::isfinite(falseAlarmRate)) {
    return "";
  }
  char text[224];
  std::snprintf(text, sizeof text,
                tipDistrust ? "At a tip distrust of %.2f mm the tip's own distrust catches %.0f %% "
                              "of the tip errors over %g mm and raises false alarms on %.0f %% of "
                              "the other samples."
                            : "At δ = %.2f the distrust catches %.0f %% of the tip errors over %g "
                              "mm and raises false alarms on %.0f %% of the other samples.",
                threshold, 100.0 * catchRate, errorLimit_mm, 100.0 * falseAlarmRate);
  return text;
}

}  // namespace emtrust
