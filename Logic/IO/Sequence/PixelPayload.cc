#include "IO/Sequence/PixelPayload.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "Core/Geometry/InputError.h"

namespace emtrust::sequence_internal {
namespace {

constexpr std::size_t kChunkBytes = 1 << 18;
// zlib counts in 32-bit uInt: larger buffers are handed over in pieces.
constexpr std::uint64_t kMaxZlibSpan = 1u << 30;
// Deflate cannot compress better than about 1032:1, so a stream of n bytes never holds more
// than this; a larger claim is refused before allocating for it.
constexpr std::uint64_t kMaxDeflateRatio = 1040;

[[noreturn]] void Fail(const PayloadLayout& layout, std::string_view field,
                       std::string_view expected, std::string_view got) {
  throw InputError(layout.source, field, expected, got);
}

[[noreturn]] void Fail(const PayloadLayout& layout, std::string_view expected,
                       std::string_view got) {
  Fail(layout, "pixel data", expected, got);
}

std::string Bytes(std::uint64_t count) { return std::to_string(count) + " bytes"; }

// Checks common to both readers that need no frame: the data is no longer than the sizes say
// unless a data file may grow; the compressed size, as CompressedDataSize says it or as the
// data is, within the data there. Returns the compressed size for deflated data.
std::uint64_t CheckNotLonger(const PayloadLayout& layout, ByteSource& source) {
  const std::uint64_t available = source.remaining();
  if (layout.encoding == PixelEncoding::kRaw) {
    if (available > layout.bytes && !layout.allowTrailingBytes) {
      Fail(layout, Bytes(layout.bytes) + " (" + layout.expectedSize + ")",
           Bytes(available) + " (more data than the sizes say)");
    }
    return 0;
  }
  const std::uint64_t compressed = layout.compressedSize.value_or(available);
  if (compressed < available && !layout.allowTrailingBytes) {
    Fail(layout, Bytes(compressed) + " of compressed data (CompressedDataSize)",
         Bytes(available) + " after the header");
  }
  return compressed;
}

std::vector<std::uint8_t> ReadRaw(const PayloadLayout& layout, ByteSource& source) {
  const std::uint64_t available = source.remaining();
  if (available < layout.bytes) {
    Fail(layout, Bytes(layout.bytes) + " (" + layout.expectedSize + ")",
         Bytes(available) + " (truncated file or wrong sizes)");
  }
  CheckNotLonger(layout, source);
  std::vector<std::uint8_t> pixels(layout.bytes);
  std::size_t done = 0;
  while (done < pixels.size()) {
    const std::size_t got = source.Read(pixels.data() + done, pixels.size() - done);
    if (got == 0) Fail(layout, Bytes(layout.bytes), Bytes(done) + " before the end of the file");
    done += got;
  }
  return pixels;
}

}  // namespace

// Inflates a zlib or gzip stream (zlib tells them apart by their first bytes) piece by piece;
// concatenated gzip members are read one after the other. Errors name `field` of the layout's
// source.
class Inflater {
 public:
  Inflater(const PayloadLayout& layout, ByteSource& source, std::uint64_t compressedBytes);
  ~Inflater() { inflateEnd(&stream_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  // Exactly `size` bytes into `out`; `whole` describes them for messages.
  void Produce(std::uint8_t* out, std::uint64_t size, std::string_view field,
               std::string_view whole);
  // After the last byte the sizes call for (`total` in all): the stream must end there, and
  // with the data unless trailing bytes are allowed.
  void RequireEnd(std::uint64_t total, std::string_view field);
  // Back to the stream's first byte; false when the source cannot go back.
  bool Restart();
  std::uint64_t unusedInput() const { return stream_.avail_in + inputLeft_; }

 private:
  void Refill(std::string_view field);
  [[noreturn]] void Corrupt(int code, std::string_view field) const;
  // After an inflate() call: notes the member's end, or fails on a truncated or corrupt stream.
  void Judge(int code, std::string_view field);

  const PayloadLayout& layout_;
  ByteSource& source_;
  std::uint64_t compressedBytes_;
  std::uint64_t inputLeft_;
  std::vector<std::uint8_t> input_;
  z_stream stream_{};
  bool memberEnded_ = false;  // the last gzip member (or the zlib stream) ended, not reset
};

Inflater::Inflater(const PayloadLayout& layout, ByteSource& source, std::uint64_t compressedBytes)
    : layout_(layout),
      source_(source),
      compressedBytes_(compressedBytes),
      inputLeft_(compressedBytes),
      input_(kChunkBytes) {
  if (inflateInit2(&stream_, 15 + 32) != Z_OK) throw std::bad_alloc();
}

bool Inflater::Restart() {
  if (!source_.Seek(0) || inflateReset(&stream_) != Z_OK) return false;
  stream_.avail_in = 0;
  inputLeft_ = compressedBytes_;
  memberEnded_ = false;
  return true;
}

void Inflater::Refill(std::string_view field) {
  const std::size_t want =
      static_cast<std::size_t>(std::min<std::uint64_t>(inputLeft_, kChunkBytes));
  const std::size_t got = source_.Read(input_.data(), want);
  if (got == 0) {
    Fail(layout_, field, "compressed data", "the end of the file in the middle of it");
  }
  inputLeft_ -= got;
  stream_.next_in = input_.data();
  stream_.avail_in = static_cast<uInt>(got);
}

void Inflater::Corrupt(int code, std::string_view field) const {
  const char* message = stream_.msg != nullptr ? stream_.msg : zError(code);
  Fail(layout_, field, "a valid zlib or gzip stream",
       std::string("corrupt data (zlib: ") + message + ")");
}

void Inflater::Judge(int code, std::string_view field) {
  if (code == Z_STREAM_END) {
    memberEnded_ = true;
  } else if (code == Z_BUF_ERROR && stream_.avail_in == 0 && inputLeft_ == 0) {
    Fail(layout_, field, "a complete compressed stream", "its end missing (truncated file)");
  } else if (code != Z_OK) {
    Corrupt(code, field);
  }
}

void Inflater::Produce(std::uint8_t* out, std::uint64_t size, std::string_view field,
                       std::string_view whole) {
  std::uint64_t produced = 0;
  while (produced < size) {
    if (memberEnded_) {
      // Another gzip member may follow; without input left the data ends too early.
      if (unusedInput() == 0) {
        Fail(layout_, field, Bytes(size) + " after decompressing (" + std::string(whole) + ")",
             Bytes(produced));
      }
      if (inflateReset(&stream_) != Z_OK) Corrupt(Z_STREAM_ERROR, field);
      memberEnded_ = false;
    }
    if (stream_.avail_in == 0 && inputLeft_ > 0) Refill(field);
    stream_.next_out = out + produced;
    stream_.avail_out = static_cast<uInt>(std::min(size - produced, kMaxZlibSpan));
    const uInt before = stream_.avail_out;
    const int code = inflate(&stream_, Z_NO_FLUSH);
    produced += before - stream_.avail_out;
    Judge(code, field);
  }
}

void Inflater::RequireEnd(std::uint64_t total, std::string_view field) {
  std::uint8_t beyond = 0;  // catches output past the expected size
  while (!memberEnded_) {
    if (stream_.avail_in == 0 && inputLeft_ > 0) Refill(field);
    stream_.next_out = &beyond;
    stream_.avail_out = 1;
    const int code = inflate(&stream_, Z_NO_FLUSH);
    if (stream_.avail_out != 1) {
      Fail(layout_, field, Bytes(total) + " (" + layout_.expectedSize + ")",
           "more data after decompressing (wrong sizes)");
    }
    Judge(code, field);
  }
  if (unusedInput() > 0 && !layout_.allowTrailingBytes) {
    Fail(layout_, field, "the compressed stream to end with the file",
         Bytes(unusedInput()) + " after its end");
  }
}

namespace {

std::vector<std::uint8_t> ReadDeflated(const PayloadLayout& layout, ByteSource& source) {
  const std::uint64_t available = source.remaining();
  const std::uint64_t compressed = layout.compressedSize.value_or(available);
  if (compressed > available) {
    Fail(layout, Bytes(compressed) + " of compressed data (CompressedDataSize)",
         Bytes(available) + " (truncated file)");
  }
  CheckNotLonger(layout, source);
  if (layout.bytes / kMaxDeflateRatio > compressed) {
    Fail(layout,
         "compressed data that can hold " + Bytes(layout.bytes) + " (" + layout.expectedSize + ")",
         Bytes(compressed));
  }
  std::vector<std::uint8_t> pixels(layout.bytes);
  Inflater inflater(layout, source, compressed);
  inflater.Produce(pixels.data(), pixels.size(), "pixel data", layout.expectedSize);
  inflater.RequireEnd(pixels.size(), "pixel data");
  return pixels;
}

}  // namespace

std::size_t MemorySource::Read(std::uint8_t* destination, std::size_t size) {
  const std::size_t count = std::min(size, bytes_.size());
  if (count > 0) std::memcpy(destination, bytes_.data(), count);
  bytes_.remove_prefix(count);
  return count;
}

bool MemorySource::Seek(std::uint64_t offset) {
  if (offset > all_.size()) return false;
  bytes_ = all_.substr(static_cast<std::size_t>(offset));
  return true;
}

FileSource::FileSource(std::FILE* file, std::string_view prefix)
    : file_(file), wholePrefix_(prefix), prefix_(prefix) {
  fileStart_ = ftello(file_);
  if (fileStart_ >= 0 && fseeko(file_, 0, SEEK_END) == 0) {
    const off_t end = ftello(file_);
    if (end >= fileStart_) fileBytes_ = static_cast<std::uint64_t>(end - fileStart_);
    fseeko(file_, fileStart_, SEEK_SET);
  }
  fileRemaining_ = fileBytes_;
}

bool FileSource::Seek(std::uint64_t offset) {
  if (fileStart_ < 0 || offset > wholePrefix_.size() + fileBytes_) return false;
  const std::uint64_t inPrefix = std::min<std::uint64_t>(offset, wholePrefix_.size());
  const std::uint64_t inFile = offset - inPrefix;
  if (fseeko(file_, fileStart_ + static_cast<off_t>(inFile), SEEK_SET) != 0) return false;
  prefix_ = wholePrefix_.substr(static_cast<std::size_t>(inPrefix));
  fileRemaining_ = fileBytes_ - inFile;
  return true;
}

std::size_t FileSource::Read(std::uint8_t* destination, std::size_t size) {
  std::size_t count = std::min(size, prefix_.size());
  if (count > 0) {
    std::memcpy(destination, prefix_.data(), count);
    prefix_.remove_prefix(count);
    return count;
  }
  count =
      std::fread(destination, 1,
                 static_cast<std::size_t>(std::min<std::uint64_t>(size, fileRemaining_)), file_);
  fileRemaining_ -= count;
  return count;
}

std::vector<std::uint8_t> ReadPayload(const PayloadLayout& layout, ByteSource& source) {
  return layout.encoding == PixelEncoding::kRaw ? ReadRaw(layout, source)
                                                : ReadDeflated(layout, source);
}

FramePayload::FramePayload(PayloadLayout layout, std::size_t frameBytes, std::size_t frameCount,
                           ByteSource& source)
    : layout_(std::move(layout)),
      frameBytes_(frameBytes),
      frameCount_(frameCount),
      source_(source) {
  available_ = source_.remaining();
  compressed_ = CheckNotLonger(layout_, source_);
  if (layout_.encoding == PixelEncoding::kDeflate) {
    inflater_ = std::make_unique<Inflater>(layout_, source_, compressed_);
  }
}

FramePayload::~FramePayload() = default;

std::string FramePayload::FrameField(std::size_t index) const {
  return "pixel data of frame " + std::to_string(index) + " (of " + std::to_string(frameCount_) +
         ")";
}

void FramePayload::Read(std::size_t index, std::uint8_t* out) {
  if (index >= frameCount_) throw std::out_of_range("FramePayload::Read: no such frame");
  if (inflater_) {
    ReadDeflated(index, out);
  } else {
    ReadRaw(index, out);
  }
}

void FramePayload::ReadRaw(std::size_t index, std::uint8_t* out) {
  const std::string field = FrameField(index);
  if (!source_.Seek(std::uint64_t{index} * frameBytes_)) {
    Fail(layout_, field,
         Bytes(frameBytes_) + " at byte " + std::to_string(std::uint64_t{index} * frameBytes_),
         "the end of the file before it (truncated file)");
  }
  std::size_t done = 0;
  while (done < frameBytes_) {
    const std::size_t got = source_.Read(out + done, frameBytes_ - done);
    if (got == 0) {
      Fail(layout_, field, Bytes(frameBytes_),
           Bytes(done) + " before the end of the file (truncated file)");
    }
    done += got;
  }
}

void FramePayload::ReadDeflated(std::size_t index, std::uint8_t* out) {
  if (index < nextFrame_) {
    if (!inflater_->Restart()) {
      Fail(layout_, FrameField(index), "data that can be read again from its start",
           "a source that cannot go back");
    }
    nextFrame_ = 0;
  }
  while (nextFrame_ < index) {
    skipped_.resize(frameBytes_);
    inflater_->Produce(skipped_.data(), frameBytes_, FrameField(nextFrame_), "one frame");
    ++nextFrame_;
  }
  const std::string field = FrameField(index);
  inflater_->Produce(out, frameBytes_, field, "one frame");
  ++nextFrame_;
  if (nextFrame_ < frameCount_) return;
  inflater_->RequireEnd(layout_.bytes, field);
  // All frames were had, but the data is shorter than CompressedDataSize says.
  if (compressed_ > available_) {
    Fail(layout_, field, Bytes(compressed_) + " of compressed data (CompressedDataSize)",
         Bytes(available_) + " (truncated file)");
  }
}

void AppendDeflated(std::string* out, const std::uint8_t* data, std::size_t size, bool gzip) {
  z_stream stream{};
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, gzip ? 15 + 16 : 15, 8,
                   Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::bad_alloc();
  }
  std::vector<std::uint8_t> chunk(kChunkBytes);
  std::size_t consumed = 0;
  int code = Z_OK;
  while (code != Z_STREAM_END) {
    const std::size_t span =
        static_cast<std::size_t>(std::min<std::uint64_t>(size - consumed, kMaxZlibSpan));
    stream.next_in = const_cast<Bytef*>(data + consumed);
    stream.avail_in = static_cast<uInt>(span);
    const bool last = consumed + span == size;
    stream.next_out = chunk.data();
    stream.avail_out = static_cast<uInt>(chunk.size());
    code = deflate(&stream, last ? Z_FINISH : Z_NO_FLUSH);
    consumed += span - stream.avail_in;
    out->append(reinterpret_cast<const char*>(chunk.data()), chunk.size() - stream.avail_out);
  }
  deflateEnd(&stream);
}

}  // namespace emtrust::sequence_internal
