#include "Report/ThresholdSentence.h"

#include <cmath>
#include <cstdio>

namespace emtrust {

std::string ThresholdSentence(double threshold, double catchRate, double falseAlarmRate,
                              double errorLimit_mm) {
  if (!std::isfinite(threshold) || !std::isfinite(catchRate) || !std::isfinite(falseAlarmRate)) {
    return "";
  }
  char text[192];
  std::snprintf(text, sizeof text,
                "At δ = %.2f the distrust catches %.0f %% of the tip errors over %g mm and raises "
                "false alarms on %.0f %% of the other samples.",
                threshold, 100.0 * catchRate, errorLimit_mm, 100.0 * falseAlarmRate);
  return text;
}

}  // namespace emtrust
