// Recovery of the real `emtrust run` bridge after its upstream server goes away and comes back on
// the same port (issue item: "recovery within 1 s of the upstream's return"): from the restarted
// server's listen to the first downstream EMTrustStatus that is not UNKNOWN, over 10 outages.
// Baseline, measured in the same run: a bare IgtlClient with run's retry options (at most 200 ms
// between attempts) reconnecting to a restarted server after an outage as long.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include "BridgeSetup.h"
#include "BridgeTraffic.h"
#include "Pipeline/IgtlSceneSink.h"
#include "Report/TrustStatus.h"

namespace emtrust::benchmarks {
namespace {

using std::chrono::milliseconds;
constexpr int kOutages = 10;
constexpr auto kBound = std::chrono::seconds(5);

double Milliseconds(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

// The state of an EMTrustStatus, read as `emtrust report` reads it; empty when it is not one.
std::string StateOf(const StringMessage& message) {
  std::string error;
  const std::optional<TrustStatus> status = ParseTrustStatus(message.text, &error);
  return status ? ToString(status->state) : "";
}

bool IsUnknown(const std::string& state) { return state == "UNKNOWN"; }
bool IsKnown(const std::string& state) { return !state.empty() && state != "UNKNOWN"; }
bool Never(const std::string&) { return false; }

// Tracking samples at 250 Hz into whichever upstream server is up, the bridge's statuses out.
class TrackingLoop {
 public:
  TrackingLoop(const Schedule& schedule, std::uint16_t downstreamPort)
      : schedule_(schedule),
        sender_(BridgeSetup::Get().rig(), schedule),
        downstream_(DownstreamOptions(downstreamPort)) {
    downstream_.Start();
  }
  bool WaitConnected() const { return downstream_.WaitConnected(kBound); }

  // Sends (none while `upstream` is null: it is down) and pops between the samples until a
  // status whose state `wanted` accepts arrives; when it did, nothing after `limit`.
  std::optional<Clock::time_point> Until(IgtlServer* upstream, bool (*wanted)(const std::string&),
                                         Clock::duration limit) {
    const Clock::time_point deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      // While the upstream is down nothing is due: no burst of samples when it returns.
      if (!upstream) nextSend_ = Clock::now();
      if (upstream && Clock::now() >= nextSend_ && next_ < schedule_.events.size()) {
        sender_.Send(next_++, *upstream);
        nextSend_ += std::chrono::microseconds(4000);
      }
      const Clock::duration wait = std::max(nextSend_ - Clock::now(), Clock::duration::zero());
      const std::optional<Message> message =
          downstream_.Pop(upstream ? std::chrono::ceil<milliseconds>(wait) : milliseconds(10));
      const Clock::time_point at = Clock::now();
      const auto* status = message ? std::get_if<StringMessage>(&*message) : nullptr;
      if (status && status->deviceName == kStatusDeviceName && wanted(StateOf(*status))) return at;
    }
    return std::nullopt;
  }

 private:
  const Schedule& schedule_;
  UpstreamSender sender_;
  IgtlClient downstream_;
  std::size_t next_ = 0;
  Clock::time_point nextSend_ = Clock::now();
};

struct Outage {
  double untilUnknown_ms = 0.0;  // from the upstream's stop to the first UNKNOWN downstream
  double recovery_ms = 0.0;      // from its listen again to the first known state
};

// Streams until the state is known and 0.2 s more, stops the upstream, waits for UNKNOWN,
// restarts it on `port` and streams until the state is known again.
Outage OneOutage(TrackingLoop& loop, std::unique_ptr<IgtlServer>* upstream, std::uint16_t port) {
  Require(loop.Until(upstream->get(), IsKnown, kBound).has_value(), "no known state");
  loop.Until(upstream->get(), Never, milliseconds(200));
  const Clock::time_point stopped = Clock::now();
  upstream->reset();
  const std::optional<Clock::time_point> unknown = loop.Until(nullptr, IsUnknown, kBound);
  Require(unknown.has_value(), "no UNKNOWN after the upstream stopped");
  *upstream = StartUpstream(port);
  const Clock::time_point listening = Clock::now();
  const std::optional<Clock::time_point> known = loop.Until(upstream->get(), IsKnown, kBound);
  Require(known.has_value(), "no known state after the upstream returned");
  return {Milliseconds(*unknown - stopped), Milliseconds(*known - listening)};
}

std::vector<Outage> BridgeOutages() {
  const Schedule schedule = LongSchedule(250 * 2 * kOutages, 0);  // ~2 s of samples per outage
  auto upstream = StartUpstream(0);
  const std::uint16_t port = upstream->port();
  auto bridge = BridgeSetup::Get().StartBridge(port);
  const std::uint16_t downstreamPort = bridge->Port();
  Require(downstreamPort != 0, "emtrust run did not listen: " + bridge->Errors());
  TrackingLoop loop(schedule, downstreamPort);
  Require(loop.WaitConnected() && ConnectedOnce(*upstream), "no connection");
  std::vector<Outage> outages;
  for (int i = 0; i < kOutages; ++i) outages.push_back(OneOutage(loop, &upstream, port));
  return outages;
}

// The bare client's reconnection after an outage of `outage`: from the listen to connected.
double ReconnectAfter_ms(Clock::duration outage, std::unique_ptr<IgtlServer>* server,
                         std::uint16_t port, const IgtlClient& client) {
  server->reset();
  const Clock::time_point deadline = Clock::now() + kBound;
  while (client.stats().connected && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(1));
  }
  std::this_thread::sleep_for(outage);
  *server = StartUpstream(port);
  const Clock::time_point listening = Clock::now();
  Require(client.WaitConnected(kBound), "the bare client did not reconnect");
  return Milliseconds(Clock::now() - listening);
}

std::vector<double> BareReconnections_ms(Clock::duration outage) {
  auto server = StartUpstream(0);
  const std::uint16_t port = server->port();
  IgtlClientOptions options = DownstreamOptions(port);
  options.maxRetryDelay = milliseconds(200);  // as RunCommand.cc
  IgtlClient client(options);
  client.Start();
  Require(client.WaitConnected(kBound), "the bare client did not connect");
  std::vector<double> times_ms;
  for (int i = 0; i < kOutages; ++i)
    times_ms.push_back(ReconnectAfter_ms(outage, &server, port, client));
  return times_ms;
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / values.size();
}

void BM_RecoveryAfterUpstreamReturn(benchmark::State& state) {
  std::vector<double> recovery_ms, untilUnknown_ms, bare_ms;
  try {
    for (auto _ : state) {
      for (const Outage& o : BridgeOutages()) {
        recovery_ms.push_back(o.recovery_ms);
        untilUnknown_ms.push_back(o.untilUnknown_ms);
      }
      // As long an outage as the bridge's until its UNKNOWN: the backoff is as far along.
      const double outage_ms = Mean(untilUnknown_ms);
      bare_ms = BareReconnections_ms(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double, std::milli>(outage_ms)));
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  benchmark::UserCounters& c = state.counters;
  c["recovery_mean_ratio"] = Mean(recovery_ms) / Mean(bare_ms);
  c["recovery_mean_ms"] = Mean(recovery_ms);
  c["recovery_max_ms"] = *std::max_element(recovery_ms.begin(), recovery_ms.end());
  c["bare_reconnect_mean_ms"] = Mean(bare_ms);
  c["bare_reconnect_max_ms"] = *std::max_element(bare_ms.begin(), bare_ms.end());
  c["until_unknown_mean_ms"] = Mean(untilUnknown_ms);
}
BENCHMARK(BM_RecoveryAfterUpstreamReturn)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace emtrust::benchmarks
