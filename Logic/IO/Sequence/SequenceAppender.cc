#include "IO/Sequence/SequenceAppender.h"

#include <algorithm>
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

// "rec.igs.mha" -> "rec.igs.raw" (with ".raw"), "rec.igs.fields"
std::string SidePathFor(const std::string& path, std::string_view extension) {
  return path.substr(0, path.size() - std::string_view(".mha").size()) + std::string(extension);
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
  interval_s_ = options_.headerInterval_s;
  linesPath_ = SidePathFor(path_, ".fields");
  lines_ = std::fopen(linesPath_.c_str(), "w+b");
  if (lines_ == nullptr) ThrowIoError("cannot create", linesPath_);
  try {
    if (geometry_.HasPixels()) {
      dataPath_ = SidePathFor(path_, ".raw");
      dataName_ = std::filesystem::path(dataPath_).filename().string();
      data_ = std::fopen(dataPath_.c_str(), "w+b");
      if (data_ == nullptr) ThrowIoError("cannot create", dataPath_);
      blank_.resize(geometry_.FrameBytes(), 0);
    }
    Flush();
  } catch (...) {
    if (data_ != nullptr) std::fclose(data_);
    std::fclose(lines_);
    std::remove(linesPath_.c_str());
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
  if (lines_ != nullptr) std::fclose(lines_);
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
  frameLines_.clear();
  AppendFrameFields(&frameLines_, frame, frameCount_, SequenceFormat::kMetaImage);
  if (std::fwrite(frameLines_.data(), 1, frameLines_.size(), lines_) != frameLines_.size()) {
    ThrowIoError("cannot write", linesPath_);
  }
  linesBytes_ += frameLines_.size();
  ++frameCount_;
  FlushIfDue();
}

void SequenceAppender::FlushIfDue() {
  if (closed_ || frameCount_ == flushedFrames_) return;
  const std::chrono::duration<double> sinceFlush = std::chrono::steady_clock::now() - lastFlush_;
  if (sinceFlush.count() >= interval_s_) Flush();
}

void SequenceAppender::Flush() {
  if (closed_) return;
  const auto start = std::chrono::steady_clock::now();
  // The pixels first: the header must never name frames whose data is not in the file yet.
  if (data_ != nullptr && std::fflush(data_) != 0) ThrowIoError("cannot write", dataPath_);
  if (std::fflush(lines_) != 0) ThrowIoError("cannot write", linesPath_);
  AtomicFile header(path_);
  WriteHeader(header, data_ == nullptr);
  header.Commit();
  lastFlush_ = std::chrono::steady_clock::now();
  flushedFrames_ = frameCount_;
  const std::chrono::duration<double> took = lastFlush_ - start;
  // 0 asks for every frame, whatever it costs.
  interval_s_ = options_.headerInterval_s <= 0.0
                    ? 0.0
                    : std::max(options_.headerInterval_s, options_.rewriteShare * took.count());
}

void SequenceAppender::Close() {
  if (closed_) return;
  Flush();
  closed_ = true;
  const bool merge = data_ != nullptr && options_.mergeOnClose;
  if (merge) {
    AtomicFile merged(path_);
    WriteHeader(merged, true);
    merged.CopyPrefix(data_, std::uint64_t{frameCount_} * geometry_.FrameBytes());
    merged.Commit();
  }
  std::fclose(lines_);
  lines_ = nullptr;
  std::remove(linesPath_.c_str());  // every header now holds them
  if (data_ == nullptr) return;
  std::fclose(data_);
  data_ = nullptr;
  if (merge) std::remove(dataPath_.c_str());
}

void SequenceAppender::WriteHeader(AtomicFile& out, bool local) {
  const MetaDataLayout layout{false, 0, local ? "LOCAL" : dataName_};
  out.Write(FormatMetaHeaderStart(geometry_, headerFields_, frameCount_, layout));
  out.CopyPrefix(lines_, linesBytes_);
  out.Write(FormatMetaHeaderEnd(layout));
}

}  // namespace emtrust
