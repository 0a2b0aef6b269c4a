#include "IO/Sequence/SequenceReader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/FrameFields.h"
#include "IO/Sequence/HeaderText.h"
#include "IO/Sequence/MetaHeader.h"
#include "IO/Sequence/NrrdHeader.h"
#include "IO/Sequence/PixelPayload.h"

namespace emtrust {
namespace {

using namespace sequence_internal;

constexpr std::size_t kReadChunkBytes = 1 << 20;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePointer = std::unique_ptr<std::FILE, FileCloser>;

FilePointer OpenForReading(const std::string& path) {
  FilePointer file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, "", "a readable file", std::strerror(errno));
  return file;
}

// The data file a header names; a failure names the header, where the name was found.
FilePointer OpenDataFile(const std::string& headerPath, const std::string& dataPath) {
  FilePointer file(std::fopen(dataPath.c_str(), "rb"));
  if (!file) {
    throw InputError(headerPath, "data file", "a readable data file " + dataPath,
                     std::strerror(errno));
  }
  return file;
}

[[noreturn]] void ThrowUnterminated(std::string_view source) {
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

// A data file named in a header lies beside it unless the name is absolute.
std::string DataFilePath(const std::string& headerPath, const std::string& dataFile) {
  const std::filesystem::path name(dataFile);
  if (name.is_absolute()) return dataFile;
  return (std::filesystem::path(headerPath).parent_path() / name).string();
}

// Reads the file in pieces until the whole header is in `*buffer`; returns its size.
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

// The sequence a header describes; `readPixels(header)` reads its pixels when it has any.
template <typename ReadPixels>
Sequence Assemble(std::string_view headerText, SequenceFormat format, std::string_view source,
                  ReadPixels readPixels) {
  SequenceHeader header = ParseHeader(headerText, format, source);
  std::vector<SequenceFrame> frames = BuildFrames(header, source);
  std::vector<std::uint8_t> pixels;
  if (header.geometry.HasPixels()) pixels = readPixels(header);
  return Sequence(header.geometry, std::move(header.headerFields), std::move(frames),
                  std::move(pixels));
}

}  // namespace

Sequence ReadSequence(const std::string& path) {
  const FilePointer file = OpenForReading(path);
  std::string buffer;
  SequenceFormat format = SequenceFormat::kMetaImage;
  const std::size_t headerSize = ReadHeader(file.get(), path, &buffer, &format);
  const std::string_view bytes(buffer);
  return Assemble(bytes.substr(0, headerSize), format, path, [&](const SequenceHeader& header) {
    if (header.dataFile.empty()) {
      FileSource source(file.get(), bytes.substr(headerSize));
      return ReadPayload(LayoutOf(header, path), source);
    }
    const std::string dataPath = DataFilePath(path, header.dataFile);
    const FilePointer dataFile = OpenDataFile(path, dataPath);
    FileSource source(dataFile.get(), {});
    return ReadPayload(LayoutOf(header, dataPath), source);
  });
}

Sequence ParseSequence(std::string_view bytes, std::string_view sourceName,
                       const DataFileLoader& loadDataFile) {
  const SequenceFormat format = DetectFormat(bytes);
  std::size_t scanned = 0;
  const std::optional<std::size_t> end = FindHeaderEnd(bytes, format, &scanned, true);
  if (!end) ThrowUnterminated(sourceName);
  return Assemble(bytes.substr(0, *end), format, sourceName, [&](const SequenceHeader& header) {
    if (header.dataFile.empty()) {
      MemorySource source(bytes.substr(*end));
      return ReadPayload(LayoutOf(header, sourceName), source);
    }
    if (!loadDataFile) {
      throw InputError(sourceName, header.dataFile, "pixel data in the file itself",
                       "a separate data file, which cannot be opened here");
    }
    const std::string data = loadDataFile(header.dataFile);
    MemorySource source(data);
    return ReadPayload(LayoutOf(header, header.dataFile), source);
  });
}

}  // namespace emtrust
