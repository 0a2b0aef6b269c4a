#pragma once

#include <string>
#include <vector>

#include "Core/Calibration/HandEyeStation.h"
#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceStream.h"

namespace emtrust::cli {

// Reads the frames of a PLUS sequence file, their poses and fields, without the pixels it may
// hold, saying on standard error how many there are.
Sequence ReadRecording(const std::string& path, const char* verb);

// Opens a PLUS sequence file whose pixels are read frame by frame (SequenceStream), saying on
// standard error how many frames it has.
SequenceStream OpenRecording(const std::string& path, const char* verb);

// The hand-eye stations of a recording: every frame whose `body` (ShaftBodyToTracker),
// EmBodyToTracker and `sensor` (ShaftToEmTracker) are all present, valid and rigid. Frames that
// fail are counted in `skipped`, and non-rigid matrices are reported once each on standard
// error.
std::vector<HandEyeStation> StationsOf(const Sequence& recording, const std::string& path,
                                       int* skipped, const char* body = "ShaftBodyToTracker",
                                       const char* sensor = "ShaftToEmTracker");

// Whether some frame of the recording holds the transform `name`.
bool Holds(const Sequence& recording, const char* name);

// Throws InputError naming `path` unless some frame holds every transform in `required`; the
// message lists the transforms the recording does hold (a PLUS recording with other names).
void RequireTransforms(const Sequence& recording, const std::string& path,
                       const std::vector<std::string>& required);

// Prints "emtrust <verb>: <message>" on standard error.
void Warn(const char* verb, const std::string& message);

}  // namespace emtrust::cli
