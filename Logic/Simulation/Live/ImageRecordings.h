#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "IO/Sequence/SequenceFormat.h"
#include "Simulation/Live/WorldImaging.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {

// Which image recordings a scenario comes with: B-scans where the transducer images something
// (paper-protocol, freehand, ultrasound-calibration), video where the laparoscope watches the
// tip (paper-protocol, freehand). The calibrations of tracking alone have none.
struct ScenarioImages {
  bool ultrasound = false;
  bool laparoscope = false;
};
ScenarioImages ImagesOf(const std::string& scenario);

// Called with (frames written, frames in all) as a recording is written.
using RecordingProgress = std::function<void(std::size_t, std::size_t)>;

// The B-scans as PLUS records tracked ultrasound, one frame per B-scan that the scenario
// records (ultrasound clock: rate, latency, jitter of the configuration), written frame by frame
// to `path` (.igs.mha) so that memory stays flat. Pixels are the Image frame itself (spacing 1,
// as PLUS keeps them; the pixel size is in ImageToTip). Each frame holds every tracked
// transform interpolated at its timestamp on the trackers' own samples (RecordLookup, as PLUS's
// tracked frame), and the truth at its true acquisition time: TipTrueToTracker,
// ShaftTrueToTracker, ImageToTip (pixel size included), TargetToEmTracker (the phantom's first
// bead, identity rotation) when the phantom has beads, the fields Distortion and, in a
// scenario with parts, Phase. Returns the number of frames.
std::size_t WriteUltrasoundRecording(const std::string& path, const World& world,
                                     const WorldImaging& imaging, const TrackingRecord& record,
                                     std::uint64_t seed, const RecordingProgress& progress = {});

// The laparoscope video likewise (8-bit RGB, 3 components): LapBodyToTracker and
// TelescopeToTracker interpolated at each frame's timestamp, and the truth TipTrueToTracker,
// CameraTrueToTracker and Distortion. Returns the number of frames.
std::size_t WriteLaparoscopeRecording(const std::string& path, const World& world,
                                      const WorldImaging& imaging, const TrackingRecord& record,
                                      std::uint64_t seed, const RecordingProgress& progress = {});

}  // namespace emtrust::world
