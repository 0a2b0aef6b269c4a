#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "ChildProcess.h"
#include "IGTL/IgtlClient.h"
#include "IGTL/IgtlServer.h"
#include "Pipeline/OnlineRig.h"

namespace emtrust::benchmarks {

// What every bridge benchmark case sets up: the rig the upstream poses come from, its
// calibration in a folder of this process, the upstream server, the `emtrust run` child.
class BridgeSetup {
 public:
  static const BridgeSetup& Get();
  ~BridgeSetup();

  const testing::OnlineRig& rig() const { return rig_; }
  // `emtrust run --upstream 127.0.0.1:PORT --listen 0 --calibration …`, its standard error in
  // the folder.
  std::unique_ptr<testing::ChildProcess> StartBridge(std::uint16_t upstreamPort) const {
    return StartBridge(std::vector<std::uint16_t>{upstreamPort}, 1);
  }
  // With an `--upstream` per port, and `listens` downstream ports (two: the Overlay apart).
  std::unique_ptr<testing::ChildProcess> StartBridge(
      const std::vector<std::uint16_t>& upstreamPorts, int listens) const;

 private:
  BridgeSetup();

  testing::OnlineRig rig_;
  std::filesystem::path folder_;
};

// An upstream server as PlusServer, which drops nothing and sends in order, on `port` (0: the
// system picks).
std::unique_ptr<IgtlServer> StartUpstream(std::uint16_t port);
// Waits, bounded, for the server's first client.
bool ConnectedOnce(const IgtlServer& server);
// A downstream client that drops nothing: drops are the bridge's.
IgtlClientOptions DownstreamOptions(std::uint16_t port);
// The first line of the bridge's standard error that says it dropped messages; empty if none.
std::string FirstDropReport(const testing::ChildProcess& bridge);

inline void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

}  // namespace emtrust::benchmarks
