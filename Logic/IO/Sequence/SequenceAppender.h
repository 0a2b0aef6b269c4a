#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "IO/Sequence/Sequence.h"

namespace emtrust {

namespace sequence_internal {
class AtomicFile;
}

// A recorded sequence file and the frames it holds, as a recording reports what it wrote.
struct RecordedFile {
  std::string path;
  std::size_t frames = 0;
};

struct SequenceAppenderOptions {
  // While frames come, the header is rewritten at most this often (and at Flush and Close):
  // if the process dies, the frames after the last rewrite are lost. 0 rewrites it after every
  // frame. Each rewrite writes the whole header, about 150 bytes per transform and frame, which
  // after hours is hundreds of megabytes: the interval then grows so that rewriting takes at
  // most 1/rewriteShare of the time (except with 0, which asks for every frame).
  double headerInterval_s = 1.0;
  // The time between two rewrites is at least this many times the last rewrite's own.
  double rewriteShare = 20.0;
  // Close() then leaves one file with the pixels after the header (ElementDataFile = LOCAL),
  // as WriteSequence writes it; otherwise the header keeps naming the separate data file.
  bool mergeOnClose = true;
};

// Records a sequence frame by frame into an .igs.mha, so that a recording survives the
// recorder being killed. MetaIO wants the frame fields in the header and ElementDataFile as its
// last line, so the header cannot grow in place: while recording, pixels go to a separate data
// file ("rec.igs.raw" beside "rec.igs.mha", flushed with each header rewrite) and the header,
// naming it, is rewritten whole under a temporary name and renamed over the old one. At any
// moment "rec.igs.mha" is thus a complete header for the frames flushed so far, whose pixels
// are all in the data file (which may hold more): ReadSequence opens it as it is. The frame
// fields wait in a file of their own too ("rec.igs.fields", copied into each header by the
// kernel), so that memory stays the same however long the recording: hours of tracking hold
// hundreds of megabytes of them.
// Only .igs.mha: write NRRD afterwards with WriteSequence.
class SequenceAppender {
 public:
  // Starts a recording at `path` (replacing what is there) whose frames all have `geometry`;
  // `headerFields` as Sequence::headerFields(). Throws std::invalid_argument for a path that is
  // not .mha or fields that cannot be written, std::runtime_error on I/O failure.
  SequenceAppender(std::string path, const ImageGeometry& geometry,
                   std::vector<SequenceField> headerFields = {},
                   const SequenceAppenderOptions& options = {});
  // Close()s, swallowing errors: call Close() to see them.
  ~SequenceAppender();
  SequenceAppender(const SequenceAppender&) = delete;
  SequenceAppender& operator=(const SequenceAppender&) = delete;

  // Appends a frame with `pixels` (geometry().FrameBytes() bytes; nullptr: blank). Throws
  // std::invalid_argument for a frame WriteSequence would refuse, std::logic_error after
  // Close(), std::runtime_error on I/O failure.
  void Append(const SequenceFrame& frame, const std::uint8_t* pixels = nullptr);
  // Makes all frames appended so far readable from the file.
  void Flush();
  // Flush(), when frames came since the last one and its interval has passed (as Append checks
  // it): for a caller that looks in now and then, so that a stream that stops is flushed too.
  void FlushIfDue();
  // Flushes and finishes the file (see SequenceAppenderOptions::mergeOnClose).
  void Close();

  std::size_t frameCount() const { return frameCount_; }
  // The separate data file while recording; empty for tracker-only recordings, which need none.
  const std::string& dataPath() const { return dataPath_; }

 private:
  // The header with the frame fields so far into `out`.
  void WriteHeader(sequence_internal::AtomicFile& out, bool local);

  std::string path_;
  ImageGeometry geometry_;
  std::vector<SequenceField> headerFields_;
  SequenceAppenderOptions options_;
  std::string dataPath_;
  std::string dataName_;  // as written in ElementDataFile: the name beside the header
  std::FILE* data_ = nullptr;
  std::string linesPath_;  // the header's frame fields so far, "rec.igs.fields"
  std::FILE* lines_ = nullptr;
  std::uint64_t linesBytes_ = 0;
  std::string frameLines_;  // one frame's, reused
  std::size_t frameCount_ = 0;
  std::size_t flushedFrames_ = 0;  // in the header on disk
  double interval_s_ = 0.0;        // until the next rewrite
  std::vector<std::uint8_t> blank_;
  std::chrono::steady_clock::time_point lastFlush_;
  bool closed_ = false;
};

}  // namespace emtrust
