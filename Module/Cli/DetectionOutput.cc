#include "DetectionOutput.h"

#include <algorithm>

#include "Core/Geometry/MatrixText.h"
#include "CsvWriter.h"
#include "IO/Sequence/SequenceWriter.h"

namespace emtrust::cli {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> CsvHeader() {
  std::vector<std::string> header{
      "Timestamp", "Distrust", "DistrustTranslation_mm", "DistrustRotation_deg", "State", "Reason"};
  for (const char* matrix : {"TipToTracker", "TipRedundToTracker", "TipVisionToTracker"}) {
    for (std::string& column : CsvWriter::MatrixColumns(matrix)) header.push_back(column);
  }
  header.push_back("VisionReason");
  for (const char* column : {"TipDistrust_mm", "TipModelResidual_mm", "TipModelResidual_deg"}) {
    header.push_back(column);
  }
  for (const char* matrix : {"TipModelToTracker", "TipFusedToTracker"}) {
    for (std::string& column : CsvWriter::MatrixColumns(matrix)) header.push_back(column);
  }
  header.push_back("TipFusedSigma_mm");
  return header;
}

class CsvOutput : public DetectionOutput {
 public:
  explicit CsvOutput(const std::string& path) : csv_(path, CsvHeader()) {}

  void Add(const FrameDetection& detection, const VisionCell* vision) override {
    const SampleResult& sample = detection.sample;
    csv_.Number(sample.time_s);
    if (sample.state == TrustState::kUnknown) {
      csv_.Empty(3);
    } else {
      csv_.Number(sample.distrust.value)
          .Number(sample.distrust.translation_mm)
          .Number(sample.distrust.rotation_deg);
    }
    csv_.Text(ToString(sample.state)).Text(sample.reason);
    if (sample.hasTip) {
      csv_.Matrix(sample.tipToTracker.matrix()).Matrix(sample.tipRedundToTracker.matrix());
    } else {
      csv_.Empty(32);
    }
    if (vision != nullptr && vision->corrected) {
      csv_.Matrix(vision->tipVisionToTracker.matrix());
    } else {
      csv_.Empty(16);
    }
    if (vision != nullptr) {
      csv_.Text(vision->reason);
    } else {
      csv_.Empty();
    }
    if (!sample.hasModel) {
      csv_.Empty(36);
    } else {
      // The fused tip and its σ only where some estimate fits the model.
      csv_.Number(sample.tipDistrust_mm)
          .Number(sample.modelResidual_mm)
          .Number(sample.modelResidual_deg)
          .Matrix(sample.tipModelToTracker.matrix());
      if (sample.hasFused) {
        csv_.Matrix(sample.tipFusedToTracker.matrix()).Number(sample.tipFusedSigma_mm);
      } else {
        csv_.Empty(17);
      }
    }
    csv_.EndRow();
  }

  void Close() override { csv_.Close(); }

 private:
  CsvWriter csv_;
};

// Replaces the field or transform when the recording has it already (a file that was annotated
// before), so that running detect twice does not duplicate names.
void RemoveField(SequenceFrame& frame, const char* name) {
  frame.fields.erase(std::remove_if(frame.fields.begin(), frame.fields.end(),
                                    [&](const SequenceField& f) { return f.name == name; }),
                     frame.fields.end());
}

void SetField(SequenceFrame& frame, const char* name, std::string value) {
  for (SequenceField& field : frame.fields) {
    if (field.name == name) {
      field.value = std::move(value);
      return;
    }
  }
  frame.fields.push_back({name, std::move(value)});
}

void SetTransform(SequenceFrame& frame, const char* name, const Rigid3& pose, bool valid) {
  const TransformStatus status = valid ? TransformStatus::kOk : TransformStatus::kInvalid;
  if (SequenceTransform* existing = FindTransform(frame, name)) {
    *existing = SequenceTransform{name, pose.matrix(), status};
  } else {
    frame.transforms.push_back(SequenceTransform{name, pose.matrix(), status});
  }
}

class SequenceOutput : public DetectionOutput {
 public:
  SequenceOutput(std::string path, const Sequence& recording, bool withModel)
      : path_(std::move(path)), annotated_(recording), withModel_(withModel) {}

  void Add(const FrameDetection& detection, const VisionCell* vision) override {
    const SampleResult& sample = detection.sample;
    SequenceFrame& frame = annotated_.frame(detection.frameIndex);
    const bool known = sample.state != TrustState::kUnknown;
    auto number = [&](const char* name, double value) {
      SetField(frame, name, known ? FormatNumber(value) : std::string("nan"));
    };
    number("Distrust", sample.distrust.value);
    number("DistrustTranslation_mm", sample.distrust.translation_mm);
    number("DistrustRotation_deg", sample.distrust.rotation_deg);
    SetField(frame, "State", ToString(sample.state));
    // An empty field value is not valid MetaIO, so a frame without a reason has no Reason field.
    if (sample.reason[0] != '\0') {
      SetField(frame, "Reason", sample.reason);
    } else {
      RemoveField(frame, "Reason");
    }
    SetTransform(frame, "ShaftToTracker", sample.shaftToTracker, known);
    SetTransform(frame, "TipToTracker", sample.tipToTracker, known && sample.hasTip);
    SetTransform(frame, "TipRedundToTracker", sample.tipRedundToTracker, known && sample.hasTip);
    // Every frame has the transform, as every frame has the others: INVALID where no video
    // frame corrected the sample.
    const bool corrected = vision != nullptr && vision->corrected;
    SetTransform(frame, "TipVisionToTracker",
                 corrected ? vision->tipVisionToTracker : Rigid3::Identity(), corrected);
    if (vision != nullptr) {
      SetField(frame, "VisionReason", vision->reason);
    } else {
      RemoveField(frame, "VisionReason");
    }
    if (!withModel_) return;
    SetField(frame, "TipDistrust_mm",
             sample.hasModel ? FormatNumber(sample.tipDistrust_mm) : std::string("nan"));
    SetField(frame, "TipFusedSigma_mm",
             sample.hasFused ? FormatNumber(sample.tipFusedSigma_mm) : std::string("nan"));
    SetTransform(frame, "TipModelToTracker", sample.tipModelToTracker, sample.hasModel);
    SetTransform(frame, "TipFusedToTracker", sample.tipFusedToTracker, sample.hasFused);
  }

  void Close() override { WriteSequence(path_, annotated_); }

 private:
  std::string path_;
  Sequence annotated_;
  bool withModel_;
};

}  // namespace

std::unique_ptr<DetectionOutput> OpenDetectionOutput(const std::string& path,
                                                     const Sequence& recording, bool withModel) {
  if (EndsWith(path, ".csv")) return std::make_unique<CsvOutput>(path);
  return std::make_unique<SequenceOutput>(path, recording, withModel);
}

}  // namespace emtrust::cli
