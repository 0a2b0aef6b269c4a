#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceHeader.h"

// The MetaIO text header of an .igs.mha file: "Name = Value" lines, the last of which is
// "ElementDataFile = LOCAL" (data follows) or names a separate data file.
namespace emtrust::sequence_internal {

// Parses `text`, which ends with the ElementDataFile line. Throws InputError naming `source`,
// the line and field, and what was expected.
SequenceHeader ParseMetaHeader(std::string_view text, std::string_view source);

// How a written file stores its pixels.
struct MetaDataLayout {
  bool compressed = false;
  std::uint64_t compressedSize = 0;  // bytes of the zlib stream, when compressed
  std::string dataFile = "LOCAL";    // or the name of a separate data file beside the header
};

// The header lines before the frame fields, in the order PLUS writes them, for `frameCount`
// frames. Throws std::invalid_argument when a header field cannot be written.
std::string FormatMetaHeaderStart(const ImageGeometry& geometry,
                                  const std::vector<SequenceField>& headerFields,
                                  std::size_t frameCount, const MetaDataLayout& layout);

// The line that ends the header, "ElementDataFile = ...".
std::string FormatMetaHeaderEnd(const MetaDataLayout& layout);

}  // namespace emtrust::sequence_internal
