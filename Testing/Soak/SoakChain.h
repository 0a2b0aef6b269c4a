#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace emtrust::testing {

// The whole chain as a user runs it, for as long as a procedure: `emtrust devices` on the
// simulator's device set (the paper protocol, the laparoscope's video on a port of its own) →
// `emtrust run --record` with both upstreams and the Overlay on a port of its own → a
// downstream client (as Slicer would be) of both of run's ports. The simulator runs `speed`
// times faster than real time (`devices --speed`; the calibration's device time offsets
// shortened by it too, as the simulated latencies are), with smaller images than the device
// set's, so that a 20-minute soak fits a disk: each frame is recorded.
struct SoakOptions {
  std::string emtrust;    // the binary
  std::string deviceSet;  // the project's simulator set
  std::filesystem::path folder;
  std::string scenario = "paper-protocol";
  int seed = 1;
  double simulated_s = 1200.0;
  double speed = 2.0;
  // Simulated; memory is judged after it: one loop of the paper protocol, so that every phase
  // of it (the plate, the rod, the vision correction of distorted frames) has run once and the
  // code of each is in memory.
  double warmup_s = 210.0;
  int videoWidth = 360, videoHeight = 288;
  int bscanWidth = 410, bscanHeight = 308;
};

struct LatencyWindow {
  std::size_t samples = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
};

// Resident memory, kB: all of it (VmRSS), and the process's own allocations (RssAnon: without
// the pages of its program and libraries, which come in as their code is first run).
struct Memory {
  double resident_kB = 0.0;
  double anonymous_kB = 0.0;
};

struct SoakResult {
  // Of `run` and `devices` once warm and at the end.
  Memory runWarm, runEnd;
  Memory devicesWarm, devicesEnd;
  // What devices sent, by device name (its "sent" line), what of it went to a client (its "to a
  // client" line: run, once connected), and what run recorded of that.
  std::map<std::string, std::uint64_t> sent;
  std::map<std::string, std::uint64_t> delivered;
  std::uint64_t emRecorded = 0;      // frames of rec.igs.mha with ShaftToEmTracker
  std::uint64_t videoRecorded = 0;   // frames of rec_Video_Video.igs.mha, every one read
  std::uint64_t bscansRecorded = 0;  // frames of rec_Image_Image.igs.mha, every one read
  // Every sent EM sample's EMTrustStatus downstream, found by its stamp.
  std::uint64_t statusesMatched = 0;
  std::uint64_t emDropped = 0;  // recorded EM samples from the first status on without one
  std::uint64_t overlays = 0;   // Overlay frames downstream
  // An EM sample's send stamp to its status's arrival, in the first minute after the warm-up
  // and in the last minute.
  LatencyWindow first, last;
  std::string problems;  // what went wrong, empty when nothing did (lines of the processes too)
};

// Runs the chain; throws std::runtime_error when it cannot be set up.
SoakResult RunSoak(const SoakOptions& options);

}  // namespace emtrust::testing
