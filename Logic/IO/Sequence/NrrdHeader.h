#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceHeader.h"

// The NRRD text header of an .igs.nrrd file: the magic line, "field: description" lines,
// "key:=value" pairs (PLUS's frame fields among them) and a blank line before attached data.
namespace emtrust::sequence_internal {

// Parses `text`, which ends with the blank line (or at the end of a detached header). Throws
// InputError naming `source`, the line and field, and what was expected.
SequenceHeader ParseNrrdHeader(std::string_view text, std::string_view source);

// The header lines before the frame fields, in the order PLUS writes them, for `frameCount`
// frames, gzip-encoded or raw. Throws std::invalid_argument when a header field cannot be
// written. Header fields become "key:=value" pairs; UltrasoundImageOrientation and
// UltrasoundImageType get PLUS's NRRD names ("ultrasound image orientation").
std::string FormatNrrdHeaderStart(const ImageGeometry& geometry,
                                  const std::vector<SequenceField>& headerFields,
                                  std::size_t frameCount, bool gzip);

}  // namespace emtrust::sequence_internal
