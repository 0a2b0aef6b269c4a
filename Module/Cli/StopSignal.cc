#include "StopSignal.h"

#include <csignal>

namespace emtrust::cli {

std::atomic<bool> stopRequested{false};

namespace {
// Lock-free, so safe in a signal handler.
void RequestStop(int) { stopRequested = true; }
}  // namespace

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = RequestStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace emtrust::cli
