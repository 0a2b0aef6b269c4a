#include "IO/Config/CalibrationFile.h"

#include <cmath>
#include <ctime>

#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationExtras.h"

namespace emtrust {
namespace {

constexpr const char* kElement = "EMTrust";

// The rigid `from`→`to` transform, from either direction in the file.
std::optional<Rigid3> ReadRigid(const PlusConfiguration& configuration, const std::string& from,
                                const std::string& to, std::optional<double>* error) {
  bool inverted = false;
  std::optional<CoordinateDefinition> definition = configuration.FindCoordinateDefinition(from, to);
  if (!definition) {
    definition = configuration.FindCoordinateDefinition(to, from);
    inverted = true;
  }
  if (!definition) return std::nullopt;
  *error = definition->error;
  const Rigid3 rigid =
      MakeRigid(definition->matrix, configuration.sourceName() + ": CoordinateDefinitions: " +
                                        definition->from + "To" + definition->to);
  return inverted ? rigid.inverse() : rigid;
}

void WriteRigid(const std::string& from, const std::string& to, const std::optional<Rigid3>& rigid,
                const std::optional<double>& error, PlusConfiguration* configuration) {
  if (!rigid) return;
  CoordinateDefinition definition;
  definition.from = from;
  definition.to = to;
  definition.matrix = rigid->matrix();
  definition.error = error;
  definition.date = PlusDateNow();
  configuration->SetCoordinateDefinition(definition);
}

constexpr const char* kBending = "EMTrustBending";

double PositiveOr(const PlusConfiguration& configuration, const char* attribute, double fallback,
                  bool allowZero, const char* element = kElement) {
  const std::optional<double> value = configuration.NumberAttribute(element, attribute);
  if (!value) return fallback;
  if (*value < 0.0 || (!allowZero && *value == 0.0)) {
    throw InputError(configuration.sourceName(), std::string("<") + element + " " + attribute + ">",
                     allowZero ? "a number ≥ 0" : "a number > 0", std::to_string(*value));
  }
  return *value;
}

std::optional<BendingCalibrationRecord> ReadBending(const PlusConfiguration& configuration) {
  std::optional<double> unused;
  const std::optional<Rigid3> base = ReadRigid(configuration, "BendBase", "Shaft", &unused);
  const std::optional<Rigid3> end = ReadRigid(configuration, "Tip", "BendEnd", &unused);
  const std::optional<double> length = configuration.NumberAttribute(kBending, "LengthMm");
  if (!base && !end && !length) return std::nullopt;
  if (!base || !end || !length || !(*length >= 0.0)) {
    throw InputError(configuration.sourceName(), "<EMTrustBending>",
                     "BendBaseToShaft, TipToBendEnd and LengthMm ≥ 0 together (emtrust calibrate "
                     "bending writes them)",
                     "a part of them");
  }
  BendingCalibrationRecord record;
  record.model = BendingModel{*base, *end, *length};
  auto angle = [&](const char* attribute) {
    return RadFromDeg(configuration.NumberAttribute(kBending, attribute).value_or(0.0));
  };
  record.minimum = {angle("MinADeg"), angle("MinBDeg")};
  record.maximum = {angle("MaxADeg"), angle("MaxBDeg")};
  if (!(record.minimum.a_rad < record.maximum.a_rad) ||
      !(record.minimum.b_rad < record.maximum.b_rad)) {
    throw InputError(configuration.sourceName(), "<EMTrustBending MinADeg MaxADeg MinBDeg MaxBDeg>",
                     "the range the sweep covered, minimum below maximum in both parameters",
                     "an empty range");
  }
  record.residualRms_mm = configuration.NumberAttribute(kBending, "ResidualRmsMm").value_or(0.0);
  record.residualRms_deg = configuration.NumberAttribute(kBending, "ResidualRmsDeg").value_or(0.0);
  record.modelError_mm = PositiveOr(configuration, "ModelErrorMm", 0.0, true, kBending);
  record.tipNoise_mm = PositiveOr(configuration, "TipNoiseMm", record.tipNoise_mm, false, kBending);
  record.tipNoise_deg =
      PositiveOr(configuration, "TipNoiseDeg", record.tipNoise_deg, false, kBending);
  if (configuration.NumberAttribute(kBending, "TipDistrustThresholdMm")) {
    record.tipDistrustThreshold_mm =
        PositiveOr(configuration, "TipDistrustThresholdMm", 0.0, false, kBending);
  }
  record.falseAlarmRate =
      PositiveOr(configuration, "FalseAlarmRate", record.falseAlarmRate, false, kBending);
  record.fitRejectionRate =
      PositiveOr(configuration, "FitRejectionRate", record.fitRejectionRate, false, kBending);
  if (record.fitRejectionRate >= 0.5) {
    throw InputError(configuration.sourceName(), "<EMTrustBending FitRejectionRate>",
                     "a rate between 0 and 0.5", std::to_string(record.fitRejectionRate));
  }
  record.maxFusedSigma_mm =
      PositiveOr(configuration, "MaxFusedSigmaMm", record.maxFusedSigma_mm, false, kBending);
  const std::string source = configuration.Attribute(kBending, "DistrustSource").value_or("Tip");
  if (!ParseDistrustSource(source.c_str(), &record.distrustSource)) {
    throw InputError(configuration.sourceName(), "<EMTrustBending DistrustSource>", "Shaft or Tip",
                     source);
  }
  return record;
}

void WriteBending(const BendingCalibrationRecord& record, PlusConfiguration* configuration) {
  WriteRigid("BendBase", "Shaft", record.model.bendBaseToShaft, std::nullopt, configuration);
  WriteRigid("Tip", "BendEnd", record.model.tipToBendEnd, std::nullopt, configuration);
  configuration->SetNumberAttribute(kBending, "LengthMm", record.model.length_mm);
  configuration->SetNumberAttribute(kBending, "MinADeg", DegFromRad(record.minimum.a_rad));
  configuration->SetNumberAttribute(kBending, "MaxADeg", DegFromRad(record.maximum.a_rad));
  configuration->SetNumberAttribute(kBending, "MinBDeg", DegFromRad(record.minimum.b_rad));
  configuration->SetNumberAttribute(kBending, "MaxBDeg", DegFromRad(record.maximum.b_rad));
  configuration->SetNumberAttribute(kBending, "ResidualRmsMm", record.residualRms_mm);
  configuration->SetNumberAttribute(kBending, "ResidualRmsDeg", record.residualRms_deg);
  configuration->SetNumberAttribute(kBending, "ModelErrorMm", record.modelError_mm);
  configuration->SetNumberAttribute(kBending, "TipNoiseMm", record.tipNoise_mm);
  configuration->SetNumberAttribute(kBending, "TipNoiseDeg", record.tipNoise_deg);
  if (record.tipDistrustThreshold_mm) {
    configuration->SetNumberAttribute(kBending, "TipDistrustThresholdMm",
                                      *record.tipDistrustThreshold_mm);
  }
  configuration->SetNumberAttribute(kBending, "FalseAlarmRate", record.falseAlarmRate);
  configuration->SetAttribute(kBending, "DistrustSource", ToString(record.distrustSource));
  configuration->SetNumberAttribute(kBending, "FitRejectionRate", record.fitRejectionRate);
  configuration->SetNumberAttribute(kBending, "MaxFusedSigmaMm", record.maxFusedSigma_mm);
}

}  // namespace

EMTrustCalibration ReadCalibration(const PlusConfiguration& configuration) {
  EMTrustCalibration calibration;
  calibration.shaftToShaftBody =
      ReadRigid(configuration, "Shaft", "ShaftBody", &calibration.shaftToShaftBodyError_mm);
  calibration.emTrackerToEmBody =
      ReadRigid(configuration, "EmTracker", "EmBody", &calibration.emTrackerToEmBodyError_mm);
  calibration.tipToTipBody =
      ReadRigid(configuration, "Tip", "TipBody", &calibration.tipToTipBodyError_mm);
  if (configuration.NumberAttribute(kElement, "DistrustThreshold")) {
    calibration.distrustThreshold =
        PositiveOr(configuration, "DistrustThreshold", 0.0, /*allowZero=*/true);
  }
  calibration.rotationWeight_mmPerDeg = PositiveOr(configuration, "RotationWeightMmPerDeg",
                                                   calibration.rotationWeight_mmPerDeg, true);
  calibration.maxPoseGap_s =
      PositiveOr(configuration, "MaxPoseGapSec", calibration.maxPoseGap_s, false);
  if (const auto method = configuration.Attribute(kElement, "RedundancyMethod")) {
    if (!ParseRedundancyMethod(method->c_str(), &calibration.redundancyMethod)) {
      throw InputError(configuration.sourceName(), "<EMTrust RedundancyMethod>", "Paper or Rigid",
                       *method);
    }
  }
  ReadCalibrationExtras(configuration, &calibration);
  calibration.bending = ReadBending(configuration);
  return calibration;
}

void WriteCalibration(const EMTrustCalibration& calibration, PlusConfiguration* configuration) {
  WriteRigid("Shaft", "ShaftBody", calibration.shaftToShaftBody,
             calibration.shaftToShaftBodyError_mm, configuration);
  WriteRigid("EmTracker", "EmBody", calibration.emTrackerToEmBody,
             calibration.emTrackerToEmBodyError_mm, configuration);
  WriteRigid("Tip", "TipBody", calibration.tipToTipBody, calibration.tipToTipBodyError_mm,
             configuration);
  if (calibration.distrustThreshold) {
    configuration->SetNumberAttribute(kElement, "DistrustThreshold",
                                      *calibration.distrustThreshold);
  }
  configuration->SetNumberAttribute(kElement, "RotationWeightMmPerDeg",
                                    calibration.rotationWeight_mmPerDeg);
  configuration->SetAttribute(kElement, "RedundancyMethod", ToString(calibration.redundancyMethod));
  configuration->SetNumberAttribute(kElement, "MaxPoseGapSec", calibration.maxPoseGap_s);
  WriteCalibrationExtras(calibration, configuration);
  if (calibration.bending) WriteBending(*calibration.bending, configuration);
}

DistrustSettings MakeDistrustSettings(const EMTrustCalibration& calibration,
                                      const std::string& source) {
  const char* missing = !calibration.shaftToShaftBody ? "Transform From=\"Shaft\" To=\"ShaftBody\""
                        : !calibration.emTrackerToEmBody
                            ? "Transform From=\"EmTracker\" To=\"EmBody\""
                        : !calibration.distrustThreshold ? "EMTrust DistrustThreshold"
                                                         : nullptr;
  if (missing != nullptr) {
    throw InputError(source, missing,
                     "a hand-eye calibration (run emtrust calibrate handeye first)", "none");
  }
  DistrustSettings settings;
  settings.shaftToShaftBody = *calibration.shaftToShaftBody;
  settings.emTrackerToEmBody = *calibration.emTrackerToEmBody;
  settings.threshold = *calibration.distrustThreshold;
  settings.rotationWeight_mmPerDeg = calibration.rotationWeight_mmPerDeg;
  settings.redundancyMethod = calibration.redundancyMethod;
  settings.maxPoseGap_s = calibration.maxPoseGap_s;
  return settings;
}

std::optional<TipEstimatorSettings> MakeTipEstimatorSettings(
    const EMTrustCalibration& calibration) {
  if (!calibration.bending) return std::nullopt;
  const BendingCalibrationRecord& bending = *calibration.bending;
  TipEstimatorSettings settings;
  settings.fit.model = bending.model;
  settings.fit.minimum = bending.minimum;
  settings.fit.maximum = bending.maximum;
  settings.fit.noise_mm = bending.tipNoise_mm;
  settings.fit.noise_deg = bending.tipNoise_deg;
  settings.source =
      bending.tipDistrustThreshold_mm ? bending.distrustSource : DistrustSource::kShaft;
  settings.threshold_mm = bending.tipDistrustThreshold_mm.value_or(settings.threshold_mm);
  settings.fitRejectionRate = bending.fitRejectionRate;
  settings.maxFusedSigma_mm = bending.maxFusedSigma_mm;
  settings.modelError_mm = bending.modelError_mm;
  return settings;
}

std::string PlusDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y.%m.%d %H:%M:%S", &local);
  return text;
}

}  // namespace emtrust
