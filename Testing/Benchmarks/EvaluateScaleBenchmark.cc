// `emtrust evaluate` and `emtrust detect` on recordings of a procedure's length, each command a
// process of its own as a user runs it:
// - BM_PeakMemoryByLength/N: the peak resident memory (the kernel's ru_maxrss, as
//   /usr/bin/time -v gives it) of evaluate and of detect with the video, on the simulator's paper
//   protocol of N seconds against the same on 20 s, in the same run: streaming keeps it flat.
// - BM_EvaluateJobs: 4 recordings evaluated with --jobs 2 against --jobs 1, in the same run: the
//   throughput ratio, and whether the tables came out byte for byte the same.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "ChildProcess.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::ChildProcess;

// The recordings are made once for all cases and removed at the end (kFolder is destroyed after
// removeFolder, declared after it).
const fs::path kFolder =
    fs::temp_directory_path() / ("emtrust_evaluate_scale_" + std::to_string(getpid()));
struct RemoveFolder {
  ~RemoveFolder() { fs::remove_all(kFolder); }
} removeFolder;

const fs::path& Folder() { return kFolder; }

struct Finished {
  double peak_MB = 0.0;
  double wall_s = 0.0;
};

// Runs `emtrust ARGUMENTS` to its end (at most an hour); throws when it fails.
Finished RunEmtrust(const std::vector<std::string>& arguments, const std::string& log) {
  const auto start = std::chrono::steady_clock::now();
  ChildProcess process(arguments, Folder() / log, std::chrono::hours(1));
  const int code = process.Wait();
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  if (code != 0) throw std::runtime_error("emtrust " + arguments.front() + ": " + process.Errors());
  return {double(process.peakResident_kB()) / 1024.0, took.count()};
}

// The paper protocol of `seconds`, seed `seed`, with its video of `videoSize` ("720x576", the
// device set's) and no B-scans (the commands here do not read them); its true calibration in
// t.xml.
std::string Simulate(int seconds, int seed, const std::string& videoSize = "720x576") {
  const std::string name =
      "p" + std::to_string(seconds) + "s" + std::to_string(seed) + "v" + videoSize + ".igs.mha";
  const fs::path path = Folder() / name;
  if (!fs::exists(path)) {
    RunEmtrust({"simulate", "--scenario", "paper-protocol", "--seed", std::to_string(seed),
                "--duration", std::to_string(seconds), "--no-bscans", "--video-size", videoSize,
                "--output", path.string(), "--truth-calibration", (Folder() / "t.xml").string()},
               "simulate.txt");
  }
  return path.string();
}

struct Peaks {
  double evaluate_MB = 0.0;
  double detect_MB = 0.0;
};

Peaks PeaksOf(const std::string& recording) {
  const std::string calibration = (Folder() / "t.xml").string();
  Peaks peaks;
  peaks.evaluate_MB = RunEmtrust({"evaluate", recording, "--calibration", calibration, "--output",
                                  (Folder() / "evaluated").string(), "--jobs", "1"},
                                 "evaluate.txt")
                          .peak_MB;
  peaks.detect_MB = RunEmtrust({"detect", recording, "--calibration", calibration, "--output",
                                (Folder() / "detected.csv").string()},
                               "detect.txt")
                        .peak_MB;
  return peaks;
}

void BM_PeakMemoryByLength(benchmark::State& state) {
  const int seconds = int(state.range(0));
  // 10 minutes of PAL video are 9.4 GB, and twice that while the simulator joins the file: half
  // the size there, against 20 s of the same size.
  const std::string videoSize = state.range(1) != 0 ? "720x576" : "360x288";
  state.SetLabel(videoSize);
  Peaks shorter, longer;
  try {
    fs::create_directories(Folder());
    const std::string base = Simulate(20, 1, videoSize);
    const std::string recording = Simulate(seconds, 1, videoSize);
    for (auto _ : state) {
      shorter = PeaksOf(base);
      longer = PeaksOf(recording);
    }
    fs::remove(recording);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  benchmark::UserCounters& c = state.counters;
  c["evaluate_peak_MB"] = longer.evaluate_MB;
  c["evaluate_peak_20s_MB"] = shorter.evaluate_MB;
  c["evaluate_peak_ratio"] = longer.evaluate_MB / shorter.evaluate_MB;
  c["detect_peak_MB"] = longer.detect_MB;
  c["detect_peak_20s_MB"] = shorter.detect_MB;
  c["detect_peak_ratio"] = longer.detect_MB / shorter.detect_MB;
}
// 60 s of PAL video (the goal: ≤ 1.2× the 20 s peak + 50 MB, ≤ 400 MB) and 10 minutes of half
// its size (flat). Args: seconds, full size.
BENCHMARK(BM_PeakMemoryByLength)
    ->Args({60, 1})
    ->Args({600, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Whether every table (.csv) and summary.json of folder `a` is byte for byte that of `b`.
bool SameTables(const fs::path& a, const fs::path& b) {
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".csv" && name != "summary.json") continue;
    if (Bytes(entry.path()) != Bytes(b / name)) return false;
    ++compared;
  }
  return compared > 0;
}

void BM_EvaluateJobs(benchmark::State& state) {
  const int seconds = int(state.range(0));
  std::vector<std::string> recordings;
  Finished serial, parallel;
  bool same = false;
  try {
    fs::create_directories(Folder());
    for (int seed = 1; seed <= 4; ++seed) recordings.push_back(Simulate(seconds, seed));
    auto evaluate = [&](const char* jobs, const fs::path& output) {
      std::vector<std::string> arguments{"evaluate"};
      arguments.insert(arguments.end(), recordings.begin(), recordings.end());
      arguments.insert(arguments.end(), {"--calibration", (Folder() / "t.xml").string(), "--output",
                                         output.string(), "--jobs", jobs});
      return RunEmtrust(arguments, std::string("evaluate-jobs-") + jobs + ".txt");
    };
    for (auto _ : state) {
      serial = evaluate("1", Folder() / "serial");
      parallel = evaluate("2", Folder() / "parallel");
    }
    same = SameTables(Folder() / "serial", Folder() / "parallel");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  benchmark::UserCounters& c = state.counters;
  c["jobs2_vs_serial_throughput"] = serial.wall_s / parallel.wall_s;
  c["serial_s"] = serial.wall_s;
  c["jobs2_s"] = parallel.wall_s;
  c["jobs2_peak_MB"] = parallel.peak_MB;
  c["tables_identical"] = same ? 1.0 : 0.0;
}
// Four recordings of 60 s each, their video included.
BENCHMARK(BM_EvaluateJobs)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
