// Reading PLUS sequence files.
//  - PLUS's 5000-frame water-tank tracker buffer (4 MB of header text). Baseline, measured in the
//    same run: reading the file's bytes into memory, the floor any parser stands on.
//  - A tracked video, 200 frames of 720x576 RGB, raw and compressed: frames per second read frame
//    by frame (SequenceStream, the memory of one frame), against the whole-file reader
//    (ReadSequence, the memory of all of them) in the same run, each frame's pixels looked at.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "IO/Sequence/SequenceAppender.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceStream.h"
#include "IO/Sequence/SequenceWriter.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

constexpr const char* kTrackerBuffer = "WaterTankBottomTranslationTrackerBuffer.igs.mha";

std::string PathOrSkip(benchmark::State& state) {
  const std::string path = testing::FindPlusDataFile(kTrackerBuffer);
  if (path.empty()) state.SkipWithError(testing::PlusDataMissingMessage(kTrackerBuffer).c_str());
  return path;
}

void BM_FileBytesBaseline(benchmark::State& state) {
  const std::string path = PathOrSkip(state);
  if (path.empty()) return;
  for (auto _ : state) {
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    std::string bytes(static_cast<std::size_t>(file.tellg()), '\0');
    file.seekg(0);
    file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    benchmark::DoNotOptimize(bytes);
  }
}
BENCHMARK(BM_FileBytesBaseline)->Unit(benchmark::kMillisecond);

void BM_ReadTrackerBuffer(benchmark::State& state) {
  const std::string path = PathOrSkip(state);
  if (path.empty()) return;
  for (auto _ : state) benchmark::DoNotOptimize(ReadSequence(path));
}
BENCHMARK(BM_ReadTrackerBuffer)->Unit(benchmark::kMillisecond);

constexpr std::size_t kVideoFrames = 200;

// A laparoscope-like picture: smooth shading, a bright disc moving across it, sensor noise; the
// noise keeps deflate from doing better than it does on real video.
void PaintFrame(std::size_t index, std::mt19937& random, std::vector<std::uint8_t>* pixels) {
  constexpr int kWidth = 720, kHeight = 576;
  std::uniform_int_distribution<int> noise(-3, 3);
  const double cx = 100.0 + 2.0 * double(index), cy = 288.0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      const int base = r2 < 60.0 * 60.0 ? 230 : 60 + (x + 2 * y) / 16;
      std::uint8_t* p = pixels->data() + 3 * (std::size_t(y) * kWidth + x);
      for (int c = 0; c < 3; ++c)
        p[c] = std::uint8_t(std::clamp(base - 30 * c + noise(random), 0, 255));
    }
  }
}

// The video file for `compress`, written once into the temporary folder.
const std::string& VideoFile(bool compress) {
  static const std::string folder = [] {
    const auto path = std::filesystem::temp_directory_path() /
                      ("emtrust_sequence_benchmark_" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    return path.string();
  }();
  static std::string paths[2];
  std::string& path = paths[compress ? 1 : 0];
  if (!path.empty()) return path;
  ImageGeometry geometry;
  geometry.width = 720;
  geometry.height = 576;
  geometry.components = 3;
  const std::string raw = folder + "/video.igs.mha";
  if (!std::filesystem::exists(raw)) {
    SequenceAppender appender(raw, geometry);
    std::mt19937 random(7);
    std::vector<std::uint8_t> pixels(geometry.FrameBytes());
    for (std::size_t k = 0; k < kVideoFrames; ++k) {
      SequenceFrame frame;
      frame.timestamp_s = 0.04 * double(k);
      frame.imageStatus = ImageStatus::kOk;
      frame.transforms.push_back({"LapBodyToTracker", Eigen::Matrix4d::Identity()});
      PaintFrame(k, random, &pixels);
      appender.Append(frame, pixels.data());
    }
    appender.Close();
  }
  path = raw;
  if (compress) {
    path = folder + "/video-compressed.igs.mha";
    WriteSequence(path, ReadSequence(raw), {true});
  }
  return path;
}

// What a reader does with a frame, at least: looks at it.
std::uint64_t LookAt(const std::uint8_t* pixels, std::size_t bytes) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < bytes; i += 512) sum += pixels[i];
  return sum;
}

double WholeFileSeconds(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const Sequence video = ReadSequence(path);
  std::uint64_t sum = 0;
  for (std::size_t k = 0; k < video.frameCount(); ++k) {
    sum += LookAt(video.FramePixels(k), video.geometry().FrameBytes());
  }
  benchmark::DoNotOptimize(sum);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double StreamSeconds(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  SequenceStream video(path);
  std::uint64_t sum = 0;
  for (std::size_t k = 0; k < video.frameCount(); ++k) {
    sum += LookAt(video.FramePixels(k), video.geometry().FrameBytes());
  }
  benchmark::DoNotOptimize(sum);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Both readers over the same file, alternating, the best of five of each (the file in the page
// cache after the first reading): frames per second and their ratio.
void BM_VideoFramesPerSecond(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  const std::string& path = VideoFile(compress);
  double whole_s = 1e30, stream_s = 1e30;
  for (auto _ : state) {
    StreamSeconds(path);
    for (int round = 0; round < 5; ++round) {
      whole_s = std::min(whole_s, WholeFileSeconds(path));
      stream_s = std::min(stream_s, StreamSeconds(path));
    }
  }
  state.counters["stream_frames_per_s"] = double(kVideoFrames) / stream_s;
  state.counters["whole_file_frames_per_s"] = double(kVideoFrames) / whole_s;
  state.counters["stream_to_whole_file_ratio"] = whole_s / stream_s;
  state.counters["file_MB"] = double(std::filesystem::file_size(path)) / 1e6;
  state.SetLabel(compress ? "compressed (CompressedData)" : "raw");
}
BENCHMARK(BM_VideoFramesPerSecond)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace emtrust

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ignored;
  std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                  ("emtrust_sequence_benchmark_" + std::to_string(getpid())),
                              ignored);
  return 0;
}
