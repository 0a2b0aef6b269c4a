#include "IO/Sequence/SequenceAppender.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "IO/Sequence/AtomicFile.h"
#include "IO/Sequence/FrameFields.h"
#include "IO/Sequence/MetaHeader.h"
#include "IO/Sequence/SequenceFormat.h"

namespace emtrust {
namespace {

using namespace sequence_internal;

[[noreturn]] void ThrowIoError(std::string_view what, const std::string& path) {
  throw std::runtime_error(std::string(what) + " " + path + ": " + std::strerror(errno));
}

// "rec.igs.mha" -> "rec.igs.raw"
std::string DataPathFor(const std::string& path) {
  return path.substr(0, path.size() - std::string_view(".mha").size()) + ".raw";
}

}  // namespace

SequenceAppender::SequenceAppender(std::string path, const ImageGeometry& geometry,
                                   std::vector<SequenceField> headerFields,
                                   const SequenceAppenderOptions& options)
    : path_(std::move(path)),
      geometry_(geometry),
      headerFields_(std::move(headerFields)),
      options_(options) {
  if (FormatFromPath(path_) != SequenceFormat::kMetaImage) {
    throw std::invalid_argument(path_ + ": live recording writes .igs.mha only");
  }
  CheckWritableHeaderFields(headerFields_, SequenceFormat::kMetaImage);
  if (geometry_.HasPixels()) {
    dataPath_ = DataPathFor(path_);
    dataName_ = std::filesystem::path(dataPath_).filename().string();
    data_ = std::fopen(dataPath_.c_str(), "w+b");
    if (data_ == nullptr) ThrowIoError("cannot create", dataPath_);
    blank_.resize(geometry_.FrameBytes(), 0);
  }
  try {
    Flush();
  } catch (...) {
    if (data_ != nullptr) std::fclose(data_);
    throw;
  }
}

SequenceAppender::~SequenceAppender() {
  try {
    Close();
  } catch (const std::exception&) {
    // The last complete header stays readable; there is nobody to tell.
  }
  if (data_ != nullptr) std::fclose(data_);
}

void SequenceAppender::Append(const SequenceFrame& frame, const std::uint8_t* pixels) {
  if (closed_) throw std::logic_error(path_ + ": appending to a closed recording");
  CheckWritableFrame(frame, frameCount_, SequenceFormat::kMetaImage);
  if (data_ != nullptr) {
    const std::uint8_t* source = pixels != nullptr ? pixels : blank_.data();
    if (std::fwrite(source, 1, blank_.size(), data_) != blank_.size()) {
      ThrowIoError("cannot write", dataPath_);
    }
  }
  AppendFrameFields(&frameLines_, frame, frameCount_, SequenceFormat::kMetaImage);
  ++frameCount_;
  const std::chrono::duration<double> sinceFlush = std::chrono::steady_clock::now() - lastFlush_;
  if (sinceFlush.count() >= options_.headerInterval_s) Flush();
}

void SequenceAppender::Flush() {
  if (closed_) return;
  // The pixels first: the header must never name frames whose data is not in the file yet.
  if (data_ != nullptr && std::fflush(data_) != 0) ThrowIoError("cannot write", dataPath_);
  AtomicFile header(path_);
  header.Write(Header(data_ == nullptr));
  header.Commit();
  lastFlush_ = std::chrono::steady_clock::now();
}

void SequenceAppender::Close() {
  if (closed_) return;
  Flush();
  closed_ = true;
  if (data_ == nullptr) return;
  if (options_.mergeOnClose) {
    AtomicFile merged(path_);
    merged.Write(Header(true));
    merged.CopyFrom(data_);
    merged.Commit();
  }
  std::fclose(data_);
  data_ = nullptr;
  if (options_.mergeOnClose) std::remove(dataPath_.c_str());
}

std::string SequenceAppender::Header(bool local) const {
  const MetaDataLayout layout{false, 0, local ? "LOCAL" : dataName_};
  std::string text = FormatMetaHeaderStart(geometry_, headerFields_, frameCount_, layout);
  text += frameLines_;
  text += FormatMetaHeaderEnd(layout);
  return text;
}

}  // namespace emtrust
