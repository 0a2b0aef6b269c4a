#pragma once

#include <chrono>
#include <functional>

#include "IGTL/IgtlServer.h"
#include "IO/Config/PlusConfiguration.h"
#include "Pipeline/OnlineRig.h"

namespace emtrust::testing {

// A device server on loopback (a real IgtlServer on a free port) sending the OnlineRig's
// synthetic tracking streams, and the rig's calibration as a PLUS configuration, so that a real
// OnlineSession can be connected to it as to a PlusServer.
struct UpstreamRig {
  UpstreamRig();

  PlusConfiguration Calibration() const;  // X, Y, threshold, weight and method of the rig
  // The same with the rig's hinge-at-the-tip bending model, whose tip distrust sets the state.
  PlusConfiguration CalibrationWithBending() const;
  // Waits (bounded) for a client to connect, then broadcasts tracker samples at 40 Hz of sample
  // time from `from_s` for `duration_s`, as fast as the server takes them (its queue holds them
  // all, however slowly this machine sends).
  bool Send(double from_s, double duration_s);

  OnlineRig rig;
  IgtlServer server;
};

// Processes Qt events until `done` holds or `timeout` passes; returns whether it held.
bool WaitUntil(const std::function<bool()>& done,
               std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

}  // namespace emtrust::testing
