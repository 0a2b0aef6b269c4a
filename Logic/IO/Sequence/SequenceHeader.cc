#include "IO/Sequence/SequenceHeader.h"

#include <array>
#include <cctype>
#include <limits>
#include <stdexcept>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/HeaderText.h"

namespace emtrust::sequence_internal {
namespace {

constexpr std::string_view kFramePrefix = "Seq_Frame";

// Multiplies without overflow beyond what a std::vector can hold; false otherwise.
bool MultiplyBounded(std::uint64_t a, std::uint64_t b, std::uint64_t* product) {
  constexpr std::uint64_t kMax =
      static_cast<std::uint64_t>(std::numeric_limits<std::ptrdiff_t>::max());
  return !__builtin_mul_overflow(a, b, product) && *product <= kMax;
}

}  // namespace

std::string_view ImageStatusFieldName(SequenceFormat format) {
  return format == SequenceFormat::kNrrd ? "Status" : "ImageStatus";
}

bool IsValidFieldName(std::string_view name, SequenceFormat format) {
  if (name.empty() || name.front() == ' ' || name.back() == ' ') return false;
  for (const char c : name) {
    if (c < 0x20 || c > 0x7e) return false;
  }
  const std::string_view separator = format == SequenceFormat::kNrrd ? ":=" : "=";
  return name.find(separator) == std::string_view::npos;
}

bool IsValidFieldValue(std::string_view value) {
  return value.find('\n') == std::string_view::npos && Trim(value) == value;
}

bool IsLayoutFieldName(std::string_view name) {
  static constexpr std::array<std::string_view, 20> kNames{"ObjectType",
                                                           "NDims",
                                                           "DimSize",
                                                           "ElementType",
                                                           "BinaryData",
                                                           "ElementNumberOfChannels",
                                                           "BinaryDataByteOrderMSB",
                                                           "ElementByteOrderMSB",
                                                           "CompressedData",
                                                           "CompressedDataSize",
                                                           "ElementSpacing",
                                                           "Offset",
                                                           "Position",
                                                           "Origin",
                                                           "TransformMatrix",
                                                           "Rotation",
                                                           "Orientation",
                                                           "Kinds",
                                                           "HeaderSize",
                                                           "ElementDataFile"};
  for (const std::string_view known : kNames) {
    if (name == known) return true;
  }
  return StartsWith(name, kFramePrefix);
}

void CheckWritableHeaderFields(const std::vector<SequenceField>& fields, SequenceFormat format) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const SequenceField& field = fields[i];
    if (!IsValidFieldName(field.name, format) || IsLayoutFieldName(field.name)) {
      throw std::invalid_argument("header field " + Quoted(field.name) +
                                  ": not a valid name for a custom header field");
    }
    if (!IsValidFieldValue(field.value)) {
      throw std::invalid_argument("header field " + field.name +
                                  ": value with a line break or surrounding blanks");
    }
    for (std::size_t other = 0; other < i; ++other) {
      if (fields[other].name == field.name) {
        throw std::invalid_argument("header field " + field.name + ": given twice");
      }
    }
  }
}

bool SplitFrameFieldKey(std::string_view key, std::string_view source, std::size_t line,
                        std::size_t* frame, std::string_view* name) {
  if (!StartsWith(key, kFramePrefix)) return false;
  std::string_view rest = key.substr(kFramePrefix.size());
  std::size_t digits = 0;
  while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
  std::uint64_t index = 0;
  // The name may not start with a blank: a writer could not give it back.
  if (digits == 0 || digits == rest.size() || rest[digits] != '_' || digits + 1 == rest.size() ||
      rest[digits + 1] == ' ' || !ParseCount(rest.substr(0, digits), &index) ||
      index > std::numeric_limits<std::size_t>::max()) {
    ThrowAtLine(source, line, key, "a frame field name Seq_Frame<index>_<name>", Quoted(key));
  }
  *frame = static_cast<std::size_t>(index);
  *name = rest.substr(digits + 1);
  return true;
}

void CheckImageSize(const SequenceHeader& header, std::string_view source, std::size_t sizesLine) {
  const ImageGeometry& geometry = header.geometry;
  if ((geometry.width == 0) != (geometry.height == 0)) {
    ThrowAtLine(source, sizesLine, header.sizesField,
                "width and height both 0 (tracker only) or both positive",
                std::to_string(geometry.width) + " x " + std::to_string(geometry.height));
  }
  std::uint64_t bytes = ElementSize(geometry.elementType);
  for (const std::uint64_t factor :
       {std::uint64_t{geometry.width}, std::uint64_t{geometry.height},
        std::uint64_t{geometry.components}, std::uint64_t{header.frameCount}}) {
    if (!MultiplyBounded(bytes, factor, &bytes)) {
      ThrowAtLine(source, sizesLine, header.sizesField,
                  "sizes whose product (the data size in bytes) fits in 63 bits",
                  std::to_string(geometry.width) + " x " + std::to_string(geometry.height) + " x " +
                      std::to_string(geometry.components) + " components x " +
                      std::to_string(header.frameCount) + " frames");
    }
  }
}

}  // namespace emtrust::sequence_internal
