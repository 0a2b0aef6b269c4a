// emtrust: the EMTrust command-line tool (ARCHITECTURE §4). Every verb exits non-zero with one
// line naming the file and the problem on bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "Commands.h"
#include "Host/HeapPolicy.h"

int main(int argc, char** argv) {
  emtrust::KeepLargeBlocksInTheHeap();
  CLI::App app{
      "EMTrust: online detection and correction of electromagnetic tracking errors of a "
      "laparoscopic ultrasound transducer (Feuerstein et al. 2008)",
      "emtrust"};
  app.require_subcommand(1);
  // One line for a bad command line too, like every other error of the tool.
  app.failure_message([](const CLI::App*, const CLI::Error& error) {
    return std::string("emtrust: ") + error.what() + " (see --help)\n";
  });
  emtrust::cli::AddCalibrateCommand(app);
  emtrust::cli::AddDetectCommand(app);
  emtrust::cli::AddDevicesCommand(app);
  emtrust::cli::AddEvaluateCommand(app);
  emtrust::cli::AddReportCommand(app);
  emtrust::cli::AddRunCommand(app);
  emtrust::cli::AddSimulateCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    // InputError for bad input; the IO layer's runtime_error for a file that cannot be written.
    std::fprintf(stderr, "emtrust: %s\n", error.what());
    return 1;
  }
  return 0;
}
