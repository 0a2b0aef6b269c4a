#pragma once

#include <atomic>

namespace emtrust::cli {

// Set by SIGINT and SIGTERM once InstallStopHandlers() has run: long-running verbs poll it and
// shut down cleanly (closing connections, finishing recordings).
extern std::atomic<bool> stopRequested;
void InstallStopHandlers();

}  // namespace emtrust::cli
