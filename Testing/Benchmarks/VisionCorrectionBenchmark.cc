// The vision-based correction per laparoscope frame at 720 × 576 and 1920 × 1080, with its ratio
// to a baseline timed in the same run on the same frame: OpenCV's Canny and HoughLinesP (same
// parameters) over the whole grey frame, without undistortion or anything else (goal at 1080p:
// ≤ 0.5). The tip's axis error before and after the correction is reported beside the times.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <chrono>
#include <opencv2/imgproc.hpp>

#include "SecondsPerCall.h"
#include "Simulation/Render/LaparoscopeRenderer.h"
#include "TipScene.h"
#include "Vision/ImageBufferMat.h"
#include "Vision/VisionCorrection.h"

namespace emtrust {
namespace {

// Timed baselines and figures: at least 20 calls and 0.3 s each.
template <typename Run>
double SecondsPerCall(const Run& run) {
  return benchmarks::SecondsPerCall(run, 0.3);
}

// The sample tip with the pencil of figure 2 behind it, seen with an EM error of 4 mm across
// the line of sight and 2.5° out of the mean plane.
struct BenchmarkFrame {
  testing::TipView view = testing::SampleTipView();
  Rigid3 emTipToTracker;
  Rgb8Image frame;
};

BenchmarkFrame MakeFrame(const CameraModel& camera) {
  BenchmarkFrame f;
  const Eigen::Vector3d b = f.view.tipToCamera * f.view.tipAxisBase_mm;
  const Eigen::Vector3d d = f.view.tipToCamera.linear() * f.view.tipAxisDirection;
  const Eigen::Vector3d lateral = d.cross(b).normalized();
  f.emTipToTracker = testing::DistortedTipToTracker(f.view, lateral.cross(d), 2.5, 4.0 * lateral);
  LaparoscopeScene scene;
  scene.tip = f.view.Tool();
  ToolCylinder pencil;
  pencil.base_mm = b + Eigen::Vector3d(-70.0, -40.0, 25.0);
  pencil.direction = Eigen::Vector3d(0.75, 0.62, -0.1).normalized();
  pencil.length_mm = 120.0;
  pencil.diameter_mm = 7.0;
  pencil.material = ToolMaterial::Pencil();
  scene.distractor = pencil;
  LaparoscopeRenderer(camera, 7).Render(scene, f.frame);
  return f;
}

void BM_VisionCorrection(benchmark::State& state) {
  const CameraModel camera =
      CameraModel::DefaultLaparoscope().Scaled(int(state.range(0)), int(state.range(1)));
  BenchmarkFrame f = MakeFrame(camera);
  VisionCorrector corrector(camera, f.view.tipAxisBase_mm, f.view.tipAxisDirection);
  for (auto _ : state) {
    benchmark::DoNotOptimize(corrector.Correct(f.frame, f.view.cameraToTracker, f.emTipToTracker));
  }
  const double ours_s =
      SecondsPerCall([&] { corrector.Correct(f.frame, f.view.cameraToTracker, f.emTipToTracker); });
  const SegmentationOptions& s = corrector.options().segmentation;
  cv::Mat grey, edges;
  std::vector<cv::Vec4i> lines;
  cv::cvtColor(AsMat(f.frame), grey, cv::COLOR_RGB2GRAY);
  const double baseline_s = SecondsPerCall([&] {
    cv::Canny(grey, edges, s.cannyLow, s.cannyHigh, s.cannyAperture, true);
    cv::HoughLinesP(edges, lines, s.houghRho_px, s.houghTheta_deg * CV_PI / 180.0, s.houghVotes,
                    s.minSegmentLength_px, s.maxSegmentGap_px);
  });
  const VisionCorrectionResult& result =
      corrector.Correct(f.frame, f.view.cameraToTracker, f.emTipToTracker);
  const testing::AxisError before = testing::AxisErrorOf(f.view, f.emTipToTracker);
  const testing::AxisError after =
      result.corrected() ? testing::AxisErrorOf(f.view, result.tipVisionToTracker) : before;
  state.counters["frame_ms"] = 1e3 * ours_s;
  state.counters["canny_hough_full_ms"] = 1e3 * baseline_s;
  state.counters["time_ratio_to_full_frame"] = ours_s / baseline_s;
  state.counters["roi_pixel_share"] =
      result.roi.pixelCount() / (camera.width_px() * camera.height_px());
  state.counters["corrected"] = result.corrected();
  state.counters["angle_before_deg"] = before.angle_deg;
  state.counters["angle_after_deg"] = after.angle_deg;
  state.counters["distance_before_mm"] = before.distance_mm;
  state.counters["distance_after_mm"] = after.distance_mm;
}
BENCHMARK(BM_VisionCorrection)->Args({720, 576})->Args({1920, 1080})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emtrust

BENCHMARK_MAIN();
