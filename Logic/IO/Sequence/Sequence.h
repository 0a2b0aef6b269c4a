#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "Core/Tracking/TransformStatus.h"
#include "IO/Sequence/ImageGeometry.h"

namespace emtrust {

// One tracked transform of a frame: `Seq_FrameNNNN_<name>Transform` (16 numbers, row-major)
// and `Seq_FrameNNNN_<name>TransformStatus`.
struct SequenceTransform {
  std::string name;  // as PLUS writes it without the "Transform" suffix, e.g. "ProbeToTracker"
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  TransformStatus status = TransformStatus::kOk;
};

// A named text field, of the header or of one frame, kept as written.
struct SequenceField {
  std::string name;
  std::string value;
};

// PLUS's per-frame image validity: `Seq_FrameNNNN_ImageStatus` (NRRD: `..._Status`).
enum class ImageStatus { kNotRecorded, kOk, kInvalid };

struct SequenceFrame {
  double timestamp_s = 0.0;
  std::optional<double> unfilteredTimestamp_s;
  std::optional<std::int64_t> frameNumber;  // the device's frame counter
  std::vector<SequenceTransform> transforms;
  ImageStatus imageStatus = ImageStatus::kNotRecorded;
  std::vector<SequenceField> fields;  // any other per-frame fields, in file order
};

// The transform called `name` ("ProbeToTracker"), or nullptr.
const SequenceTransform* FindTransform(const SequenceFrame& frame, std::string_view name);
SequenceTransform* FindTransform(SequenceFrame& frame, std::string_view name);

// The value of the field called `name`, or nullptr.
const std::string* FindField(const std::vector<SequenceField>& fields, std::string_view name);

// A PLUS recording: ordered frames with their transforms and fields, and the frames' pixels in
// one contiguous buffer (frame k starts at k * geometry().FrameBytes()).
class Sequence {
 public:
  explicit Sequence(const ImageGeometry& geometry = {});
  // Takes ready parts (the reader's path); throws std::invalid_argument unless `pixels` holds
  // frames.size() * geometry.FrameBytes() bytes.
  Sequence(const ImageGeometry& geometry, std::vector<SequenceField> headerFields,
           std::vector<SequenceFrame> frames, std::vector<std::uint8_t> pixels);

  const ImageGeometry& geometry() const { return geometry_; }

  // Header fields other than those that follow from geometry() (DimSize, ElementType, ...):
  // e.g. UltrasoundImageOrientation, UltrasoundImageType, AnatomicalOrientation, in file order
  // and with their MetaIO names.
  const std::vector<SequenceField>& headerFields() const { return headerFields_; }
  std::vector<SequenceField>& headerFields() { return headerFields_; }

  std::size_t frameCount() const { return frames_.size(); }
  const std::vector<SequenceFrame>& frames() const { return frames_; }
  const SequenceFrame& frame(std::size_t index) const { return frames_.at(index); }
  SequenceFrame& frame(std::size_t index) { return frames_.at(index); }

  void Reserve(std::size_t frameCount);
  // Appends a frame whose pixels are copied from `pixels` (geometry().FrameBytes() bytes), or
  // are zero when `pixels` is nullptr.
  SequenceFrame& AddFrame(SequenceFrame frame, const std::uint8_t* pixels = nullptr);

  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  const std::uint8_t* FramePixels(std::size_t index) const;
  std::uint8_t* FramePixels(std::size_t index);

  // Names of all transforms of all frames, in order of first appearance.
  std::vector<std::string> TransformNames() const;

 private:
  ImageGeometry geometry_;
  std::vector<SequenceField> headerFields_;
  std::vector<SequenceFrame> frames_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace emtrust
