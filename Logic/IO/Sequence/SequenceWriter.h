#pragma once

#include <string>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceFormat.h"

namespace emtrust {

struct SequenceWriteOptions {
  // Compress the pixels: a zlib stream in .igs.mha (CompressedData = True), gzip in .igs.nrrd
  // (encoding: gz). B-mode frames shrink about tenfold; writing takes longer.
  bool compress = false;
};

// Writes `sequence` as PLUS writes it, in the format that the extension of `path` names (.mha,
// .nrrd), with the pixel data in the same file: the header fields in PLUS's order, then the
// frame fields (sorted by name, as PLUS's std::map keeps them, the image status last), then
// ElementDataFile = LOCAL (NRRD: a blank line) and the data. Header fields that PLUS always
// writes are filled in when missing (MetaIO: AnatomicalOrientation = RAI, CenterOfRotation =
// 0 0 0, UltrasoundImageOrientation = MFA; NRRD: ultrasound image orientation). Numbers are
// written in the shortest form that reads back bit for bit. The file appears under `path` only
// once complete (written under a temporary name, then renamed).
// Throws std::invalid_argument when the sequence cannot be written so that ReadSequence gives it
// back (bad field names, a valid pose with NaN, ...), std::runtime_error on I/O failure.
void WriteSequence(const std::string& path, const Sequence& sequence,
                   const SequenceWriteOptions& options = {});

// The bytes WriteSequence writes.
std::string FormatSequence(const Sequence& sequence, SequenceFormat format,
                           const SequenceWriteOptions& options = {});

}  // namespace emtrust
