#include "HostArguments.h"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "IGTL/HostPort.h"
#include "IGTL/IgtlClient.h"

namespace emtrust::host {

std::optional<HostArguments> ParseHostArguments(int argc, char** argv, int* exitCode) {
  CLI::App app(
      "EMTrustHost: the standalone EMTrust application. Shows the trust state, the distrust plot, "
      "the laparoscope video with the B-scan overlay and a 3D view of the scene, fed by a "
      "PlusServer or `emtrust devices` (--upstream) or by the built-in simulator in this process "
      "(--simulator). Needs a display; the headless route is `emtrust run`.",
      "EMTrustHost");
  std::vector<std::string> upstream;
  bool simulator = false;
  UpstreamSpec simulated;
  simulated.kind = UpstreamSpec::Kind::kSimulator;
  HostArguments arguments;
  CLI::Option* upstreamOption =
      app.add_option("--upstream", upstream,
                     "Device server to connect to, HOST:PORT; once per server of the device set "
                     "(the laparoscope's video on a port of its own), their messages merged")
          ->take_all();
  CLI::Option* simulatorOption =
      app.add_flag("--simulator", simulator, "Run the built-in simulator in this process");
  upstreamOption->excludes(simulatorOption);
  app.add_option(
         "--scenario", simulated.scenario,
         "Simulator scenario (freehand, paper-protocol, mild-protocol, handeye-calibration, "
         "tipaxis-calibration, bending-calibration, ultrasound-calibration)")
      ->capture_default_str()
      ->needs(simulatorOption);
  app.add_option("--seed", simulated.seed, "Simulator seed")
      ->capture_default_str()
      ->needs(simulatorOption);
  app.add_option("--calibration", arguments.calibration,
                 "PLUS configuration with EMTrust's calibration (default: the simulator's true "
                 "calibration)")
      ->check(CLI::ExistingFile);
  app.add_option("--listen", arguments.listen,
                 "Also serve the results on this OpenIGTLink port, as `emtrust run` (0: any)")
      ->check(CLI::Range(0, 65535));
  CLI::Option* screenshot =
      app.add_option("--screenshot", arguments.screenshot, "Save the whole window to this PNG");
  CLI::Option* quitAfter = app.add_option("--quit-after", arguments.quitAfter_s,
                                          "Seconds after start to take the screenshot and quit")
                               ->check(CLI::PositiveNumber);
  screenshot->needs(quitAfter);
  std::string timing;
  app.add_option("--upstream-timing", timing,
                 "raw: the calibration's device time offsets are added to what arrives (emtrust "
                 "devices, the simulator); corrected: the upstream PlusServer applied its own. "
                 "Default: what --upstream-config says, else raw")
      ->check(CLI::IsMember({"raw", "corrected"}));
  app.add_option("--upstream-config", arguments.upstreamConfig,
                 "The upstream PlusServer's device-set file: corrected when its devices carry a "
                 "non-zero LocalTimeOffsetSec")
      ->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
    if (!upstream.empty()) {
      UpstreamSpec spec;
      for (std::size_t i = 0; i < upstream.size(); ++i) {
        IgtlClientOptions parsed;
        ParseHostPort(upstream[i], "--upstream", &parsed);
        if (i == 0) {
          spec.host = parsed.host;
          spec.port = parsed.port;
        } else {
          spec.moreServers.push_back({parsed.host, parsed.port});
        }
      }
      arguments.upstream = spec;
    } else if (simulator) {
      arguments.upstream = simulated;
    }
    arguments.upstreamTiming = ParseUpstreamTiming(timing);
  } catch (const CLI::ParseError& error) {
    *exitCode = app.exit(error);
    return std::nullopt;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "EMTrustHost: %s\n", error.what());
    *exitCode = 2;
    return std::nullopt;
  }
  *exitCode = 0;
  return arguments;
}

}  // namespace emtrust::host
