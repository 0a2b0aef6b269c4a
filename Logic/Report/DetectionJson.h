#pragma once

#include <nlohmann/json.hpp>

#include "Core/Tracking/DetectionStatistics.h"

namespace emtrust {

// Table 1 at one threshold as summary.json holds it (`emtrust evaluate`, the report's page): one
// object per `Distortion` value and "overall", each with Samples and the shares TruePositive,
// FalsePositive, TrueNegative, FalseNegative, Correct (of all its samples) and the tip RMS in mm,
// raw (TipErrorRms_mm) and redundancy-corrected (TipRedundErrorRms_mm), null without samples.
nlohmann::json DetectionJson(const DetectionTable& table);

}  // namespace emtrust
