#include "Pipeline/UpstreamTiming.h"

#include <cstdio>

#include "Pipeline/OnlineSettings.h"

namespace emtrust {

namespace {

constexpr const char* kPipelineDevices[] = {devices::kOptical, devices::kEm, devices::kUltrasound,
                                            devices::kVideo};

std::string Seconds(double offset_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", offset_s);
  return text;
}

double OffsetOf(const PlusConfiguration& configuration, const std::string& deviceId) {
  return configuration.DeviceTimeOffset_s(deviceId).value_or(0.0);
}

bool HasOffsets(const PlusConfiguration& calibration) {
  for (const char* device : kPipelineDevices) {
    if (OffsetOf(calibration, device) != 0.0) return true;
  }
  return false;
}

// The offset line of one device: the value that is applied, and where. `upstream_s` is the
// upstream device set's offset for it (nullopt: no device set, or the device is not in it).
std::string OffsetLine(const std::string& device, double calibration_s,
                       std::optional<double> upstream_s, bool haveDeviceSet,
                       UpstreamTiming timing) {
  const std::string name = device + " offset ";
  if (timing == UpstreamTiming::kRaw) {
    return calibration_s == 0.0 ? name + "none" : name + Seconds(calibration_s) + " (applied here)";
  }
  if (upstream_s && *upstream_s != 0.0) return name + Seconds(*upstream_s) + " (applied upstream)";
  if (calibration_s == 0.0) return name + "none";
  if (!haveDeviceSet) return name + Seconds(calibration_s) + " (applied upstream)";
  return name + Seconds(calibration_s) + " in the calibration, not added (the upstream's " +
         "timestamps are corrected)";
}

void WarnAboutChoice(const PlusConfiguration& calibration, std::optional<UpstreamTiming> given,
                     const PlusConfiguration* upstream, TimingDecision* decision) {
  const std::string& calibrationName = calibration.sourceName();
  if (!given && !upstream && HasOffsets(calibration)) {
    decision->warnings.push_back(
        "warning: adding " + calibrationName +
        "'s device time offsets to the upstream's timestamps (--upstream-timing raw, the "
        "default): right for `emtrust devices`, twice for a PlusServer whose device set "
        "applies them; say which with --upstream-timing raw|corrected or --upstream-config "
        "ITS_DEVICE_SET.xml");
  }
  if (given && upstream && *given != TimingOfDeviceSet(*upstream)) {
    decision->warnings.push_back(std::string("warning: --upstream-timing ") + ToString(*given) +
                                 ", though " + upstream->sourceName() + " says " +
                                 ToString(TimingOfDeviceSet(*upstream)));
  }
}

// With offsets applied upstream, a calibration that measured other ones has seen other data.
void WarnAboutDifferences(const PlusConfiguration& calibration, const PlusConfiguration& upstream,
                          TimingDecision* decision) {
  for (const char* device : kPipelineDevices) {
    const std::optional<double> upstream_s = upstream.DeviceTimeOffset_s(device);
    const double calibration_s = OffsetOf(calibration, device);
    if (!upstream_s || *upstream_s == calibration_s || calibration_s == 0.0) continue;
    decision->warnings.push_back("warning: " + std::string(device) + " offset " +
                                 Seconds(calibration_s) + " in " + calibration.sourceName() + ", " +
                                 Seconds(*upstream_s) + " applied upstream (" +
                                 upstream.sourceName() + ")");
  }
}

}  // namespace

const char* ToString(UpstreamTiming timing) {
  return timing == UpstreamTiming::kCorrected ? "corrected" : "raw";
}

std::optional<UpstreamTiming> ParseUpstreamTiming(std::string_view text) {
  if (text == "raw") return UpstreamTiming::kRaw;
  if (text == "corrected") return UpstreamTiming::kCorrected;
  return std::nullopt;
}

UpstreamTiming TimingOfDeviceSet(const PlusConfiguration& deviceSet) {
  for (const std::string& device : deviceSet.DeviceIds()) {
    if (OffsetOf(deviceSet, device) != 0.0) return UpstreamTiming::kCorrected;
  }
  return UpstreamTiming::kRaw;
}

void ApplyUpstreamTiming(UpstreamTiming timing, OnlineSettings* settings) {
  if (timing == UpstreamTiming::kRaw) return;
  settings->distrust.opticalTimeOffset_s = 0.0;
  settings->emTimeOffset_s = 0.0;
  settings->ultrasoundTimeOffset_s = 0.0;
  settings->videoTimeOffset_s = 0.0;
}

TimingDecision DecideUpstreamTiming(const PlusConfiguration& calibration,
                                    std::optional<UpstreamTiming> given,
                                    const PlusConfiguration* upstreamDeviceSet) {
  TimingDecision decision;
  decision.timing = given               ? *given
                    : upstreamDeviceSet ? TimingOfDeviceSet(*upstreamDeviceSet)
                                        : UpstreamTiming::kRaw;
  WarnAboutChoice(calibration, given, upstreamDeviceSet, &decision);
  if (upstreamDeviceSet && decision.timing == UpstreamTiming::kCorrected) {
    WarnAboutDifferences(calibration, *upstreamDeviceSet, &decision);
  }
  for (const char* device : kPipelineDevices) {
    const std::optional<double> upstream_s =
        upstreamDeviceSet ? upstreamDeviceSet->DeviceTimeOffset_s(device) : std::nullopt;
    decision.offsets.push_back(OffsetLine(device, OffsetOf(calibration, device), upstream_s,
                                          upstreamDeviceSet != nullptr, decision.timing));
  }
  return decision;
}

}  // namespace emtrust
