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

[[noreturn]] void Fail(const PayloadLayout& layout, std::string_view expected,
                       std::string_view got) {
  throw InputError(layout.source, "pixel data", expected, got);
}

std::string Bytes(std::uint64_t count) { return std::to_string(count) + " bytes"; }

std::vector<std::uint8_t> ReadRaw(const PayloadLayout& layout, ByteSource& source) {
  const std::uint64_t available = source.remaining();
  if (available < layout.bytes || (available > layout.bytes && !layout.allowTrailingBytes)) {
    Fail(layout, Bytes(layout.bytes) + " (" + layout.expectedSize + ")",
         Bytes(available) + (available < layout.bytes ? " (truncated file or wrong sizes)"
                                                      : " (more data than the sizes say)"));
  }
  std::vector<std::uint8_t> pixels(layout.bytes);
  std::size_t done = 0;
  while (done < pixels.size()) {
    const std::size_t got = source.Read(pixels.data() + done, pixels.size() - done);
    if (got == 0) Fail(layout, Bytes(layout.bytes), Bytes(done) + " before the end of the file");
    done += got;
  }
  return pixels;
}

// Inflates a zlib or gzip stream (zlib tells them apart by their first bytes) into exactly
// `pixels->size()` bytes; concatenated gzip members are read one after the other.
class Inflater {
 public:
  Inflater(const PayloadLayout& layout, ByteSource& source, std::uint64_t compressedBytes);
  ~Inflater() { inflateEnd(&stream_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
  void Run(std::vector<std::uint8_t>* pixels);
  std::uint64_t unusedInput() const { return stream_.avail_in + inputLeft_; }

 private:
  void Refill();
  [[noreturn]] void Corrupt(int code) const;

  const PayloadLayout& layout_;
  ByteSource& source_;
  std::uint64_t inputLeft_;
  std::vector<std::uint8_t> input_;
  z_stream stream_{};
};

Inflater::Inflater(const PayloadLayout& layout, ByteSource& source, std::uint64_t compressedBytes)
    : layout_(layout), source_(source), inputLeft_(compressedBytes), input_(kChunkBytes) {
  if (inflateInit2(&stream_, 15 + 32) != Z_OK) throw std::bad_alloc();
}

void Inflater::Refill() {
  const std::size_t want =
      static_cast<std::size_t>(std::min<std::uint64_t>(inputLeft_, kChunkBytes));
  const std::size_t got = source_.Read(input_.data(), want);
  if (got == 0) Fail(layout_, "compressed data", "the end of the file in the middle of it");
  inputLeft_ -= got;
  stream_.next_in = input_.data();
  stream_.avail_in = static_cast<uInt>(got);
}

void Inflater::Corrupt(int code) const {
  const char* message = stream_.msg != nullptr ? stream_.msg : zError(code);
  Fail(layout_, "a valid zlib or gzip stream", std::string("corrupt data (zlib: ") + message + ")");
}

void Inflater::Run(std::vector<std::uint8_t>* pixels) {
  std::uint64_t produced = 0;
  std::uint8_t beyond = 0;  // catches output past the expected size
  while (true) {
    if (stream_.avail_in == 0 && inputLeft_ > 0) Refill();
    const bool full = produced == pixels->size();
    stream_.next_out = full ? &beyond : pixels->data() + produced;
    stream_.avail_out =
        full ? 1 : static_cast<uInt>(std::min(pixels->size() - produced, kMaxZlibSpan));
    const uInt before = stream_.avail_out;
    const int code = inflate(&stream_, Z_NO_FLUSH);
    if (full && stream_.avail_out != before) {
      Fail(layout_, Bytes(pixels->size()) + " (" + layout_.expectedSize + ")",
           "more data after decompressing (wrong sizes)");
    }
    produced += before - stream_.avail_out;
    if (code == Z_STREAM_END) {
      if (produced == pixels->size() || unusedInput() == 0) break;
      if (inflateReset(&stream_) != Z_OK) Corrupt(Z_STREAM_ERROR);
    } else if (code == Z_BUF_ERROR && stream_.avail_in == 0 && inputLeft_ == 0) {
      Fail(layout_, "a complete compressed stream", "its end missing (truncated file)");
    } else if (code != Z_OK) {
      Corrupt(code);
    }
  }
  if (produced < pixels->size()) {
    Fail(layout_, Bytes(pixels->size()) + " after decompressing (" + layout_.expectedSize + ")",
         Bytes(produced));
  }
}

std::vector<std::uint8_t> ReadDeflated(const PayloadLayout& layout, ByteSource& source) {
  const std::uint64_t available = source.remaining();
  const std::uint64_t compressed = layout.compressedSize.value_or(available);
  if (compressed > available) {
    Fail(layout, Bytes(compressed) + " of compressed data (CompressedDataSize)",
         Bytes(available) + " (truncated file)");
  }
  if (compressed < available && !layout.allowTrailingBytes) {
    Fail(layout, Bytes(compressed) + " of compressed data (CompressedDataSize)",
         Bytes(available) + " after the header");
  }
  if (layout.bytes / kMaxDeflateRatio > compressed) {
    Fail(layout,
         "compressed data that can hold " + Bytes(layout.bytes) + " (" + layout.expectedSize + ")",
         Bytes(compressed));
  }
  std::vector<std::uint8_t> pixels(layout.bytes);
  Inflater inflater(layout, source, compressed);
  inflater.Run(&pixels);
  if (inflater.unusedInput() > 0 && !layout.allowTrailingBytes) {
    Fail(layout, "the compressed stream to end with the file",
         Bytes(inflater.unusedInput()) + " after its end");
  }
  return pixels;
}

}  // namespace

std::size_t MemorySource::Read(std::uint8_t* destination, std::size_t size) {
  const std::size_t count = std::min(size, bytes_.size());
  if (count > 0) std::memcpy(destination, bytes_.data(), count);
  bytes_.remove_prefix(count);
  return count;
}

FileSource::FileSource(std::FILE* file, std::string_view prefix) : file_(file), prefix_(prefix) {
  const off_t position = ftello(file_);
  if (position >= 0 && fseeko(file_, 0, SEEK_END) == 0) {
    const off_t end = ftello(file_);
    if (end >= position) fileRemaining_ = static_cast<std::uint64_t>(end - position);
    fseeko(file_, position, SEEK_SET);
  }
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
