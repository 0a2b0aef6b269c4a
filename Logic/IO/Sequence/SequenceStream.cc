#include "IO/Sequence/SequenceStream.h"

#include <fcntl.h>

#include <optional>
#include <stdexcept>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/FrameFields.h"
#include "IO/Sequence/HeaderText.h"
#include "IO/Sequence/PixelPayload.h"
#include "IO/Sequence/SequenceFile.h"

namespace emtrust {

using namespace sequence_internal;

// Where the pixels come from, an open file or bytes in memory, and their reader.
struct SequenceStream::Data {
  FilePointer file;           // the sequence file, or its data file
  std::string bytes;          // FromBytes: the whole input
  std::string dataFileBytes;  // FromBytes: a separate data file, as the loader gave it
  std::string layoutSource;   // the file the pixels are in, for messages
  std::unique_ptr<ByteSource> source;
  std::unique_ptr<FramePayload> payload;
};

SequenceStream::SequenceStream(Unopened, std::string source)
    : source_(std::move(source)), data_(std::make_unique<Data>()) {}

SequenceStream::SequenceStream(const std::string& path) : SequenceStream(Unopened{}, path) {
  Data& data = *data_;
  data.file = OpenForReading(path);
  SequenceFormat format = SequenceFormat::kMetaImage;
  std::size_t headerSize = 0;
  SequenceHeader header;
  {
    std::string buffer;  // the header text, gone once its frames are kept
    headerSize = ReadHeader(data.file.get(), path, &buffer, &format);
    header = ParseHeader(std::string_view(buffer).substr(0, headerSize), format, path);
    Keep(header);
  }
  if (!geometry_.HasPixels()) return;
  if (header.dataFile.empty()) {
    data.layoutSource = path;
    if (fseeko(data.file.get(), static_cast<off_t>(headerSize), SEEK_SET) != 0) {
      throw InputError(path, "", "a file that can be read at its data", "a seek error");
    }
  } else {
    data.layoutSource = DataFilePath(path, header.dataFile);
    data.file = OpenDataFile(path, data.layoutSource);
  }
  // The kernel then reads ahead as far as it sees fit: frames come in order.
  posix_fadvise(fileno(data.file.get()), 0, 0, POSIX_FADV_SEQUENTIAL);
  data.source = std::make_unique<FileSource>(data.file.get(), std::string_view());
  StartPixels(header);
}

SequenceStream SequenceStream::FromBytes(std::string bytes, std::string sourceName,
                                         const DataFileLoader& loadDataFile) {
  SequenceStream stream(Unopened{}, std::move(sourceName));
  Data& data = *stream.data_;
  data.bytes = std::move(bytes);
  const std::string_view all(data.bytes);
  const SequenceFormat format = DetectFormat(all);
  std::size_t scanned = 0;
  const std::optional<std::size_t> end = FindHeaderEnd(all, format, &scanned, true);
  if (!end) ThrowUnterminated(stream.source_);
  SequenceHeader header = ParseHeader(all.substr(0, *end), format, stream.source_);
  stream.Keep(header);
  if (!stream.geometry_.HasPixels()) return stream;
  if (header.dataFile.empty()) {
    data.layoutSource = stream.source_;
    data.source = std::make_unique<MemorySource>(all.substr(*end));
  } else {
    if (!loadDataFile) {
      throw InputError(stream.source_, header.dataFile, "pixel data in the file itself",
                       "a separate data file, which cannot be opened here");
    }
    data.dataFileBytes = loadDataFile(header.dataFile);
    data.layoutSource = header.dataFile;
    data.source = std::make_unique<MemorySource>(data.dataFileBytes);
  }
  stream.StartPixels(header);
  return stream;
}

SequenceStream::~SequenceStream() = default;
SequenceStream::SequenceStream(SequenceStream&&) noexcept = default;
SequenceStream& SequenceStream::operator=(SequenceStream&&) noexcept = default;

void SequenceStream::Keep(SequenceHeader& header) {
  std::vector<SequenceFrame> frames = BuildFrames(header, source_);
  geometry_ = header.geometry;
  frames_ = Sequence(ImageGeometry{}, std::move(header.headerFields), std::move(frames), {});
  header.frameFields.clear();
  header.frameFields.shrink_to_fit();
}

void SequenceStream::StartPixels(const SequenceHeader& header) {
  data_->payload =
      std::make_unique<FramePayload>(LayoutOf(header, data_->layoutSource), geometry_.FrameBytes(),
                                     header.frameCount, *data_->source);
}

Sequence SequenceStream::TakeWithoutPixels() && { return std::move(frames_); }

const std::uint8_t* SequenceStream::FramePixels(std::size_t index) {
  if (!data_->payload || index >= frameCount()) {
    throw std::out_of_range("SequenceStream::FramePixels: " + source_ + " has no pixels of frame " +
                            std::to_string(index));
  }
  if (havePixels_ && pixelsFrame_ == index) return pixels_.data();
  pixels_.resize(geometry_.FrameBytes());
  havePixels_ = false;
  data_->payload->Read(index, pixels_.data());
  pixelsFrame_ = index;
  havePixels_ = true;
  return pixels_.data();
}

}  // namespace emtrust
