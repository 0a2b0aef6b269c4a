#include "IO/Sequence/SequenceReader.h"

#include <optional>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/FrameFields.h"
#include "IO/Sequence/HeaderText.h"
#include "IO/Sequence/PixelPayload.h"
#include "IO/Sequence/SequenceFile.h"

namespace emtrust {
namespace {

using namespace sequence_internal;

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
