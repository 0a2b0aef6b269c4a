#include "IO/Sequence/FrameFields.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/HeaderText.h"

namespace emtrust::sequence_internal {
namespace {

constexpr std::string_view kTimestamp = "Timestamp";
constexpr std::string_view kUnfilteredTimestamp = "UnfilteredTimestamp";
constexpr std::string_view kFrameNumber = "FrameNumber";
constexpr std::string_view kTransformSuffix = "Transform";
constexpr std::string_view kStatusSuffix = "TransformStatus";

// The transform a field name belongs to: "ProbeToTrackerTransform" and
// "ProbeToTrackerTransformStatus" both give "ProbeToTracker"; empty for other fields.
std::string_view TransformOf(std::string_view fieldName, bool* isStatus) {
  *isStatus = EndsWith(fieldName, kStatusSuffix) && fieldName.size() > kStatusSuffix.size();
  if (*isStatus) return fieldName.substr(0, fieldName.size() - kStatusSuffix.size());
  if (EndsWith(fieldName, kTransformSuffix) && fieldName.size() > kTransformSuffix.size()) {
    return fieldName.substr(0, fieldName.size() - kTransformSuffix.size());
  }
  return {};
}

std::string FrameLabel(std::size_t index) { return "frame " + std::to_string(index); }

// Collects the fields of all frames, checking each as it comes, then the frames as a whole.
class FrameBuilder {
 public:
  FrameBuilder(const SequenceHeader& header, std::string_view source);
  void Add(const FrameFieldText& field);
  std::vector<SequenceFrame> Finish();

 private:
  enum Seen : std::uint8_t {
    kSeenTimestamp = 1,
    kSeenUnfiltered = 2,
    kSeenNumber = 4,
    kSeenImage = 8
  };
  struct TransformProgress {
    bool hasMatrix = false;
    bool hasStatus = false;
    std::size_t matrixLine = 0;
    std::string_view matrixKey;
  };
  struct FrameProgress {
    std::uint8_t seen = 0;
    bool anyField = false;
    std::vector<TransformProgress> transforms;  // parallel to SequenceFrame::transforms
  };

  void ReserveTransforms();
  void MarkOnce(const FrameFieldText& field, Seen bit);
  double ParseTimestamp(const FrameFieldText& field) const;
  void AddImageStatus(const FrameFieldText& field);
  void AddTransformPart(const FrameFieldText& field, std::string_view name, bool isStatus);
  void AddCustom(const FrameFieldText& field);
  void FinishFrame(std::size_t index);
  [[noreturn]] void Fail(const FrameFieldText& field, std::string_view expected,
                         std::string_view got) const {
    ThrowAtLine(source_, field.line, field.key, expected, got);
  }

  const SequenceHeader& header_;
  std::string_view source_;
  std::string_view imageStatusName_;
  std::vector<SequenceFrame> frames_;
  std::vector<FrameProgress> progress_;
};

FrameBuilder::FrameBuilder(const SequenceHeader& header, std::string_view source)
    : header_(header), source_(source), imageStatusName_(ImageStatusFieldName(header.format)) {
  // Every frame needs at least its Timestamp line: a larger count cannot be right, and
  // checking first keeps a forged count from allocating without bound.
  if (header.frameCount > header.frameFields.size()) {
    throw InputError(source, header.sizesField,
                     "at most " + std::to_string(header.frameFields.size()) +
                         " frames (the number of frame fields; each frame needs a Timestamp)",
                     std::to_string(header.frameCount) + " frames");
  }
  frames_.resize(header.frameCount);
  progress_.resize(header.frameCount);
  ReserveTransforms();
}

// Each frame's transforms in lists of their size: grown one by one, 10 transforms a frame took
// room for 16 (13 MB more for 10 minutes of tracking, held as long as the recording).
void FrameBuilder::ReserveTransforms() {
  std::vector<std::uint32_t> matrices(frames_.size(), 0);
  for (const FrameFieldText& field : header_.frameFields) {
    bool isStatus = false;
    if (field.frame < matrices.size() && !TransformOf(field.name, &isStatus).empty() && !isStatus) {
      ++matrices[field.frame];
    }
  }
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    frames_[k].transforms.reserve(matrices[k]);
    progress_[k].transforms.reserve(matrices[k]);
  }
}

void FrameBuilder::Add(const FrameFieldText& field) {
  if (field.frame >= frames_.size()) {
    Fail(field,
         "a frame index below " + std::to_string(frames_.size()) + " (the frame count in " +
             header_.sizesField + ")",
         std::to_string(field.frame));
  }
  SequenceFrame& frame = frames_[field.frame];
  progress_[field.frame].anyField = true;
  bool isStatus = false;
  const std::string_view transform = TransformOf(field.name, &isStatus);
  if (field.name == kTimestamp) {
    MarkOnce(field, kSeenTimestamp);
    frame.timestamp_s = ParseTimestamp(field);
  } else if (field.name == kUnfilteredTimestamp) {
    MarkOnce(field, kSeenUnfiltered);
    frame.unfilteredTimestamp_s = ParseTimestamp(field);
  } else if (field.name == kFrameNumber) {
    MarkOnce(field, kSeenNumber);
    std::int64_t number = 0;
    if (!ParseInteger(field.value, &number) || number < 0) {
      Fail(field, "a non-negative integer", Quoted(field.value));
    }
    frame.frameNumber = number;
  } else if (field.name == imageStatusName_) {
    AddImageStatus(field);
  } else if (!transform.empty()) {
    AddTransformPart(field, transform, isStatus);
  } else {
    AddCustom(field);
  }
}

void FrameBuilder::MarkOnce(const FrameFieldText& field, Seen bit) {
  std::uint8_t& seen = progress_[field.frame].seen;
  if ((seen & bit) != 0) Fail(field, "one such field per frame", "a second one");
  seen |= bit;
}

double FrameBuilder::ParseTimestamp(const FrameFieldText& field) const {
  double value = 0.0;
  if (!ParseDouble(field.value, &value) || !std::isfinite(value)) {
    Fail(field, "a finite time in seconds", Quoted(field.value));
  }
  return value;
}

void FrameBuilder::AddImageStatus(const FrameFieldText& field) {
  MarkOnce(field, kSeenImage);
  ImageStatus& status = frames_[field.frame].imageStatus;
  if (EqualsIgnoringCase(field.value, "OK")) {
    status = ImageStatus::kOk;
  } else if (EqualsIgnoringCase(field.value, "INVALID")) {
    status = ImageStatus::kInvalid;
  } else {
    Fail(field, "OK or INVALID", Quoted(field.value));
  }
}

void FrameBuilder::AddTransformPart(const FrameFieldText& field, std::string_view name,
                                    bool isStatus) {
  SequenceFrame& frame = frames_[field.frame];
  FrameProgress& progress = progress_[field.frame];
  SequenceTransform* transform = FindTransform(frame, name);
  if (transform == nullptr) {
    frame.transforms.push_back(
        {std::string(name), Eigen::Matrix4d::Identity(), TransformStatus::kOk});
    progress.transforms.emplace_back();
    transform = &frame.transforms.back();
  }
  TransformProgress& parts = progress.transforms[transform - frame.transforms.data()];
  bool& has = isStatus ? parts.hasStatus : parts.hasMatrix;
  if (has) Fail(field, "one such field per frame", "a second one");
  has = true;
  if (isStatus) {
    if (!ParseTransformStatus(field.value, &transform->status)) {
      Fail(field, "a transform status (OK, MISSING, OUT_OF_VIEW, INVALID, ...)",
           Quoted(field.value));
    }
    return;
  }
  // Row-major, as PLUS writes it; Eigen's own storage is column-major.
  double numbers[16];
  std::string problem;
  if (!ParseNumbers(field.value, 16, numbers, &problem)) {
    Fail(field, "16 numbers (a row-major 4x4 matrix)", problem);
  }
  for (int i = 0; i < 16; ++i) transform->matrix(i / 4, i % 4) = numbers[i];
  parts.matrixLine = field.line;
  parts.matrixKey = field.key;
}

void FrameBuilder::AddCustom(const FrameFieldText& field) {
  std::vector<SequenceField>& fields = frames_[field.frame].fields;
  if (FindField(fields, field.name) != nullptr) {
    Fail(field, "one such field per frame", "a second one");
  }
  fields.push_back({std::string(field.name), std::string(field.value)});
}

void FrameBuilder::FinishFrame(std::size_t index) {
  const FrameProgress& progress = progress_[index];
  if (!progress.anyField) {
    throw InputError(source_, FrameLabel(index),
                     "fields for every frame 0.." + std::to_string(frames_.size() - 1) + " (" +
                         header_.sizesField + " says " + std::to_string(frames_.size()) +
                         " frames)",
                     "none for this frame");
  }
  if ((progress.seen & kSeenTimestamp) == 0) {
    throw InputError(source_, FrameLabel(index), "a Timestamp field", "none");
  }
  const SequenceFrame& frame = frames_[index];
  for (std::size_t t = 0; t < frame.transforms.size(); ++t) {
    const SequenceTransform& transform = frame.transforms[t];
    const TransformProgress& parts = progress.transforms[t];
    if (!parts.hasMatrix) {
      throw InputError(source_, FrameLabel(index) + ": " + transform.name + "TransformStatus",
                       "a " + transform.name + "Transform matrix beside the status", "none");
    }
    if (IsValid(transform.status) && !transform.matrix.allFinite()) {
      ThrowAtLine(source_, parts.matrixLine, parts.matrixKey,
                  std::string("finite numbers, as the status is ") +
                      std::string(ToString(transform.status)) +
                      " (NaN or inf are kept only for poses whose status is not valid)",
                  "NaN or inf");
    }
  }
}

std::vector<SequenceFrame> FrameBuilder::Finish() {
  for (std::size_t index = 0; index < frames_.size(); ++index) FinishFrame(index);
  return std::move(frames_);
}

bool IsReservedFrameFieldName(std::string_view name, SequenceFormat format) {
  bool isStatus = false;
  return name == kTimestamp || name == kUnfilteredTimestamp || name == kFrameNumber ||
         name == ImageStatusFieldName(format) || !TransformOf(name, &isStatus).empty();
}

[[noreturn]] void ThrowUnwritable(std::size_t index, std::string_view field,
                                  std::string_view problem) {
  throw std::invalid_argument("frame " + std::to_string(index) + ": " + std::string(field) + ": " +
                              std::string(problem));
}

void CheckWritableTransforms(const SequenceFrame& frame, std::size_t index, SequenceFormat format) {
  for (std::size_t t = 0; t < frame.transforms.size(); ++t) {
    const SequenceTransform& transform = frame.transforms[t];
    const std::string field = transform.name + std::string(kStatusSuffix);
    if (transform.name.empty() || !IsValidFieldName(field, format)) {
      ThrowUnwritable(index, Quoted(transform.name), "not a valid transform name");
    }
    for (std::size_t other = 0; other < t; ++other) {
      if (frame.transforms[other].name == transform.name) {
        ThrowUnwritable(index, transform.name, "two transforms of that name");
      }
    }
    if (IsValid(transform.status) && !transform.matrix.allFinite()) {
      ThrowUnwritable(index, transform.name, "non-finite matrix with a valid status");
    }
  }
}

void CheckWritableFields(const SequenceFrame& frame, std::size_t index, SequenceFormat format) {
  for (std::size_t f = 0; f < frame.fields.size(); ++f) {
    const SequenceField& field = frame.fields[f];
    if (!IsValidFieldName(field.name, format) || IsReservedFrameFieldName(field.name, format)) {
      ThrowUnwritable(index, Quoted(field.name), "not a valid name for a custom frame field");
    }
    if (!IsValidFieldValue(field.value)) {
      ThrowUnwritable(index, field.name, "value with a line break or surrounding blanks");
    }
    for (std::size_t other = 0; other < f; ++other) {
      if (frame.fields[other].name == field.name) {
        ThrowUnwritable(index, field.name, "two fields of that name");
      }
    }
  }
}

std::string MatrixText(const Eigen::Matrix4d& matrix) {
  double rowMajor[16];
  for (int i = 0; i < 16; ++i) rowMajor[i] = matrix(i / 4, i % 4);
  std::string text;
  AppendNumbers(&text, rowMajor, 16);
  return text;
}

std::string NumberText(double value) {
  std::string text;
  AppendDouble(&text, value);
  return text;
}

}  // namespace

std::vector<SequenceFrame> BuildFrames(const SequenceHeader& header, std::string_view source) {
  FrameBuilder builder(header, source);
  for (const FrameFieldText& field : header.frameFields) builder.Add(field);
  return builder.Finish();
}

void CheckWritableFrame(const SequenceFrame& frame, std::size_t index, SequenceFormat format) {
  if (!std::isfinite(frame.timestamp_s) ||
      (frame.unfilteredTimestamp_s && !std::isfinite(*frame.unfilteredTimestamp_s))) {
    ThrowUnwritable(index, kTimestamp, "not finite");
  }
  if (frame.frameNumber && *frame.frameNumber < 0) {
    ThrowUnwritable(index, kFrameNumber, "negative");
  }
  CheckWritableTransforms(frame, index, format);
  CheckWritableFields(frame, index, format);
}

void AppendFrameFields(std::string* out, const SequenceFrame& frame, std::size_t index,
                       SequenceFormat format) {
  std::vector<SequenceField> fields;
  fields.reserve(4 + 2 * frame.transforms.size() + frame.fields.size());
  if (frame.frameNumber)
    fields.push_back({std::string(kFrameNumber), std::to_string(*frame.frameNumber)});
  for (const SequenceTransform& transform : frame.transforms) {
    fields.push_back(
        {transform.name + std::string(kTransformSuffix), MatrixText(transform.matrix)});
    fields.push_back(
        {transform.name + std::string(kStatusSuffix), std::string(ToString(transform.status))});
  }
  fields.push_back({std::string(kTimestamp), NumberText(frame.timestamp_s)});
  if (frame.unfilteredTimestamp_s) {
    fields.push_back({std::string(kUnfilteredTimestamp), NumberText(*frame.unfilteredTimestamp_s)});
  }
  fields.insert(fields.end(), frame.fields.begin(), frame.fields.end());
  std::sort(fields.begin(), fields.end(),
            [](const SequenceField& a, const SequenceField& b) { return a.name < b.name; });
  if (frame.imageStatus != ImageStatus::kNotRecorded) {
    fields.push_back({std::string(ImageStatusFieldName(format)),
                      frame.imageStatus == ImageStatus::kOk ? "OK" : "INVALID"});
  }
  std::string prefix = std::to_string(index);
  if (prefix.size() < 4) prefix.insert(0, 4 - prefix.size(), '0');
  prefix.insert(0, "Seq_Frame").push_back('_');
  const std::string_view separator = format == SequenceFormat::kNrrd ? ":=" : " = ";
  for (const SequenceField& field : fields) {
    out->append(prefix).append(field.name).append(separator).append(field.value).push_back('\n');
  }
}

}  // namespace emtrust::sequence_internal
