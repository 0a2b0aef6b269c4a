#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/SequenceHeader.h"

// The pixel data of a sequence file: raw bytes, or one zlib or gzip stream (zlib does the
// work), read with every size checked against what is there before anything is allocated.
namespace emtrust::sequence_internal {

// The bytes after a header, or those of a separate data file, pulled in pieces.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Copies up to `size` bytes to `destination`; returns how many, 0 at the end.
  virtual std::size_t Read(std::uint8_t* destination, std::size_t size) = 0;
  // Bytes not read yet.
  virtual std::uint64_t remaining() const = 0;
  // Goes back, or ahead, to `offset` bytes from where the source began; false when it cannot.
  virtual bool Seek(std::uint64_t offset) = 0;
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view bytes) : all_(bytes), bytes_(bytes) {}
  std::size_t Read(std::uint8_t* destination, std::size_t size) override;
  std::uint64_t remaining() const override { return bytes_.size(); }
  bool Seek(std::uint64_t offset) override;

 private:
  std::string_view all_;
  std::string_view bytes_;
};

// First `prefix` (bytes already read past the header), then the rest of `file` from its
// current position. Does not own `file`.
class FileSource final : public ByteSource {
 public:
  FileSource(std::FILE* file, std::string_view prefix);
  std::size_t Read(std::uint8_t* destination, std::size_t size) override;
  std::uint64_t remaining() const override { return prefix_.size() + fileRemaining_; }
  bool Seek(std::uint64_t offset) override;

 private:
  std::FILE* file_;
  std::string_view wholePrefix_;
  std::string_view prefix_;
  off_t fileStart_ = 0;          // the file's position when the source was made
  std::uint64_t fileBytes_ = 0;  // from there to its end
  std::uint64_t fileRemaining_ = 0;
};

// What the header says the data must be.
struct PayloadLayout {
  PixelEncoding encoding = PixelEncoding::kRaw;
  std::uint64_t bytes = 0;                      // decoded size
  std::optional<std::uint64_t> compressedSize;  // MetaIO CompressedDataSize
  // A separate data file may be longer than needed: a live recording appends to it while its
  // header names only the frames written so far. Data that follows a header may not.
  bool allowTrailingBytes = false;
  std::string_view source;   // the file, for messages
  std::string expectedSize;  // e.g. "820 x 616 x 97 frames x 1 byte (DimSize)"
};

// Reads and checks the data; throws InputError naming the file and what was expected.
std::vector<std::uint8_t> ReadPayload(const PayloadLayout& layout, ByteSource& source);

class Inflater;

// Reads the data one frame at a time into a caller's buffer, for files too large to hold: raw
// data by seeking to the frame, deflated data by inflating up to it (from the start again for an
// earlier frame than the last one read). Only what the frames asked for so far is checked, so
// that the frames before a truncated or corrupt part are had; the data's end is checked with the
// last frame. `source` must outlive the reader.
class FramePayload {
 public:
  // Throws InputError when the data is longer than the sizes say (which no frame needs to see).
  FramePayload(PayloadLayout layout, std::size_t frameBytes, std::size_t frameCount,
               ByteSource& source);
  ~FramePayload();
  FramePayload(const FramePayload&) = delete;
  FramePayload& operator=(const FramePayload&) = delete;

  // Decodes frame `index` into `out` (frameBytes bytes). Throws InputError naming the file and
  // the frame ("pixel data of frame 12") when the data ends or is corrupt before the frame's
  // end, or, reading the last frame, when something is wrong after it.
  void Read(std::size_t index, std::uint8_t* out);

 private:
  void ReadRaw(std::size_t index, std::uint8_t* out);
  void ReadDeflated(std::size_t index, std::uint8_t* out);
  std::string FrameField(std::size_t index) const;

  PayloadLayout layout_;
  std::size_t frameBytes_;
  std::size_t frameCount_;
  ByteSource& source_;
  std::unique_ptr<Inflater> inflater_;  // deflated data
  std::size_t nextFrame_ = 0;           // where the inflater stands
  std::uint64_t available_ = 0;         // bytes there when the reader was made
  std::uint64_t compressed_ = 0;        // what CompressedDataSize claims, else available_
  std::vector<std::uint8_t> skipped_;   // frames inflated on the way to a later one
};

// Appends `size` bytes compressed as a zlib stream (MetaIO CompressedData) or a gzip stream
// (NRRD encoding gz).
void AppendDeflated(std::string* out, const std::uint8_t* data, std::size_t size, bool gzip);

}  // namespace emtrust::sequence_internal
