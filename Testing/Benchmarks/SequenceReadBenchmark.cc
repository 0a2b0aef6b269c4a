// Reading PLUS's 5000-frame water-tank tracker buffer (4 MB of header text). Baseline, measured
// in the same run: reading the file's bytes into memory, the floor any parser stands on.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "IO/Sequence/SequenceReader.h"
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

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
