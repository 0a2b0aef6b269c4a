#include "DetectVision.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceFormat.h"
#include "Pipeline/RecordingDetector.h"
#include "Pipeline/RecordingVision.h"
#include "Progress.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

constexpr int kWarningsShown = 5;

// The frame's valid, rigid TipTrueToTracker, or null.
const SequenceTransform* TruthOf(const SequenceFrame& frame) {
  const SequenceTransform* truth = FindTransform(frame, names::kTipTrueToTracker);
  Rigid3 pose;
  if (truth == nullptr || !IsValid(truth->status) ||
      !TryMakeRigid(truth->matrix, RigidTolerance(), &pose, nullptr)) {
    return nullptr;
  }
  return truth;
}

std::string DistortionOf(const SequenceFrame& video, const SequenceFrame& tracking) {
  for (const SequenceFrame* frame : {&video, &tracking}) {
    if (const std::string* value = FindField(frame->fields, "Distortion")) return *value;
  }
  return "all";
}

}  // namespace

std::string DetectVision::ChooseVideo(const std::string& recording, const std::string& video,
                                      bool noVideo) {
  if (noVideo) return "";
  if (!video.empty()) {
    if (!std::filesystem::is_regular_file(video)) {
      throw InputError(video, "--video", "a tracked video recording (.igs.mha/.igs.nrrd)",
                       "no such file");
    }
    return video;
  }
  const std::string companion = CompanionPath(recording, "Laparoscope");
  return std::filesystem::is_regular_file(companion) ? companion : "";
}

DetectVision::DetectVision(const std::string& videoPath, const EMTrustCalibration& calibration,
                           const Sequence& recording, std::vector<TipSearch> searches)
    : cells_(recording.frameCount()) {
  if (videoPath.empty()) return;
  std::string missing;
  const std::optional<VisionCalibration> vision = VisionCalibrationOf(calibration, &missing);
  if (!vision) {
    Warn("detect", "no vision-based correction of " + videoPath + ": the calibration has no " +
                       missing + "; TipVisionToTracker and VisionReason left empty");
    return;
  }
  SequenceStream video = OpenRecording(videoPath, "detect");
  RecordingVision::RequireVideo(video, videoPath);
  ran_ = true;
  Progress progress("emtrust detect: " + videoPath, video.frameCount(), 300);
  int warnings = 0;
  RecordingVision pass(*vision, videoPath);
  pass.SetTipSearches(std::move(searches));
  try {
    pass.Run(
        recording, video,
        [&](const RecordedVisionFrame& frame) {
          ++frames_;
          if (!frame.emFrameIndex) {
            ++unmatched_;
            return;
          }
          std::optional<Entry>& entry = cells_[*frame.emFrameIndex];
          if (entry && entry->cell.gap_s <= frame.emGap_s) return;  // a nearer frame has it
          entry.emplace();
          entry->cell.corrected = frame.correction != nullptr && frame.correction->corrected();
          if (entry->cell.corrected) {
            entry->cell.tipVisionToTracker = frame.correction->tipVisionToTracker;
          }
          entry->cell.reason = frame.reason;
          entry->cell.gap_s = frame.emGap_s;
          const SequenceFrame& tracking = recording.frame(*frame.emFrameIndex);
          entry->distortion = DistortionOf(*frame.videoFrame, tracking);
          const SequenceTransform* truth = TruthOf(*frame.videoFrame);
          if (truth == nullptr) truth = TruthOf(tracking);
          if (truth != nullptr && entry->cell.corrected) {
            const Eigen::Vector3d true_mm = truth->matrix.topRightCorner<3, 1>();
            entry->vision_mm = (entry->cell.tipVisionToTracker.translation() - true_mm).norm();
            entry->raw_mm = (frame.tipToTracker.translation() - true_mm).norm();
          }
        },
        [&](const std::string& message) {
          if (++warnings <= kWarningsShown) Warn("detect", message);
        },
        [&](std::size_t done) { progress.Update(done); });
  } catch (const InputError& error) {
    // A video cut short or damaged part way: what came before it is kept, and said.
    videoError_ = error.what();
    Warn("detect", videoPath + ": the vision-based correction stopped after " +
                       std::to_string(frames_) + " frames, which are in the output");
  }
  if (warnings > kWarningsShown) {
    Warn("detect", std::to_string(warnings) + " warnings about " + videoPath + " in all");
  }
  Tally();
}

void DetectVision::Tally() {
  for (const std::optional<Entry>& entry : cells_) {
    if (!entry) continue;
    ++written_;
    corrected_ += entry->cell.corrected;
    if (!std::isfinite(entry->vision_mm)) continue;
    Figures* row = nullptr;
    for (Figures& figures : figures_) {
      if (figures.distortion == entry->distortion) row = &figures;
    }
    if (row == nullptr) row = &figures_.emplace_back(Figures{entry->distortion, {}, {}});
    row->vision.Add(entry->vision_mm);
    row->raw.Add(entry->raw_mm);
  }
}

const VisionCell* DetectVision::CellOf(std::size_t frameIndex) const {
  const std::optional<Entry>& entry = cells_.at(frameIndex);
  return entry ? &entry->cell : nullptr;
}

void DetectVision::Print() const {
  if (!ran_) return;
  std::fprintf(stderr,
               "emtrust detect: vision-based correction: %ld video frames, %ld written to the "
               "nearest EM sample, %ld of them corrected\n",
               frames_, written_, corrected_);
  if (unmatched_ > 0) {
    std::fprintf(stderr,
                 "emtrust detect: %ld video frames have no EM sample within MaxPoseGapSec and "
                 "are in no row\n",
                 unmatched_);
  }
  if (const long displaced = frames_ - unmatched_ - written_; displaced > 0) {
    std::fprintf(stderr,
                 "emtrust detect: %ld video frames share their nearest EM sample with a frame "
                 "nearer to it and are in no row\n",
                 displaced);
  }
  if (figures_.empty()) return;
  std::fprintf(stderr,
               "  tip position error in mm on the corrected frames against the frame's truth,\n"
               "  RMS (first line) and maximum (second line), raw and vision-corrected:\n"
               "  %-10s %7s %9s %9s\n",
               "distortion", "frames", "raw", "vision");
  for (const Figures& row : figures_) {
    std::fprintf(stderr, "  %-10s %7ld %9.2f %9.2f\n  %-10s %7s %9.2f %9.2f\n",
                 row.distortion.c_str(), row.vision.count, row.raw.rms(), row.vision.rms(), "", "",
                 row.raw.maximum, row.vision.maximum);
  }
}

void DetectVision::AddJson(JsonObject* json) const {
  if (!ran_) return;
  JsonObject vision;
  vision.Integer("Frames", frames_).Integer("Written", written_).Integer("Corrected", corrected_);
  if (!figures_.empty()) {
    ErrorStatistics visionAll, rawAll;
    JsonObject byDistortion;
    for (const Figures& row : figures_) {
      visionAll += row.vision;
      rawAll += row.raw;
      byDistortion.Object(row.distortion, JsonObject()
                                              .Integer("Frames", row.vision.count)
                                              .Number("TipErrorRms_mm", row.raw.rms())
                                              .Number("TipVisionErrorRms_mm", row.vision.rms()));
    }
    vision.Number("TipErrorRms_mm", rawAll.rms())
        .Number("TipVisionErrorRms_mm", visionAll.rms())
        .Object("Distortion", byDistortion);
  }
  json->Object("Vision", vision);
}

}  // namespace emtrust::cli
