#include "IO/Sequence/SequenceFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/HeaderText.h"
#include "IO/Sequence/MetaHeader.h"
#include "IO/Sequence/NrrdHeader.h"

namespace emtrust::sequence_internal {
namespace {

constexpr std::size_t kReadChunkBytes = 1 << 20;

}  // namespace

FilePointer OpenForReading(const std::string& path) {
  FilePointer file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, "", "a readable file", std::strerror(errno));
  return file;
}

FilePointer OpenDataFile(const std::string& headerPath, const std::string& dataPath) {
  FilePointer file(std::fopen(dataPath.c_str(), "rb"));
  if (!file) {
    throw InputError(headerPath, "data file", "a readable data file " + dataPath,
                     std::strerror(errno));
  }
  return file;
}

std::string DataFilePath(const std::string& headerPath, const std::string& dataFile) {
  const std::filesystem::path name(dataFile);
  if (name.is_absolute()) return dataFile;
  return (std::filesystem::path(headerPath).parent_path() / name).string();
}

void ThrowUnterminated(std::string_view source) {
  throw InputError(source, "ElementDataFile",
                   "a last header line 'ElementDataFile = LOCAL' (or = <data file>)",
                   "the end of the file (truncated, or not a sequence file)");
}

SequenceHeader ParseHeader(std::string_view text, SequenceFormat format, std::string_view source) {
  return format == SequenceFormat::kNrrd ? ParseNrrdHeader(text, source)
                                         : ParseMetaHeader(text, source);
}

PayloadLayout LayoutOf(const SequenceHeader& header, std::string_view source) {
  const ImageGeometry& geometry = header.geometry;
  PayloadLayout layout;
  layout.encoding = header.encoding;
  layout.bytes = std::uint64_t{geometry.FrameBytes()} * header.frameCount;
  layout.compressedSize = header.compressedSize;
  layout.allowTrailingBytes = !header.dataFile.empty();
  layout.source = source;
  layout.expectedSize = std::to_string(geometry.width) + " x " + std::to_string(geometry.height) +
                        " x " + std::to_string(geometry.components) + " components x " +
                        std::to_string(header.frameCount) + " frames x " +
                        std::to_string(ElementSize(geometry.elementType)) + "-byte elements (" +
                        header.sizesField + ")";
  return layout;
}

std::size_t ReadHeader(std::FILE* file, const std::string& path, std::string* buffer,
                       SequenceFormat* format) {
  std::size_t scanned = 0;
  std::optional<SequenceFormat> detected;
  while (true) {
    const std::size_t old = buffer->size();
    buffer->resize(old + kReadChunkBytes);
    const std::size_t got = std::fread(buffer->data() + old, 1, kReadChunkBytes, file);
    buffer->resize(old + got);
    if (std::ferror(file)) throw InputError(path, "", "a readable file", "a read error");
    const bool atEnd = got < kReadChunkBytes;
    if (!detected && (buffer->size() >= 8 || atEnd)) detected = DetectFormat(*buffer);
    if (detected) {
      if (const auto end = FindHeaderEnd(*buffer, *detected, &scanned, atEnd)) {
        *format = *detected;
        return *end;
      }
    }
    if (atEnd) ThrowUnterminated(path);
  }
}

}  // namespace emtrust::sequence_internal
