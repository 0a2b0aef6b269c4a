#pragma once

#include <string>

namespace emtrust {

// What a distrust threshold means for a user, in one sentence: "At δ = 11.34 the distrust
// catches 74 % of the tip errors over 5 mm and raises false alarms on 34 % of the other
// samples." `catchRate` is the sensitivity (TPR) and `falseAlarmRate` the false positive rate
// (1 − specificity) at `threshold` for errors over `errorLimit_mm`. Empty when a rate is not
// finite (one class only: nothing to catch or nothing to spare).
// `tipDistrust`: the tip's own distrust (TipDistrust_mm) in place of δ: "At a tip distrust of
// 2.91 mm the tip's own distrust catches …".
std::string ThresholdSentence(double threshold, double catchRate, double falseAlarmRate,
                              double errorLimit_mm, bool tipDistrust = false);

}  // namespace emtrust
