#pragma once

#include "IO/Sequence/Sequence.h"
#include "Simulation/World/TrackingSimulation.h"

namespace emtrust::world {

// The record as the tracker-only PLUS sequence `emtrust simulate` writes.
//
// Multi-rate streams, as PLUS records them: a PLUS channel without video takes its frame times
// from its timestamp master tool (the first tool of the channel) and looks every other tool up
// in that tool's own buffer at each of these times, interpolating between the two neighbouring
// samples and reporting the tool invalid when a neighbour is invalid (vtkPlusChannel::
// GetTrackedFrame with vtkPlusBuffer::INTERPOLATED). Here the master is the EM tracker's shaft
// sensor, so every frame is one EM sample at its recorded timestamp, with Shaft, Tip (and the
// calibration cylinder's sensor) as measured, and each optical body interpolated (SLERP) at that
// timestamp on the optical tracker's own recorded times. An invalid pose (occluded body, sensor
// the tracker cannot solve, no optical sample on both sides) is written as the identity with
// status INVALID, as trackers report a missing tool.
//
// Ground truth at the EM sample's true acquisition time: TipTrueToTracker, ShaftTrueToTracker
// (status OK), and the fields TipError_mm (when the tip sample is valid) and Distortion. Only
// EM samples the scenario records (`EmSample::recording`) become frames.
Sequence ToSequence(const TrackingRecord& record);

// Appends `pose` to `frame` as `<name>Transform`: its matrix with status OK, or the identity with
// status INVALID.
void AddTracked(SequenceFrame* frame, std::string name, const TrackedPose& pose);

}  // namespace emtrust::world
