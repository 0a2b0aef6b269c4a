#include "Pipeline/MessageRecorder.h"

#include <algorithm>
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

// A reader trims values, so blanks around one would not read back.
std::string Trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool IsStatusKey(const std::string& key) {
  return key == "TransformStatus" || key == "TransformValid";
}

// PLUS's metadata on a pose (PlusServer and Slicer send "TransformStatus"; PLUS "TransformValid"
// too): the status to record it with.
TransformStatus StatusOf(const TransformMessage& transform) {
  if (const std::string* text = FindMetadata(transform.metadata, "TransformStatus")) {
    TransformStatus status = TransformStatus::kUnknown;
    ParseTransformStatus(*text, &status);
    return status;
  }
  const std::string* valid = FindMetadata(transform.metadata, "TransformValid");
  if (valid && (*valid == "0" || *valid == "false" || *valid == "FALSE")) {
    return TransformStatus::kInvalid;
  }
  return TransformStatus::kOk;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool Named(const std::vector<SequenceField>& fields, const std::string& name) {
  return std::any_of(fields.begin(), fields.end(),
                     [&](const SequenceField& f) { return f.name == name; });
}

// Adds the metadata to `out` as fields, but for names PLUS gives its transforms' fields and names
// already in `taken` or `out`: those are counted in `skipped`.
void AddMetadataFields(const std::string& deviceName, const Metadata& metadata, bool transform,
                       const std::vector<SequenceField>& taken, std::vector<SequenceField>* out,
                       std::uint64_t* skipped) {
  for (const auto& [key, value] : metadata) {
    if (transform && IsStatusKey(key)) continue;
    std::string name = FieldName(deviceName, "") + FieldName(key, "");
    if (EndsWith(name, "Transform") || EndsWith(name, "TransformStatus") || Named(taken, name) ||
        Named(*out, name)) {
      ++*skipped;
      continue;
    }
    out->push_back({std::move(name), Trimmed(OneLine(value))});
  }
}

// Appends `frame` with `metadata` among its fields, or, should those not be writable, without.
// Throws std::invalid_argument when the frame itself cannot be written.
void AppendWithMetadata(SequenceAppender* appender, SequenceFrame frame,
                        const std::vector<SequenceField>& metadata, const std::uint8_t* pixels,
                        std::uint64_t* skippedFields) {
  if (!metadata.empty()) {
    SequenceFrame tagged = frame;
    tagged.fields.insert(tagged.fields.end(), metadata.begin(), metadata.end());
    try {
      appender->Append(tagged, pixels);
      return;
    } catch (const std::invalid_argument&) {
      *skippedFields += metadata.size();
    }
  }
  appender->Append(frame, pixels);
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
  const std::size_t ownFields = frame.fields.size();
  if (const auto* transform = std::get_if<TransformMessage>(&message)) {
    frame.transforms.push_back(
        {transform->deviceName, transform->transform.matrix(), StatusOf(*transform)});
  } else if (const auto* text = std::get_if<StringMessage>(&message)) {
    frame.fields.push_back({FieldName(text->deviceName, "Text"), OneLine(text->text)});
  } else if (const auto* status = std::get_if<StatusMessage>(&message)) {
    frame.fields.push_back(
        {FieldName(status->deviceName, "Status"),
         OneLine(std::to_string(status->code) + " " + std::to_string(status->subCode) + " " +
                 status->errorName + ": " + status->statusText)});
  } else if (const auto* command = std::get_if<CommandMessage>(&message)) {
    frame.fields.push_back(
        {FieldName(command->deviceName, command->reply ? "Reply" : "Command"),
         Trimmed(OneLine(command->commandName + " " + std::to_string(command->commandId) + ": " +
                         command->text))});
  }
  // The message's own field wins over metadata of the same name recorded before it.
  for (std::size_t k = ownFields; k < frame.fields.size(); ++k) {
    const auto clash =
        std::find_if(pendingMetadata_.begin(), pendingMetadata_.end(),
                     [&](const SequenceField& f) { return f.name == frame.fields[k].name; });
    if (clash == pendingMetadata_.end()) continue;
    pendingMetadata_.erase(clash);
    ++skippedFields_;
  }
  AddMetadataFields(DeviceName(message), MetadataOf(message),
                    std::holds_alternative<TransformMessage>(message), frame.fields,
                    &pendingMetadata_, &skippedFields_);
}

void MessageRecorder::AppendPending() {
  if (!pending_) return;
  try {
    AppendWithMetadata(&tracking_, std::move(*pending_), pendingMetadata_, nullptr,
                       &skippedFields_);
    ++recorded_;
  } catch (const std::invalid_argument&) {
    ++skipped_;  // e.g. a name twice in one frame: nothing the reader could read back
  }
  pending_.reset();
  pendingMetadata_.clear();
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
    std::vector<SequenceField> metadata;
    AddMetadataFields(image.deviceName, image.metadata, false, frame.fields, &metadata,
                      &skippedFields_);
    AppendWithMetadata(stream.file.get(), std::move(frame), metadata, image.pixels.data(),
                       &skippedFields_);
    ++recorded_;
  } catch (const std::invalid_argument&) {
    ++skipped_;
  }
}

std::vector<RecordedFile> MessageRecorder::Files() const {
  std::vector<RecordedFile> files{{path_, tracking_.frameCount()}};
  files.insert(files.end(), closedImageFiles_.begin(), closedImageFiles_.end());
  for (const auto& [device, stream] : images_) {
    if (stream.file) files.push_back({ImagePath(device, stream.part), stream.file->frameCount()});
  }
  return files;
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
    closedImageFiles_.push_back({ImagePath(deviceName, stream->part), stream->file->frameCount()});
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

void MessageRecorder::FlushIfDue() {
  AppendPending();
  tracking_.FlushIfDue();
  for (auto& entry : images_) {
    if (entry.second.file) entry.second.file->FlushIfDue();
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
