#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceFormat.h"

namespace emtrust::sequence_internal {

// One per-frame field as found in a header, e.g. line 17 "Seq_Frame0003_ProbeToTrackerTransform
// = ..." is frame 3, name "ProbeToTrackerTransform". Views point into the header text.
struct FrameFieldText {
  std::size_t frame = 0;
  std::string_view key;   // "Seq_Frame0003_ProbeToTrackerTransform"
  std::string_view name;  // "ProbeToTrackerTransform"
  std::string_view value;
  std::size_t line = 0;
};

enum class PixelEncoding { kRaw, kDeflate };  // kDeflate: a zlib or gzip stream

// What a MetaIO or NRRD header says, in the same terms for both formats.
struct SequenceHeader {
  SequenceFormat format = SequenceFormat::kMetaImage;
  ImageGeometry geometry;
  std::size_t frameCount = 0;
  std::string sizesField;  // "DimSize" or "sizes", for messages about the data size
  PixelEncoding encoding = PixelEncoding::kRaw;
  std::optional<std::uint64_t> compressedSize;  // MetaIO CompressedDataSize
  std::string dataFile;                         // empty: the data follows the header
  std::vector<SequenceField> headerFields;
  std::vector<FrameFieldText> frameFields;
};

// The per-frame field holding PLUS's image status: "ImageStatus" in MetaIO, "Status" in NRRD.
std::string_view ImageStatusFieldName(SequenceFormat format);

// Whether `name` can be a field name in `format` and read back unchanged: non-empty, printable
// ASCII, no surrounding spaces, no separator ('=' in MetaIO, ":=" in NRRD). Reader and writer
// apply the same rule so that whatever one accepts the other does too.
bool IsValidFieldName(std::string_view name, SequenceFormat format);
// Values must not hold a line break or surrounding blanks (a reader trims them).
bool IsValidFieldValue(std::string_view value);

// MetaIO fields that the reader interprets and the writer derives from the geometry: a header
// field of the sequence may not carry one of these names.
bool IsLayoutFieldName(std::string_view name);

// Throws std::invalid_argument when the sequence's header fields cannot be written in `format`
// so that they read back unchanged (bad names or values, duplicates, layout field names).
void CheckWritableHeaderFields(const std::vector<SequenceField>& fields, SequenceFormat format);

// Splits "Seq_Frame0012_Name" into 12 and "Name". Returns false when `key` does not start with
// "Seq_Frame"; throws InputError when it does but the rest is not <digits>_<name>.
bool SplitFrameFieldKey(std::string_view key, std::string_view source, std::size_t line,
                        std::size_t* frame, std::string_view* name);

// Checks that width, height, components and frame count describe a payload whose size fits in
// memory arithmetic, and that tracker-only means both width and height 0. `sizesLine` is where
// the sizes were read. Throws InputError.
void CheckImageSize(const SequenceHeader& header, std::string_view source, std::size_t sizesLine);

}  // namespace emtrust::sequence_internal
