#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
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
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view bytes) : bytes_(bytes) {}
  std::size_t Read(std::uint8_t* destination, std::size_t size) override;
  std::uint64_t remaining() const override { return bytes_.size(); }

 private:
  std::string_view bytes_;
};

// First `prefix` (bytes already read past the header), then the rest of `file` from its
// current position. Does not own `file`.
class FileSource final : public ByteSource {
 public:
  FileSource(std::FILE* file, std::string_view prefix);
  std::size_t Read(std::uint8_t* destination, std::size_t size) override;
  std::uint64_t remaining() const override { return prefix_.size() + fileRemaining_; }

 private:
  std::FILE* file_;
  std::string_view prefix_;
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

// Appends `size` bytes compressed as a zlib stream (MetaIO CompressedData) or a gzip stream
// (NRRD encoding gz).
void AppendDeflated(std::string* out, const std::uint8_t* data, std::size_t size, bool gzip);

}  // namespace emtrust::sequence_internal
