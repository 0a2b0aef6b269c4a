// Reflector-line detection on one synthetic 820x616 B-scan (speckle, a 10 deg reflector, its
// reverberation, blobs), against the OpenCV baseline on the same frame: Canny + HoughLinesP.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "Vision/ReflectorLine.h"
#include "Vision/SyntheticBScan.h"

namespace {

const std::vector<std::uint8_t>& Frame() {
  static const std::vector<std::uint8_t> pixels = [] {
    emtrust::testing::BScanSpec spec;
    spec.angle_deg = 10.0;
    return emtrust::testing::MakeBScan(spec);
  }();
  return pixels;
}

void BM_DetectReflectorLine(benchmark::State& state) {
  const emtrust::testing::BScanSpec spec;
  emtrust::ReflectorLineWorkspace workspace;
  std::string reason;
  for (auto _ : state) {
    auto line = emtrust::DetectReflectorLine(Frame().data(), spec.width, spec.height, spec.width,
                                             {}, &reason, workspace);
    benchmark::DoNotOptimize(line);
  }
}
BENCHMARK(BM_DetectReflectorLine)->Unit(benchmark::kMicrosecond);

void BM_CannyHoughLinesP(benchmark::State& state) {
  const emtrust::testing::BScanSpec spec;
  const cv::Mat image(spec.height, spec.width, CV_8UC1, const_cast<std::uint8_t*>(Frame().data()));
  cv::Mat edges;
  std::vector<cv::Vec4i> lines;
  for (auto _ : state) {
    cv::Canny(image, edges, 50, 150);
    cv::HoughLinesP(edges, lines, 1, CV_PI / 180, 80, 100, 10);
    benchmark::DoNotOptimize(lines.data());
  }
}
BENCHMARK(BM_CannyHoughLinesP)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
