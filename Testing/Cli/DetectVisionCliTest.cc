// `emtrust detect` with the vision-based correction, as a user runs it: the real binary on a
// small simulated recording of the mild protocol with its laparoscope video (360 × 288) and its
// true calibration — the columns in place, the corrected poses rigid and near the truth in what
// the image can see, the logic (RecordingVision) giving the same numbers — and the refusals. The
// mild protocol keeps the rod 25–70 mm away, where the bounds of VisionCorrectionTest hold; with
// the paper's metal (rods 12–30 mm away, EM errors past the search region's 10 mm margin) wrong
// edge pairs are accepted more often, which evaluate's Table 3 shows.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "CommandRun.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceStream.h"
#include "Pipeline/RecordingVision.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::JsonNumber;
using testing::RunEmtrust;

using CsvRow = std::vector<std::string>;

std::vector<CsvRow> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<CsvRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    CsvRow row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

// The 16 cells from `column` on as a matrix; false when they are empty.
bool MatrixAt(const CsvRow& row, std::size_t column, Eigen::Matrix4d* matrix) {
  if (row.at(column).empty()) return false;
  for (int k = 0; k < 16; ++k) (*matrix)(k / 4, k % 4) = std::stod(row.at(column + k));
  return true;
}

// Of the vision tip's position error against the truth, the part the image can see: along the
// normal of the plane through the camera centre and the true tip axis (the correction moves the
// axis into the segmented plane; a shift along the line of sight stays).
double ObservableError_mm(const Eigen::Vector3d& vision_mm, const Eigen::Matrix4d& tipTrue,
                          const Eigen::Vector3d& cameraCentre_mm, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d truth = tipTrue.topRightCorner<3, 1>();
  const Eigen::Vector3d normal =
      (truth - cameraCentre_mm).cross(tipTrue.topLeftCorner<3, 3>() * axis).normalized();
  return std::abs((vision_mm - truth).dot(normal));
}

double Rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / double(values.size()));
}

double Quantile(std::vector<double> values, double share) {
  std::sort(values.begin(), values.end());
  return values[std::size_t(share * double(values.size() - 1))];
}

constexpr std::size_t kVisionColumn = 38;  // after Timestamp … Reason and two matrices
constexpr std::size_t kReasonColumn = kVisionColumn + 16;
// Then the bending model's (issue 14), empty without a bending calibration.
constexpr std::size_t kTipDistrustColumn = kReasonColumn + 1;
constexpr std::size_t kModelColumn = kTipDistrustColumn + 3;
constexpr std::size_t kColumns = kModelColumn + 32 + 1;  // and TipFusedSigma_mm (issue 21)

class DetectVisionCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("emtrust_detect_vision_" + std::to_string(getpid()));
    fs::create_directories(folder_);
    int code = 0;
    std::string out = RunEmtrust(
        "simulate --scenario mild-protocol --seed 7 --duration 30 "
        "--video-size 360x288 --output " +
            File("rec.igs.mha") + " --truth-calibration " + File("truth.xml"),
        &code);
    ASSERT_EQ(code, 0) << out;
    fs::remove(File("rec_Ultrasound.igs.mha"));
    output_ = RunEmtrust("detect " + File("rec.igs.mha") + " --calibration " + File("truth.xml") +
                             " --output " + File("d.csv") + " --json",
                         &code);
    ASSERT_EQ(code, 0) << output_;
    rows_ = ReadCsv(File("d.csv"));
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }
  static std::string File(const std::string& name) { return (folder_ / name).string(); }

  // The recording's frames that are rows (those with ShaftToEmTracker, in order).
  static std::vector<std::size_t> RowFrames(const Sequence& recording) {
    std::vector<std::size_t> frames;
    for (std::size_t i = 0; i < recording.frameCount(); ++i) {
      if (FindTransform(recording.frame(i), "ShaftToEmTracker")) frames.push_back(i);
    }
    return frames;
  }

  static fs::path folder_;
  static std::string output_;
  static std::vector<CsvRow> rows_;
};
fs::path DetectVisionCli::folder_;
std::string DetectVisionCli::output_;
std::vector<CsvRow> DetectVisionCli::rows_;

TEST_F(DetectVisionCli, TheVisionColumnsFollowTheExistingOnes) {
  ASSERT_GT(rows_.size(), 100u);
  const CsvRow& header = rows_.front();
  ASSERT_EQ(header.size(), kColumns);
  EXPECT_EQ(header[0], "Timestamp");
  EXPECT_EQ(header[5], "Reason");
  EXPECT_EQ(header[6], "TipToTracker_m00");
  EXPECT_EQ(header[22], "TipRedundToTracker_m00");
  EXPECT_EQ(header[kVisionColumn], "TipVisionToTracker_m00");
  EXPECT_EQ(header[kVisionColumn + 7], "TipVisionToTracker_m13");
  EXPECT_EQ(header[kReasonColumn - 1], "TipVisionToTracker_m33");
  EXPECT_EQ(header[kReasonColumn], "VisionReason");
  EXPECT_EQ(header[kTipDistrustColumn], "TipDistrust_mm");
  EXPECT_EQ(header[kModelColumn], "TipModelToTracker_m00");
  EXPECT_EQ(header[kModelColumn + 16], "TipFusedToTracker_m00");
  EXPECT_EQ(header[kColumns - 2], "TipFusedToTracker_m33");
  EXPECT_EQ(header[kColumns - 1], "TipFusedSigma_mm");
}

TEST_F(DetectVisionCli, CorrectedRowsAreRigidAndNearTheTruthInWhatTheImageSees) {
  const Sequence recording = ReadSequence(File("rec.igs.mha"));
  const Sequence video = ReadSequence(File("rec_Laparoscope.igs.mha"));
  const std::vector<std::size_t> frames = RowFrames(recording);
  ASSERT_EQ(frames.size() + 1, rows_.size());
  std::vector<double> observable_mm, vision_mm, raw_mm;
  int withoutFrame = 0, notCorrected = 0;
  for (std::size_t r = 1; r < rows_.size(); ++r) {
    const CsvRow& row = rows_[r];
    ASSERT_EQ(row.size(), kColumns) << "row " << r;
    EXPECT_TRUE(row[kTipDistrustColumn].empty()) << "no bending calibration: empty";
    Eigen::Matrix4d tipVision;
    const bool hasMatrix = MatrixAt(row, kVisionColumn, &tipVision);
    const std::string& reason = row[kReasonColumn];
    if (reason != "corrected") {
      EXPECT_FALSE(hasMatrix) << "row " << r << ": " << reason;
      for (std::size_t c = kVisionColumn; c < kReasonColumn; ++c) EXPECT_EQ(row[c], "");
      ++(reason.empty() ? withoutFrame : notCorrected);
      continue;
    }
    ASSERT_TRUE(hasMatrix) << "row " << r;
    const Eigen::Matrix3d rotation = tipVision.topLeftCorner<3, 3>();
    EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    EXPECT_NEAR(rotation.determinant(), 1.0, 1e-9);
    EXPECT_EQ(tipVision.row(3), Eigen::RowVector4d(0, 0, 0, 1));

    const SequenceFrame& frame = recording.frame(frames[r - 1]);
    const Eigen::Matrix4d truth = FindTransform(frame, "TipTrueToTracker")->matrix;
    // The camera centre of the video frame nearest in time (for the plane's normal only).
    const auto nearest = std::min_element(video.frames().begin(), video.frames().end(),
                                          [&](const auto& a, const auto& b) {
                                            return std::abs(a.timestamp_s - frame.timestamp_s) <
                                                   std::abs(b.timestamp_s - frame.timestamp_s);
                                          });
    const Eigen::Vector3d camera =
        FindTransform(*nearest, "CameraTrueToTracker")->matrix.topRightCorner<3, 1>();
    const Eigen::Vector3d vision = tipVision.topRightCorner<3, 1>();
    observable_mm.push_back(ObservableError_mm(vision, truth, camera, Eigen::Vector3d::UnitZ()));
    vision_mm.push_back((vision - truth.topRightCorner<3, 1>()).norm());
    // The row's own tip may be INVALID (metal too near) where the frame's, interpolated, is not.
    Eigen::Matrix4d raw;
    if (MatrixAt(row, 6, &raw)) raw_mm.push_back((raw - truth).topRightCorner<3, 1>().norm());
  }
  std::printf(
      "%zu corrected, %d not (with a reason), %d rows without a frame; observable error "
      "RMS %.2f mm, 90%% %.2f mm; tip error RMS raw %.2f, vision %.2f mm\n",
      observable_mm.size(), notCorrected, withoutFrame, Rms(observable_mm),
      Quantile(observable_mm, 0.9), Rms(raw_mm), Rms(vision_mm));
  ASSERT_GT(observable_mm.size(), rows_.size() / 4);
  EXPECT_GT(notCorrected, 0);
  EXPECT_GT(withoutFrame, 0) << "the EM tracker samples faster than the video";
  // VisionCorrectionTest accepts 0.4 mm across the line of sight at 720 × 576 (tip ~90 mm
  // away); here the pixel is twice as large (360 × 288), so 0.8 mm. The truth is the EM
  // sample's, up to half a video frame (20 ms) from the image, and a few wrong edge pairs are
  // accepted (the rod in a dynamic distortion), hence the bound on the RMS and 90 % of rows.
  EXPECT_LT(Rms(observable_mm), 0.8);
  EXPECT_LT(Quantile(observable_mm, 0.9), 0.8);
  // What the image cannot see (along the line of sight) stays, so the whole error only drops.
  EXPECT_LT(Rms(vision_mm), Rms(raw_mm));

  const std::string json = output_.substr(output_.rfind('{', output_.find("\"Vision\"")));
  EXPECT_EQ(JsonNumber(json, "Corrected"), double(observable_mm.size()));
  EXPECT_EQ(JsonNumber(json, "Frames"), double(video.frameCount()));
  EXPECT_GT(JsonNumber(json, "TipErrorRms_mm"), JsonNumber(json, "TipVisionErrorRms_mm"));
}

TEST_F(DetectVisionCli, TheLogicGivesTheNumbersOfTheCommand) {
  const Sequence recording = ReadSequence(File("rec.igs.mha"));
  SequenceStream video(File("rec_Laparoscope.igs.mha"));
  std::string missing;
  const std::optional<VisionCalibration> calibration =
      VisionCalibrationOf(ReadCalibration(PlusConfiguration::Load(File("truth.xml"))), &missing);
  ASSERT_TRUE(calibration) << missing;
  struct Nearest {
    double gap_s;
    bool corrected;
    Eigen::Matrix4d tip;
    std::string reason;
  };
  std::map<std::size_t, Nearest> byFrame;
  std::vector<double> observable_mm;
  RecordingVision(*calibration, "video")
      .Run(
          recording, video,
          [&](const RecordedVisionFrame& frame) {
            EXPECT_EQ(frame.image->pixels, video.FramePixels(frame.videoFrameIndex))
                << "read in place, in the stream's buffer";
            if (!frame.emFrameIndex) return;
            const bool corrected = frame.correction != nullptr && frame.correction->corrected();
            if (corrected) {
              const SequenceFrame& own = *frame.videoFrame;
              observable_mm.push_back(ObservableError_mm(
                  frame.correction->tipVisionToTracker.translation(),
                  FindTransform(own, "TipTrueToTracker")->matrix,
                  FindTransform(own, "CameraTrueToTracker")->matrix.topRightCorner<3, 1>(),
                  calibration->tipAxisDirection));
            }
            auto [it, fresh] = byFrame.try_emplace(*frame.emFrameIndex);
            if (!fresh && it->second.gap_s <= frame.emGap_s) return;
            it->second = {
                frame.emGap_s, corrected,
                corrected ? frame.correction->tipVisionToTracker.matrix() : Eigen::Matrix4d::Zero(),
                frame.reason};
          },
          [](const std::string&) {});
  // Against the video frame's own truth, at the instant the image shows.
  std::printf("logic: %zu frames corrected, observable error RMS %.2f mm, 90%% %.2f mm\n",
              observable_mm.size(), Rms(observable_mm), Quantile(observable_mm, 0.9));
  EXPECT_LT(Rms(observable_mm), 0.8);

  const std::vector<std::size_t> frames = RowFrames(recording);
  for (std::size_t r = 1; r < rows_.size(); ++r) {
    const CsvRow& row = rows_[r];
    const auto it = byFrame.find(frames[r - 1]);
    if (it == byFrame.end()) {
      EXPECT_EQ(row[kReasonColumn], "") << "row " << r;
      continue;
    }
    EXPECT_EQ(row[kReasonColumn], it->second.reason) << "row " << r;
    Eigen::Matrix4d tip;
    ASSERT_EQ(MatrixAt(row, kVisionColumn, &tip), it->second.corrected) << "row " << r;
    if (it->second.corrected) {
      EXPECT_LT((tip - it->second.tip).norm(), 1e-12) << "row " << r;
    }
  }
}

TEST_F(DetectVisionCli, AnAnnotatedRecordingHoldsTheSameVisionResults) {
  int code = 0;
  const std::string out = RunEmtrust("detect " + File("rec.igs.mha") + " --calibration " +
                                         File("truth.xml") + " --output " + File("d.igs.mha"),
                                     &code);
  ASSERT_EQ(code, 0) << out;
  const Sequence annotated = ReadSequence(File("d.igs.mha"));
  fs::remove(File("d.igs.mha"));
  const std::vector<std::size_t> frames = RowFrames(annotated);
  ASSERT_EQ(frames.size() + 1, rows_.size());
  for (std::size_t r = 1; r < rows_.size(); ++r) {
    const SequenceFrame& frame = annotated.frame(frames[r - 1]);
    const std::string* reason = FindField(frame.fields, "VisionReason");
    EXPECT_EQ(reason != nullptr ? *reason : "", rows_[r][kReasonColumn]) << "row " << r;
    const SequenceTransform* tip = FindTransform(frame, "TipVisionToTracker");
    ASSERT_NE(tip, nullptr) << "every frame has it, row " << r;
    Eigen::Matrix4d fromCsv;
    ASSERT_EQ(MatrixAt(rows_[r], kVisionColumn, &fromCsv), IsValid(tip->status)) << "row " << r;
    if (IsValid(tip->status)) {
      EXPECT_LT((tip->matrix - fromCsv).norm(), 1e-9) << "row " << r;
    }
  }
}

TEST_F(DetectVisionCli, AMissingOrTrackingOnlyVideoIsRefused) {
  int code = 0;
  std::string out =
      RunEmtrust("detect " + File("rec.igs.mha") + " --calibration " + File("truth.xml") +
                     " --output " + File("x.csv") + " --video " + File("none.igs.mha"),
                 &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(out.find("none.igs.mha: --video: expected a tracked video recording"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("no such file"), std::string::npos) << out;
  out = RunEmtrust("detect " + File("rec.igs.mha") + " --calibration " + File("truth.xml") +
                       " --output " + File("x.csv") + " --video " + File("rec.igs.mha"),
                   &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(out.find("tracking-only recording without pixels"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(File("x.csv"))) << "refused before anything is written";
}

TEST_F(DetectVisionCli, ACalibrationWithoutACameraWarnsOnceAndLeavesTheColumnsEmpty) {
  std::ifstream in(File("truth.xml"));
  std::ofstream out(File("nocamera.xml"));
  for (std::string line; std::getline(in, line);) {
    if (line.find("<EMTrustCamera") == std::string::npos) out << line << '\n';
  }
  out.close();
  int code = 0;
  const std::string output =
      RunEmtrust("detect " + File("rec.igs.mha") + " --calibration " + File("nocamera.xml") +
                     " --output " + File("nocamera.csv"),
                 &code);
  ASSERT_EQ(code, 0) << output;
  const std::string warning = "the calibration has no camera (EMTrustCamera)";
  const std::size_t at = output.find(warning);
  EXPECT_NE(at, std::string::npos) << output;
  EXPECT_EQ(output.find(warning, at + 1), std::string::npos) << "once: " << output;
  const std::vector<CsvRow> rows = ReadCsv(File("nocamera.csv"));
  ASSERT_EQ(rows.size(), rows_.size());
  EXPECT_EQ(rows.front(), rows_.front());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    for (std::size_t c = kVisionColumn; c <= kReasonColumn; ++c) EXPECT_EQ(rows[r][c], "");
    // Everything before the vision columns is what detect writes with the camera.
    EXPECT_TRUE(std::equal(rows[r].begin(), rows[r].begin() + kVisionColumn, rows_[r].begin()));
  }
}

}  // namespace
}  // namespace emtrust
