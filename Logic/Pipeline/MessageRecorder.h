#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "IGTL/Messages.h"
#include "IO/Sequence/SequenceAppender.h"

namespace emtrust {

// Records received OpenIGTLink messages into PLUS sequence files while running (SequenceAppender:
// a killed process loses at most the frames since the last header rewrite, one second by
// default). A sequence file has one image geometry, so:
//  - TRANSFORM, STRING and STATUS go to `path` (tracker-only): messages with the same
//    timestamp make one frame, as PLUS records one tracker sample; STRING text is the frame
//    field `<Device>Text`, STATUS the field `<Device>Status` ("code subcode name: text"),
//    COMMAND and RTS_COMMAND `<Device>Command` and `<Device>Reply` ("name id: text").
//  - each IMAGE device goes to `<path without .igs.mha>_<Device>.igs.mha`, one frame per image,
//    as long as its geometry stays that of the file's first frame (SameImageGeometry: size and
//    pixel format exactly, spacing within kGeometryTolerance, so a PlusServer's frame-by-frame
//    float jitter stays in one file). An image whose geometry really changes closes that file
//    and starts the next one, `..._<Device>_2.igs.mha`, `_3`, …, and says so in notes().
//  - a header-v2 message's metadata (OpenIGTLink 3) goes into its frame as fields `<Device><Key>`
//    (non-alphanumerics as '_'), PLUS's naming of per-frame fields; a TRANSFORM's
//    "TransformStatus" (and "TransformValid") is the transform's status instead, as PLUS records
//    it in `<Device>TransformStatus`. A field that cannot be written (a reserved or repeated name)
//    is left out and counted, never its frame.
// A message that cannot be recorded (a non-finite timestamp, ...) is counted, never thrown.
class MessageRecorder {
 public:
  // Throws std::invalid_argument unless `path` ends in .igs.mha or .mha.
  explicit MessageRecorder(std::string path, const SequenceAppenderOptions& options = {});
  ~MessageRecorder();

  void Record(const Message& message);
  // Appends the frame being assembled and rewrites every file's header: after this everything
  // recorded so far opens.
  void Flush();
  // The same for the files whose header is due (SequenceAppender::FlushIfDue): the host calls
  // it about twice a second, so that a stream that stops is in its file a second later too.
  void FlushIfDue();
  void Close();

  std::uint64_t recorded() const { return recorded_; }
  std::uint64_t skipped() const { return skipped_; }
  std::uint64_t skippedFields() const { return skippedFields_; }
  // The file of `deviceName`'s images: the first one (part 1), or the one opened at its
  // (part − 1)th change of geometry.
  std::string ImagePath(const std::string& deviceName, int part = 1) const;
  // One line per new file opened for a change of geometry, e.g. "Image_Reference: geometry
  // changed (spacing 0.08 0.08 1 -> 0.1 0.1 1 mm) after 55 frames; recording it to
  // rec_Image_Reference_2.igs.mha".
  const std::vector<std::string>& notes() const { return notes_; }
  // The files written so far and their frames: the tracking file first, then the image files
  // closed at a change of geometry, then each image device's current one.
  std::vector<RecordedFile> Files() const;

 private:
  struct ImageStream {
    std::unique_ptr<SequenceAppender> file;
    ImageGeometry geometry;
    int part = 0;
  };

  void AppendPending();
  void RecordImage(const ImageMessage& image);
  void StartImageFile(const std::string& deviceName, const ImageGeometry& geometry,
                      ImageStream* stream);
  SequenceFrame& FrameAt(double timestamp_s);

  std::string path_;
  SequenceAppenderOptions options_;
  SequenceAppender tracking_;
  std::optional<SequenceFrame> pending_;
  std::vector<SequenceField> pendingMetadata_;  // of pending_, left out if they cannot be written
  std::map<std::string, ImageStream> images_;
  std::vector<RecordedFile> closedImageFiles_;
  std::vector<std::string> notes_;
  std::uint64_t recorded_ = 0;
  std::uint64_t skipped_ = 0;
  std::uint64_t skippedFields_ = 0;
};

}  // namespace emtrust
