#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "Core/Tracking/DetectionStatistics.h"
#include "IO/Config/CalibrationFile.h"
#include "IO/Sequence/Sequence.h"
#include "JsonWriter.h"
#include "Pipeline/TipSearch.h"

namespace emtrust::cli {

// What the vision-based correction gave for the video frame nearest to one EM sample.
struct VisionCell {
  bool corrected = false;
  Rigid3 tipVisionToTracker = Rigid3::Identity();  // when corrected
  std::string reason;                              // "corrected", or why not
  double gap_s = 0.0;                              // from the EM sample to the frame
};

// The vision-based correction as `emtrust detect` runs it (RecordingVision over the recorded
// laparoscope video), kept per EM sample for the output rows, with its figures for the
// summary: frames, those written to an EM sample, those corrected, and on the corrected ones
// the tip error of the vision estimate and of the raw tip against the video frame's
// TipTrueToTracker (the truth at the instant the image shows), per Distortion.
class DetectVision {
 public:
  // The video to use: `video` when given (refused with an InputError when it does not exist),
  // none with `noVideo`, else REC_Laparoscope.igs.mha beside the recording when present.
  static std::string ChooseVideo(const std::string& recording, const std::string& video,
                                 bool noVideo);

  // Runs the correction on `videoPath` (empty: none), around each EM sample's tip as `searches`
  // says (RecordingTipSearches; empty: the raw tips). A calibration without what it needs is
  // warned about once, and the cells stay empty. A video whose pixels cannot be read part way
  // keeps the cells of the frames before, and videoError() says why.
  DetectVision(const std::string& videoPath, const EMTrustCalibration& calibration,
               const Sequence& recording, std::vector<TipSearch> searches = {});

  // The cell of the recording's frame `frameIndex`, or null when no video frame is its.
  const VisionCell* CellOf(std::size_t frameIndex) const;

  // The video's InputError, naming the frame, when it could not be read to its end; empty
  // otherwise.
  const std::string& videoError() const { return videoError_; }

  void Print() const;
  // Adds "Vision": {...} when a video was processed.
  void AddJson(JsonObject* json) const;

 private:
  struct Entry {
    VisionCell cell;
    std::string distortion;
    double vision_mm = std::numeric_limits<double>::quiet_NaN();  // against truth, corrected
    double raw_mm = std::numeric_limits<double>::quiet_NaN();
  };
  struct Figures {
    std::string distortion;
    ErrorStatistics vision, raw;
  };
  void Tally();

  bool ran_ = false;
  std::string videoError_;
  std::vector<std::optional<Entry>> cells_;  // by the recording's frame index
  long frames_ = 0, written_ = 0, corrected_ = 0, unmatched_ = 0;
  std::vector<Figures> figures_;  // in order of first appearance
};

}  // namespace emtrust::cli
