#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Config/PlusConfiguration.h"

namespace emtrust {

struct OnlineSettings;

// Who adds each device's time offset (PLUS's LocalTimeOffsetSec) to the timestamps that arrive.
// Time offsets belong in one place: PLUS adds its device set's to every timestamp it buffers
// (global = local + offset), so a PlusServer whose device set carries them sends corrected
// time, and adding the calibration's again would shift every device twice.
enum class UpstreamTiming {
  kRaw,        // the devices' own time (`emtrust devices`, a PlusServer without offsets): the
               // pipeline adds the calibration's offsets
  kCorrected,  // the upstream applied its offsets already: the pipeline adds none
};

const char* ToString(UpstreamTiming timing);  // "raw", "corrected"
std::optional<UpstreamTiming> ParseUpstreamTiming(std::string_view text);

// What a PlusServer's device-set file says of its timestamps: corrected when one of its devices
// has a non-zero LocalTimeOffsetSec (PLUS applies it), else raw.
UpstreamTiming TimingOfDeviceSet(const PlusConfiguration& deviceSet);

// The offsets the pipeline adds: the calibration's for raw, none for corrected.
void ApplyUpstreamTiming(UpstreamTiming timing, OnlineSettings* settings);

// How `emtrust run` settles the timing, and what it says about it.
struct TimingDecision {
  UpstreamTiming timing = UpstreamTiming::kRaw;
  // One line each, for a choice that may be wrong: the default with offsets in the calibration,
  // an explicit choice against the upstream's device set, offsets that differ between the two.
  std::vector<std::string> warnings;
  // One line per device whose offset the pipeline applies (OnlineSettings.h, devices::), e.g.
  // "EmTrackerDevice offset -0.035 s (applied here)", "… (applied upstream)", "… offset none".
  std::vector<std::string> offsets;
};

// `given` is --upstream-timing (nullopt: not given), `upstreamDeviceSet` --upstream-config's
// file (null: not given). The choice: `given`, else what the device set says
// (TimingOfDeviceSet), else raw.
TimingDecision DecideUpstreamTiming(const PlusConfiguration& calibration,
                                    std::optional<UpstreamTiming> given,
                                    const PlusConfiguration* upstreamDeviceSet);

}  // namespace emtrust
