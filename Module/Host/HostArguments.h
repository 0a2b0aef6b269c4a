#pragma once

#include <optional>
#include <string>

#include "Host/OnlineSession.h"

namespace emtrust::host {

// EMTrustHost's command line (contract, README "EMTrustHost"):
//   EMTrustHost [--upstream HOST:PORT [--upstream HOST:PORT ...] | --simulator [--scenario NAME]
//               [--seed N]]
//               [--calibration FILE] [--listen PORT] [--screenshot FILE.png --quit-after SECONDS]
//               [--upstream-timing raw|corrected] [--upstream-config DEVICE_SET.xml]
struct HostArguments {
  std::optional<UpstreamSpec> upstream;  // none: start idle, connect from the panel
  std::string calibration;               // empty: the simulator's true calibration
  std::optional<int> listen;             // the downstream server's port (0: any)
  std::string screenshot;                // with quitAfter_s: the whole window, then quit
  std::optional<double> quitAfter_s;
  // Who adds the device time offsets, as `emtrust run` settles it (Pipeline/UpstreamTiming.h).
  std::optional<UpstreamTiming> upstreamTiming;  // none: what upstreamConfig says, else raw
  std::string upstreamConfig;                    // the upstream PlusServer's device set
};

// Parses argv; on --help prints the usage and returns nullopt with *exitCode 0, on an error
// prints one line naming the option and returns nullopt with *exitCode non-zero.
std::optional<HostArguments> ParseHostArguments(int argc, char** argv, int* exitCode);

}  // namespace emtrust::host
