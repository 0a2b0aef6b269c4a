#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceReader.h"

namespace emtrust {

namespace sequence_internal {
struct SequenceHeader;
}

// A PLUS sequence file read frame by frame, for recordings too long to hold: an hour of PAL
// video is about 100 GB of pixels. The header — the geometry, the header fields and every
// frame's fields, which PLUS keeps there — is read when the stream opens, with the checks of
// ReadSequence; the pixels are read when a frame's are asked for, into one frame's buffer, raw
// or zlib/gzip-compressed, from the file itself or its data file. Memory stays that of the
// header and one frame, however long the recording.
//
// Frames are meant to be read in order: a raw frame is found by seeking, a compressed one by
// inflating the frames before it, and a frame before the last one read starts the inflation
// over. A file whose data ends or goes bad part way gives the frames before as they are, and an
// InputError naming the frame at the frame where it does.
class SequenceStream {
 public:
  // Opens `path` and reads its header. Throws InputError as ReadSequence does for anything
  // wrong with the header, and for data longer than the sizes say.
  explicit SequenceStream(const std::string& path);
  // The same over a file held in memory (tests, the fuzzer); `sourceName` names it in messages,
  // and a separate data file is asked of `loadDataFile` as ParseSequence asks it.
  static SequenceStream FromBytes(std::string bytes, std::string sourceName,
                                  const DataFileLoader& loadDataFile = {});

  ~SequenceStream();
  SequenceStream(SequenceStream&&) noexcept;
  SequenceStream& operator=(SequenceStream&&) noexcept;

  const std::string& source() const { return source_; }
  const ImageGeometry& geometry() const { return geometry_; }
  const std::vector<SequenceField>& headerFields() const { return frames_.headerFields(); }
  std::size_t frameCount() const { return frames_.frameCount(); }
  const std::vector<SequenceFrame>& frames() const { return frames_.frames(); }
  const SequenceFrame& frame(std::size_t index) const { return frames_.frame(index); }
  std::vector<std::string> TransformNames() const { return frames_.TransformNames(); }
  // The frames with their fields and no pixels, as a tracker-only Sequence (DimSize 0 0 N), for
  // whatever needs the poses only.
  const Sequence& withoutPixels() const { return frames_; }
  Sequence TakeWithoutPixels() &&;

  // The pixels of frame `index`, geometry().FrameBytes() bytes, valid until the next call.
  // Throws InputError naming the file and the frame when its data cannot be had, and
  // std::out_of_range for an index beyond the frames or a file without pixels.
  const std::uint8_t* FramePixels(std::size_t index);

 private:
  struct Data;
  struct Unopened {};
  SequenceStream(Unopened, std::string source);
  // The header's geometry, fields and frames into this stream.
  void Keep(sequence_internal::SequenceHeader& header);
  // The pixel reader over data_->source.
  void StartPixels(const sequence_internal::SequenceHeader& header);

  std::string source_;
  std::unique_ptr<Data> data_;
  ImageGeometry geometry_;
  Sequence frames_;
  std::vector<std::uint8_t> pixels_;  // of the frame read last
  std::size_t pixelsFrame_ = 0;
  bool havePixels_ = false;
};

}  // namespace emtrust
