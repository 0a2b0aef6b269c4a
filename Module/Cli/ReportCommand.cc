// emtrust report --connect HOST:PORT --calibration CALIB.xml --output DIR [--duration S]
//                [--truth TRUTH.igs.mha] [--error-limit MM]: a downstream OpenIGTLink client of
// `emtrust run`, as Slicer's OpenIGTLinkIF would be, that keeps what the bridge publishes and
// writes a report folder (Logic/Report/ReportFolder.h) when the time is up or it is stopped.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "Commands.h"
#include "IGTL/HostPort.h"
#include "IGTL/IgtlClient.h"
#include "IO/Config/PlusConfiguration.h"
#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/OnlineSettings.h"
#include "Report/ReportFolder.h"
#include "StopSignal.h"

namespace emtrust::cli {
namespace {

// The tip distrust's threshold where it sets the state, else NaN.
double TipThresholdSettingTheState(const OnlineSettings& settings) {
  return settings.tip && settings.tip->source == DistrustSource::kTip
             ? settings.tip->threshold_mm
             : std::numeric_limits<double>::quiet_NaN();
}

struct ReportArguments {
  std::string connect;
  std::string calibration;
  std::string output;
  std::string truth;
  double duration_s = 0.0;  // 0: until stopped
  double errorLimit_mm = 2.0;
};

// Says every 10 s how many statuses have come, and what was wrong with what could not be read.
class ReceiveReport {
 public:
  void Error(const std::string& error) {
    if (++errors_ <= 5)
      std::fprintf(stderr, "emtrust report: skipped a message: %s\n", error.c_str());
  }
  void Progress(double elapsed_s, const ResultLog& log) {
    if (elapsed_s < next_s_) return;
    next_s_ = elapsed_s + 10.0;
    std::fprintf(stderr, "emtrust report: %.0f s, %zu statuses, %llu overlays\n", elapsed_s,
                 log.rows().size(), static_cast<unsigned long long>(log.overlays()));
  }
  std::uint64_t errors() const { return errors_; }

 private:
  std::uint64_t errors_ = 0;
  double next_s_ = 0.0;
};

ResultLog Collect(const ReportArguments& arguments) {
  IgtlClientOptions options;
  ParseHostPort(arguments.connect, "--connect", &options);
  options.maxRetryDelay = std::chrono::milliseconds(200);
  IgtlClient client(options);
  InstallStopHandlers();
  client.Start();
  ResultLog log;
  ReceiveReport report;
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  while (!stopRequested) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (arguments.duration_s > 0.0 && elapsed_s >= arguments.duration_s) break;
    report.Progress(elapsed_s, log);
    const std::optional<Message> message = client.Pop(std::chrono::milliseconds(50));
    if (message && !log.Add(*message, &error)) report.Error(error);
  }
  client.Stop();
  const IgtlClientStats stats = client.stats();
  std::fprintf(stderr,
               "emtrust report: %llu messages received, %llu dropped, %llu undecodable, %llu "
               "skipped\n",
               static_cast<unsigned long long>(stats.receivedMessages),
               static_cast<unsigned long long>(stats.droppedMessages),
               static_cast<unsigned long long>(stats.decodeErrors),
               static_cast<unsigned long long>(report.errors()));
  return log;
}

void Report(const ReportArguments& arguments) {
  const OnlineSettings settings =
      ReadOnlineSettings(PlusConfiguration::Load(arguments.calibration), arguments.calibration);
  const ResultLog log = Collect(arguments);
  std::optional<TruthTrack> truth;
  if (!arguments.truth.empty()) {
    truth.emplace(ReadSequence(arguments.truth), settings.emTimeOffset_s, arguments.truth);
  }
  const RunEvaluation evaluation = EvaluateRun(
      log.rows(), truth ? &*truth : nullptr, arguments.errorLimit_mm, settings.distrust.threshold);
  const std::string source = "live run of `emtrust run` at " + arguments.connect +
                             (truth ? ", judged against " + arguments.truth : ", no ground truth");
  const std::string summary =
      WriteReportFolder(arguments.output, log, evaluation,
                        DistrustPlotLimits{settings.distrust.threshold, arguments.errorLimit_mm,
                                           TipThresholdSettingTheState(settings)},
                        source);
  std::fputs(summary.c_str(), stdout);
  std::fprintf(stderr, "emtrust report: written to %s; its front page: %s\n",
               arguments.output.c_str(),
               (std::filesystem::path(arguments.output) / "report.html").string().c_str());
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto arguments = std::make_shared<ReportArguments>();
  CLI::App* report = app.add_subcommand(
      "report",
      "Connects to `emtrust run` as a downstream OpenIGTLink client, keeps the EMTrustStatus, "
      "tip transforms and Overlay images it publishes, and when the time is up (or on Ctrl-C) "
      "writes a report folder: report.html (its front page, one self-contained file), an overlay "
      "snapshot per state, a plot of distrust over time, results.csv and a summary; with the "
      "simulator's --truth, the paper's Tables 1 and 2 and roc.png.");
  report->add_option("--connect", arguments->connect, "The bridge's server, HOST:PORT")->required();
  report
      ->add_option("--calibration", arguments->calibration,
                   "The bridge's calibration (threshold, EM device time offset)")
      ->required()
      ->check(CLI::ExistingFile);
  report->add_option("--output", arguments->output, "Report folder (created)")->required();
  report->add_option("--duration", arguments->duration_s, "Seconds to listen; 0: until stopped")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  report
      ->add_option("--truth", arguments->truth,
                   "Ground truth recorded by `emtrust devices --truth` on the simulator")
      ->check(CLI::ExistingFile);
  report
      ->add_option("--error-limit", arguments->errorLimit_mm,
                   "True tip error in mm above which a sample counts as erroneous")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  report->callback([arguments] { Report(*arguments); });
}

}  // namespace emtrust::cli
