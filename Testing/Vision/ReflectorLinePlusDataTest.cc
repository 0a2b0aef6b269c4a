#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "IO/Sequence/SequenceReader.h"
#include "Support/PlusData.h"
#include "Vision/ReflectorLine.h"

namespace emtrust {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Frame `index` as a colour image with the line drawn, into $EMTRUST_REFLECTOR_PNG_DIR.
void WriteFrameWithLine(const Sequence& sequence, std::size_t index, const ReflectorLine& line) {
  const char* folder = std::getenv("EMTRUST_REFLECTOR_PNG_DIR");
  if (folder == nullptr) return;
  const ImageGeometry& g = sequence.geometry();
  const cv::Mat grey(static_cast<int>(g.height), static_cast<int>(g.width), CV_8UC1,
                     const_cast<std::uint8_t*>(sequence.FramePixels(index)));
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  const double slope = line.directionY / line.directionX;
  const double right = g.width - 1.0;
  const cv::Point a(0, cvRound(line.pointY_px - line.pointX_px * slope));
  const cv::Point b(cvRound(right), cvRound(line.pointY_px + (right - line.pointX_px) * slope));
  cv::line(colour, a, b, cv::Scalar(0, 0, 255), 1);
  cv::imwrite(std::string(folder) + "/reflector_" + std::to_string(index) + ".png", colour);
}

struct Track {
  std::vector<double> depth_px;  // NaN where nothing was found
  std::vector<double> angle_deg;
  int found = 0;
};

Track DetectAll(const Sequence& sequence) {
  const ImageGeometry& g = sequence.geometry();
  const int width = static_cast<int>(g.width);
  ReflectorLineWorkspace workspace;
  Track track;
  for (std::size_t k = 0; k < sequence.frameCount(); ++k) {
    std::string reason;
    const std::optional<ReflectorLine> line = DetectReflectorLine(
        sequence.FramePixels(k), width, static_cast<int>(g.height), width, {}, &reason, workspace);
    track.depth_px.push_back(line ? line->depthAtCentre_px : NAN);
    track.angle_deg.push_back(line ? std::atan2(line->directionY, line->directionX) * 180 / kPi
                                   : NAN);
    if (!line) {
      ADD_FAILURE() << "frame " << k << ": " << reason;
      continue;
    }
    ++track.found;
    if (k % 50 == 0) WriteFrameWithLine(sequence, k, *line);
  }
  return track;
}

// Largest |d''| of the motion, taken as a sinusoid: amplitude from the depth range, period from
// how often the depth crosses its mean.
double PeakAcceleration(const Sequence& sequence, const std::vector<double>& depth) {
  const auto [low, high] = std::minmax_element(depth.begin(), depth.end());
  const double mean = 0.5 * (*low + *high);
  int crossings = 0;
  for (std::size_t k = 1; k < depth.size(); ++k)
    crossings += (depth[k - 1] < mean) != (depth[k] < mean);
  const double duration =
      sequence.frames().back().timestamp_s - sequence.frames().front().timestamp_s;
  const double omega = 2.0 * kPi / (2.0 * duration / std::max(crossings, 1));
  return 0.5 * (*high - *low) * omega * omega;
}

// The tank bottom moves up and down fast (about 110 px per 0.1 s at mid-stroke) and frames are
// sometimes dropped, so consecutive depths cannot be bounded by a few pixels. What is bounded
// is the curvature: the depth at t_k differs from the line through its neighbours by at most
// a_max * (t_k - t_k-1) * (t_k+1 - t_k) / 2 (Taylor with a_max the peak acceleration), plus
// 8 px for detection noise and a motion that is not quite a sinusoid. A jump to a reverberation
// (twice as deep) or a speckle cluster breaks that bound.
TEST(ReflectorLinePlusData, TracksTheWaterTankBottom) {
  EMTRUST_REQUIRE_PLUS_DATA(path, "WaterTankBottomTranslationVideoBuffer.igs.mha");
  const Sequence sequence = ReadSequence(path);
  ASSERT_EQ(sequence.geometry().elementType, ElementType::kUInt8);
  const Track track = DetectAll(sequence);
  ASSERT_EQ(track.found, static_cast<int>(sequence.frameCount()));
  const auto [low, high] = std::minmax_element(track.depth_px.begin(), track.depth_px.end());
  const double acceleration = PeakAcceleration(sequence, track.depth_px);
  std::cout << "found " << track.found << " of " << sequence.frameCount() << ", depth " << *low
            << " .. " << *high << " px, peak acceleration " << acceleration << " px/s^2\n";
  const auto [leastAngle, mostAngle] =
      std::minmax_element(track.angle_deg.begin(), track.angle_deg.end());
  double worstAngleStep = 0.0, worstOverBound = -1e9;
  for (std::size_t k = 1; k + 1 < track.depth_px.size(); ++k) {
    worstAngleStep =
        std::max(worstAngleStep, std::abs(track.angle_deg[k] - track.angle_deg[k - 1]));
    const double t0 = sequence.frame(k - 1).timestamp_s, t1 = sequence.frame(k).timestamp_s,
                 t2 = sequence.frame(k + 1).timestamp_s;
    const double w = (t1 - t0) / (t2 - t0);
    const double predicted = (1 - w) * track.depth_px[k - 1] + w * track.depth_px[k + 1];
    const double bound = 0.5 * acceleration * (t1 - t0) * (t2 - t1) + 8.0;
    const double off = std::abs(track.depth_px[k] - predicted);
    worstOverBound = std::max(worstOverBound, off - bound);
    EXPECT_LE(off, bound) << "frame " << k;
  }
  std::cout << "angle " << *leastAngle << " .. " << *mostAngle << " deg, worst step "
            << worstAngleStep << " deg, worst margin to the curvature bound " << -worstOverBound
            << " px\n";
  // Not level: in this recording the bottom's image tilts between about 0 and -16 deg in step
  // with the motion (seen in the frames), so bound its size and its change per frame.
  EXPECT_LT(std::max(std::abs(*leastAngle), std::abs(*mostAngle)), 20.0);
  EXPECT_LT(worstAngleStep, 10.0);
}

}  // namespace
}  // namespace emtrust
