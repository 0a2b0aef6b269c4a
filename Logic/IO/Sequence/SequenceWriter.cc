#include "IO/Sequence/SequenceWriter.h"

#include "IO/Sequence/AtomicFile.h"
#include "IO/Sequence/FrameFields.h"
#include "IO/Sequence/MetaHeader.h"
#include "IO/Sequence/NrrdHeader.h"
#include "IO/Sequence/PixelPayload.h"

namespace emtrust {
namespace {

using namespace sequence_internal;

// The header for `sequence` whose data follows it, compressed to `compressedSize` bytes or raw.
std::string FormatHeader(const Sequence& sequence, SequenceFormat format, bool compressed,
                         std::size_t compressedSize) {
  const MetaDataLayout layout{compressed, compressedSize, "LOCAL"};
  std::string text = format == SequenceFormat::kNrrd
                         ? FormatNrrdHeaderStart(sequence.geometry(), sequence.headerFields(),
                                                 sequence.frameCount(), compressed)
                         : FormatMetaHeaderStart(sequence.geometry(), sequence.headerFields(),
                                                 sequence.frameCount(), layout);
  for (std::size_t index = 0; index < sequence.frameCount(); ++index) {
    CheckWritableFrame(sequence.frame(index), index, format);
    AppendFrameFields(&text, sequence.frame(index), index, format);
  }
  text += format == SequenceFormat::kNrrd ? std::string("\n") : FormatMetaHeaderEnd(layout);
  return text;
}

std::string Compressed(const Sequence& sequence, SequenceFormat format) {
  std::string data;
  AppendDeflated(&data, sequence.pixels().data(), sequence.pixels().size(),
                 format == SequenceFormat::kNrrd);
  return data;
}

}  // namespace

void WriteSequence(const std::string& path, const Sequence& sequence,
                   const SequenceWriteOptions& options) {
  const SequenceFormat format = FormatFromPath(path);
  const bool compress = options.compress && sequence.geometry().HasPixels();
  const std::string compressed = compress ? Compressed(sequence, format) : std::string();
  const std::string header = FormatHeader(sequence, format, compress, compressed.size());
  AtomicFile file(path);
  file.Write(header);
  if (compress) {
    file.Write(compressed);
  } else {
    file.Write(sequence.pixels().data(), sequence.pixels().size());
  }
  file.Commit();
}

std::string FormatSequence(const Sequence& sequence, SequenceFormat format,
                           const SequenceWriteOptions& options) {
  const bool compress = options.compress && sequence.geometry().HasPixels();
  const std::string compressed = compress ? Compressed(sequence, format) : std::string();
  std::string bytes = FormatHeader(sequence, format, compress, compressed.size());
  if (compress) {
    bytes += compressed;
  } else {
    bytes.append(reinterpret_cast<const char*>(sequence.pixels().data()), sequence.pixels().size());
  }
  return bytes;
}

}  // namespace emtrust
