// The IMAGE codec on laparoscope frames (RGB, 720x576 and 1920x1080), which the bridge decodes
// and encodes 25 times a second each. Baselines, measured in the same run on the same frame:
// OpenIGTLink's igtl::ImageMessage packing and unpacking it (with its CRC), and the library's
// byte-wise crc64 and our slicing-by-eight for the sum alone.
#include <benchmark/benchmark.h>
#include <igtl_util.h>

#include <chrono>

#include "IGTL/Crc64.h"
#include "IGTL/MessageCodec.h"
#include "LibraryImage.h"
#include "SecondsPerCall.h"

namespace emtrust {
namespace {

ImageMessage Frame(int width, int height) {
  ImageMessage image;
  image.deviceName = "Video_Video";
  image.timestamp_s = 1797299534.25;
  image.format = PixelFormat::kRgb8;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * height * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i * 131);
  return image;
}

// Times `ours` in the benchmark's loop and `baseline` beside it, and reports their ratio as
// `counter` with the bytes of the frame processed per second.
template <typename Ours, typename Baseline>
void AgainstBaseline(benchmark::State& state, const char* counter, std::size_t bytes,
                     const Ours& ours, const Baseline& baseline) {
  const double baseline_s = benchmarks::SecondsPerCall(baseline, 0.2);
  const double ours_s = benchmarks::SecondsPerIteration(state, ours);
  state.counters[counter] = ours_s / baseline_s;
  state.counters["baseline_ms"] = baseline_s * 1e3;
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(bytes));
}

// Crc64 as the codec calls it (folding where the processor can, else slicing), against the
// library's crc64 and, in the same run, the slicing way alone (`vs_slicing`).
void BM_Crc64(benchmark::State& state) {
  ImageMessage image = Frame(int(state.range(0)), int(state.range(1)));
  std::uint8_t* data = image.pixels.data();
  const std::size_t size = image.pixels.size();
  AgainstBaseline(
      state, "vs_igtl_crc64", size, [&] { benchmark::DoNotOptimize(Crc64(data, size)); },
      [&] { benchmark::DoNotOptimize(crc64(data, size, 0)); });
  const double slicing_s = benchmarks::SecondsPerCall(
      [&] { benchmark::DoNotOptimize(Crc64BySlicing(data, size)); }, 0.2);
  const double ours_s = state.counters["vs_igtl_crc64"] * state.counters["baseline_ms"] * 1e-3;
  state.counters["vs_slicing"] = ours_s / slicing_s;
  state.counters["slicing_ms"] = slicing_s * 1e3;
  state.counters["folding"] = Crc64ByFoldingAvailable();
}

// Into a reused buffer, as the bridge sends its frames (IgtlSceneSink): a fresh 6 MB buffer per
// 1080p frame would cost its page faults each time.
void BM_EncodeImage(benchmark::State& state) {
  const ImageMessage image = Frame(int(state.range(0)), int(state.range(1)));
  Bytes message;
  AgainstBaseline(
      state, "vs_igtl_pack", image.pixels.size(),
      [&] {
        EncodeImageInto(image, image.pixels.data(), image.pixels.size(), &message);
        benchmark::DoNotOptimize(message.data());
      },
      [&] { benchmark::DoNotOptimize(testing::PackedByTheLibrary(image)); });
}

void BM_DecodeImage(benchmark::State& state) {
  const ImageMessage image = Frame(int(state.range(0)), int(state.range(1)));
  const Bytes bytes = Encode(image);
  AgainstBaseline(
      state, "vs_igtl_unpack", image.pixels.size(),
      [&] { benchmark::DoNotOptimize(Decode(bytes.data(), bytes.size())); },
      [&] { benchmark::DoNotOptimize(testing::PixelsUnpackedByTheLibrary(bytes)); });
}

BENCHMARK(BM_Crc64)->Args({720, 576})->Args({1920, 1080})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeImage)->Args({720, 576})->Args({1920, 1080})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeImage)->Args({720, 576})->Args({1920, 1080})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
