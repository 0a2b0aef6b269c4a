#include "Pipeline/MessageRecorder.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace emtrust {

namespace {

// MetaIO keys and values are single words and single lines.
std::string FieldName(const std::string& deviceName, const char* suffix) {
  std::string name;
  for (const char c : deviceName) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name + suffix;
}

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

std::string Stem(const std::string& path) {
  const std::string suffix = ".igs.mha";
  if (path.size() > suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return path.substr(0, path.size() - suffix.size());
  }
  return path.substr(0, path.size() - 4);  // ".mha"
}

}  // namespace

MessageRecorder::MessageRecorder(std::string path, const SequenceAppenderOptions& options)
    : path_(std::move(path)), options_(options), tracking_(path_, ImageGeometry{}, {}, options) {}

MessageRecorder::~MessageRecorder() {
  try {
    Close();
  } catch (const std::exception&) {
    // Close() reports I/O errors to a caller who asks; a destructor has none.
  }
}

std::string MessageRecorder::ImagePath(const std::string& deviceName, int part) const {
  const std::string suffix = part > 1 ? "_" + std::to_string(part) : "";
  return Stem(path_) + "_" + FieldName(deviceName, "") + suffix + ".igs.mha";
}

SequenceFrame& MessageRecorder::FrameAt(double timestamp_s) {
  if (pending_ && pending_->timestamp_s != timestamp_s) AppendPending();
  if (!pending_) {
    pending_.emplace();
    pending_->timestamp_s = timestamp_s;
  }
  return *pending_;
}

void MessageRecorder::Record(const Message& message) {
  const double t = std::visit([](const auto& m) { return m.timestamp_s; }, message);
  if (!std::isfinite(t)) {
    ++skipped_;
    return;
  }
  if (const auto* image = std::get_if<ImageMessage>(&message)) {
    RecordImage(*image);
    return;
  }
  SequenceFrame& frame = FrameAt(t);
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    frame.transforms.push_back(
        {transform->deviceName, transform->transform.matrix(), TransformStatus::kOk});
  } else if (const auto* text = std::get_if<StringMessage>(&message)) {
    frame.fields.push_back({FieldName(text->deviceName, "Text"), OneLine(text->text)});
  } else if (const auto* status = std::get_if<StatusMessage>(&message)) {
    frame.fields.push_back(
        {FieldName(status->deviceName, "Status"),
         OneLine(std::to_string(status->code) + " " + std::to_string(status->subCode) + " " +
                 status->errorName + ": " + status->statusText)});
  }
}

void MessageRecorder::AppendPending() {
  if (!pending_) return;
  try {
    tracking_.Append(*pending_);
    ++recorded_;
  } catch (const std::invalid_argument&) {
    ++skipped_;  // e.g. a name twice in one frame: nothing the reader could read back
  }
  pending_.reset();
}

void MessageRecorder::RecordImage(const ImageMessage& image) {
  ImageGeometry geometry;
  geometry.width = static_cast<std::size_t>(image.width);
  geometry.height = static_cast<std::size_t>(image.height);
  geometry.components = static_cast<std::size_t>(ComponentCount(image.format));
  geometry.spacing = image.spacing_mm;
  if (!geometry.HasPixels() || image.pixels.size() != geometry.FrameBytes()) {
    ++skipped_;  // not an image any file could hold
    return;
  }
  ImageStream& stream = images_[image.deviceName];
  if (!stream.file || !SameImageGeometry(stream.geometry, geometry)) {
    StartImageFile(image.deviceName, geometry, &stream);
  }
  SequenceFrame frame;
  frame.timestamp_s = image.timestamp_s;
  frame.imageStatus = ImageStatus::kOk;
  frame.transforms.push_back(
      {"ImageToReference", image.imageToReference.matrix(), TransformStatus::kOk});
  try {
    stream.file->Append(frame, image.pixels.data());
    ++recorded_;
  } catch (const std::invalid_argument&) {
    ++skipped_;
  }
}

// The first file of a device, or the next one after a change of geometry: the file before is
// finished (Close), so that it opens on its own with its frames.
void MessageRecorder::StartImageFile(const std::string& deviceName, const ImageGeometry& geometry,
                                     ImageStream* stream) {
  const std::string path = ImagePath(deviceName, stream->part + 1);
  if (stream->file) {
    notes_.push_back(deviceName + ": geometry changed (" +
                     DescribeGeometryChange(stream->geometry, geometry) + ") after " +
                     std::to_string(stream->file->frameCount()) + " frames; recording it to " +
                     path);
    stream->file->Close();
    stream->file.reset();  // a file that cannot be created is tried again with the next frame
  }
  stream->file =
      std::make_unique<SequenceAppender>(path, geometry, std::vector<SequenceField>{}, options_);
  stream->geometry = geometry;
  ++stream->part;
}

void MessageRecorder::Flush() {
  AppendPending();
  tracking_.Flush();
  for (auto& entry : images_) {
    if (entry.second.file) entry.second.file->Flush();
  }
}

void MessageRecorder::Close() {
  AppendPending();
  tracking_.Close();
  for (auto& entry : images_) {
    if (entry.second.file) entry.second.file->Close();
  }
}

}  // namespace emtrust
