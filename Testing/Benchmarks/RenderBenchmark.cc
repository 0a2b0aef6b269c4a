// The simulator's images: a laparoscope frame at 720 × 576 and 1920 × 1080 and a 640 × 480
// B-scan, each with its ratio to a baseline timed in the same run (cv::remap of a frame of the
// same size through the same lens, cv::GaussianBlur 5 × 5 of the same B-scan).
// BM_SimulatorRealTime reports how many times real time one core renders 25 fps video plus
// 20 fps ultrasound (goal: ≥ 5).
#include <benchmark/benchmark.h>

#include <chrono>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "SampleScenes.h"
#include "SecondsPerCall.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "Simulation/Render/UltrasoundRenderer.h"
#include "Vision/ImageBufferMat.h"

namespace emtrust {
namespace {

// Timed baselines and figures: at least 20 calls and 0.2 s each.
template <typename Run>
double SecondsPerCall(const Run& run) {
  return benchmarks::SecondsPerCall(run, 0.2);
}

// A full-frame undistortion with the same lens through precomputed fixed-point maps: what a
// vision pipeline pays per frame anyway.
double RemapSeconds(const CameraModel& camera, const Rgb8Image& frame) {
  const cv::Matx33d k(camera.fx_px(), 0, camera.cx_px(), 0, camera.fy_px(), camera.cy_px(), 0, 0,
                      1);
  const LensDistortion& d = camera.distortion();
  cv::Mat map1, map2, out;
  cv::initUndistortRectifyMap(k, std::vector<double>{d.k1, d.k2, d.p1, d.p2, d.k3}, cv::noArray(),
                              k, cv::Size(camera.width_px(), camera.height_px()), CV_16SC2, map1,
                              map2);
  const cv::Mat in = AsMat(frame);
  return SecondsPerCall([&] { cv::remap(in, out, map1, map2, cv::INTER_LINEAR); });
}

double LaparoscopeSeconds(const LaparoscopeRenderer& renderer, Rgb8Image& frame) {
  const LaparoscopeScene scene = testing::SampleLaparoscopeScene();
  return SecondsPerCall([&] { benchmark::DoNotOptimize(renderer.Render(scene, frame)); });
}

double BScanSeconds(const UltrasoundRenderer& renderer, Gray8Image& bscan) {
  int frame = 0;
  return SecondsPerCall(
      [&] { renderer.Render(testing::SampleImageToPhantom(0.01 * (frame++ % 100), 0.0), bscan); });
}

void BM_LaparoscopeFrame(benchmark::State& state) {
  const CameraModel camera = CameraModel::DefaultLaparoscope().Scaled(
      static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const LaparoscopeRenderer renderer(camera, 7);
  const LaparoscopeScene scene = testing::SampleLaparoscopeScene();
  Rgb8Image frame;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(scene, frame));
  const double ours_s = LaparoscopeSeconds(renderer, frame);
  const double remap_s = RemapSeconds(camera, frame);
  state.counters["frame_ms"] = 1e3 * ours_s;
  state.counters["remap_ms"] = 1e3 * remap_s;
  state.counters["time_ratio_to_remap"] = ours_s / remap_s;
}
BENCHMARK(BM_LaparoscopeFrame)->Args({720, 576})->Args({1920, 1080})->Unit(benchmark::kMillisecond);

void BM_BScan(benchmark::State& state) {
  const UltrasoundRenderer renderer(BScanGeometry{}, testing::SampleWaterTank(), 7);
  Gray8Image bscan;
  int frame = 0;
  for (auto _ : state) {
    renderer.Render(testing::SampleImageToPhantom(0.01 * (frame++ % 100), 0.0), bscan);
  }
  const double ours_s = BScanSeconds(renderer, bscan);
  cv::Mat blurred;
  const cv::Mat in = AsMat(bscan);
  const double blur_s = SecondsPerCall([&] { cv::GaussianBlur(in, blurred, cv::Size(5, 5), 0); });
  state.counters["bscan_ms"] = 1e3 * ours_s;
  state.counters["blur_ms"] = 1e3 * blur_s;
  state.counters["time_ratio_to_blur"] = ours_s / blur_s;
}
BENCHMARK(BM_BScan)->Unit(benchmark::kMillisecond);

// One second of simulation is 25 laparoscope frames and 20 B-scans.
void BM_SimulatorRealTime(benchmark::State& state) {
  const LaparoscopeRenderer laparoscope(CameraModel::DefaultLaparoscope(), 7);
  const UltrasoundRenderer ultrasound(BScanGeometry{}, testing::SampleWaterTank(), 7);
  Rgb8Image frame;
  Gray8Image bscan;
  const LaparoscopeScene scene = testing::SampleLaparoscopeScene();
  for (auto _ : state) {
    benchmark::DoNotOptimize(laparoscope.Render(scene, frame));
    ultrasound.Render(testing::SampleImageToPhantom(1.0, 0.0), bscan);
  }
  const double perSecond_s =
      25.0 * LaparoscopeSeconds(laparoscope, frame) + 20.0 * BScanSeconds(ultrasound, bscan);
  state.counters["realtime_factor"] = 1.0 / perSecond_s;
  state.counters["goal_realtime_factor"] = 5.0;
}
BENCHMARK(BM_SimulatorRealTime)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
