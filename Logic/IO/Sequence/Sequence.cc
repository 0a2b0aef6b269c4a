#include "IO/Sequence/Sequence.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace emtrust {

const SequenceTransform* FindTransform(const SequenceFrame& frame, std::string_view name) {
  for (const SequenceTransform& transform : frame.transforms) {
    if (transform.name == name) return &transform;
  }
  return nullptr;
}

SequenceTransform* FindTransform(SequenceFrame& frame, std::string_view name) {
  return const_cast<SequenceTransform*>(FindTransform(std::as_const(frame), name));
}

const std::string* FindField(const std::vector<SequenceField>& fields, std::string_view name) {
  for (const SequenceField& field : fields) {
    if (field.name == name) return &field.value;
  }
  return nullptr;
}

Sequence::Sequence(const ImageGeometry& geometry) : geometry_(geometry) {}

Sequence::Sequence(const ImageGeometry& geometry, std::vector<SequenceField> headerFields,
                   std::vector<SequenceFrame> frames, std::vector<std::uint8_t> pixels)
    : geometry_(geometry),
      headerFields_(std::move(headerFields)),
      frames_(std::move(frames)),
      pixels_(std::move(pixels)) {
  if (pixels_.size() != frames_.size() * geometry_.FrameBytes()) {
    throw std::invalid_argument("Sequence: pixel buffer of " + std::to_string(pixels_.size()) +
                                " bytes does not hold " + std::to_string(frames_.size()) +
                                " frames of " + std::to_string(geometry_.FrameBytes()) + " bytes");
  }
}

void Sequence::Reserve(std::size_t frameCount) {
  frames_.reserve(frameCount);
  pixels_.reserve(frameCount * geometry_.FrameBytes());
}

SequenceFrame& Sequence::AddFrame(SequenceFrame frame, const std::uint8_t* pixels) {
  const std::size_t frameBytes = geometry_.FrameBytes();
  if (pixels != nullptr) {
    pixels_.insert(pixels_.end(), pixels, pixels + frameBytes);
  } else {
    pixels_.resize(pixels_.size() + frameBytes, 0);
  }
  frames_.push_back(std::move(frame));
  return frames_.back();
}

const std::uint8_t* Sequence::FramePixels(std::size_t index) const {
  if (index >= frames_.size()) throw std::out_of_range("Sequence::FramePixels: no such frame");
  return pixels_.data() + index * geometry_.FrameBytes();
}

std::uint8_t* Sequence::FramePixels(std::size_t index) {
  return const_cast<std::uint8_t*>(std::as_const(*this).FramePixels(index));
}

std::vector<std::string> Sequence::TransformNames() const {
  std::vector<std::string> names;
  for (const SequenceFrame& frame : frames_) {
    for (const SequenceTransform& transform : frame.transforms) {
      if (std::find(names.begin(), names.end(), transform.name) == names.end()) {
        names.push_back(transform.name);
      }
    }
  }
  return names;
}

}  // namespace emtrust
