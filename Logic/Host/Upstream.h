#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "Host/OnlineSession.h"
#include "IGTL/MessageCodec.h"

namespace emtrust {

class MessageQueue;
class TruthBuffer;

struct UpstreamStats {
  LinkState state = LinkState::kConnecting;
  std::uint64_t connections = 0;
  std::uint64_t droppedMessages = 0;
  std::uint64_t decodeErrors = 0;
  std::string lastError;
};

// Where the session's tracking thread takes its messages from: an OpenIGTLink client's queue,
// or the simulator's, in this process. Both decode or make messages on a thread of their own.
class Upstream {
 public:
  virtual ~Upstream() = default;
  virtual std::optional<Message> Pop(std::chrono::milliseconds timeout) = 0;
  virtual UpstreamStats stats() const = 0;
};

// An OpenIGTLink client with `emtrust run`'s short retries: the state must recover within a
// second of the server's return. With UpstreamSpec::moreServers, a client per server, merged.
std::unique_ptr<Upstream> ConnectIgtl(const UpstreamSpec& spec, const DecodeLimits& limits);

// The simulator as `emtrust devices --config` serves it (the device set's PlusOpenIGTLinkServer
// names, each device at its rate and latency, real time), without a socket; the true tip of
// every EM sample goes to `truth` at its send stamp plus `emTimeOffset_s`. Throws InputError
// for an unknown scenario or a configuration that is not a simulator's device set.
std::unique_ptr<Upstream> StartSimulator(const UpstreamSpec& spec, double emTimeOffset_s,
                                         TruthBuffer* truth);

// Messages the host pushes into `queue` itself (OnlineSession::PushUpstream): always connected.
std::unique_ptr<Upstream> PushedUpstream(std::shared_ptr<MessageQueue> queue);

}  // namespace emtrust
