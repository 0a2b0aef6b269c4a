#include "IO/Sequence/MetaHeader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_set>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/HeaderText.h"

namespace emtrust::sequence_internal {
namespace {

// The MetaIO fields that describe the layout; the reader interprets them and the writer derives
// them, instead of keeping them as header fields.
enum Layout {
  kObjectType,
  kNDims,
  kDimSize,
  kElementType,
  kChannels,
  kBinaryData,
  kByteOrderMsb,
  kCompressedData,
  kCompressedDataSize,
  kSpacing,
  kOffset,
  kTransformMatrix,
  kKinds,
  kHeaderSize,
  kElementDataFile,
  kLayoutCount
};

struct LayoutName {
  std::string_view name;
  Layout field;
};

// MetaIO's synonyms included (ElementByteOrderMSB, Position, Origin, Rotation, Orientation).
constexpr std::array<LayoutName, 20> kLayoutNames{{
    {"ObjectType", kObjectType},
    {"NDims", kNDims},
    {"DimSize", kDimSize},
    {"ElementType", kElementType},
    {"ElementNumberOfChannels", kChannels},
    {"BinaryData", kBinaryData},
    {"BinaryDataByteOrderMSB", kByteOrderMsb},
    {"ElementByteOrderMSB", kByteOrderMsb},
    {"CompressedData", kCompressedData},
    {"CompressedDataSize", kCompressedDataSize},
    {"ElementSpacing", kSpacing},
    {"Offset", kOffset},
    {"Position", kOffset},
    {"Origin", kOffset},
    {"TransformMatrix", kTransformMatrix},
    {"Rotation", kTransformMatrix},
    {"Orientation", kTransformMatrix},
    {"Kinds", kKinds},
    {"HeaderSize", kHeaderSize},
    {"ElementDataFile", kElementDataFile},
}};

struct ElementTypeName {
  ElementType type;
  std::string_view name;
};

constexpr std::array<ElementTypeName, 8> kElementTypeNames{{
    {ElementType::kUInt8, "MET_UCHAR"},
    {ElementType::kInt8, "MET_CHAR"},
    {ElementType::kUInt16, "MET_USHORT"},
    {ElementType::kInt16, "MET_SHORT"},
    {ElementType::kUInt32, "MET_UINT"},
    {ElementType::kInt32, "MET_INT"},
    {ElementType::kFloat32, "MET_FLOAT"},
    {ElementType::kFloat64, "MET_DOUBLE"},
}};

constexpr std::string_view kElementTypeList =
    "MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_FLOAT or MET_DOUBLE";

std::optional<Layout> FindLayout(std::string_view key) {
  for (const LayoutName& entry : kLayoutNames) {
    if (entry.name == key) return entry.field;
  }
  return std::nullopt;
}

std::string_view MetaName(ElementType type) {
  for (const ElementTypeName& entry : kElementTypeNames) {
    if (entry.type == type) return entry.name;
  }
  return "MET_UCHAR";
}

// A layout field as found: its key (as spelled), value and line; line 0 when absent.
struct Found {
  std::string_view key;
  std::string_view value;
  std::size_t line = 0;
};

class MetaHeaderParser {
 public:
  explicit MetaHeaderParser(std::string_view source) : source_(source) {}
  SequenceHeader Parse(std::string_view text);

 private:
  void ParseLine(std::string_view line, std::size_t number);
  void AddHeaderField(std::string_view key, std::string_view value, std::size_t number);
  void ParseFormat();
  void ParseSizes();
  void ParseElementType();
  void ParsePlacement();
  void ParseDataFile();
  const Found& Require(Layout field, std::string_view name) const;
  bool ParseBool(Layout field, bool byDefault) const;
  void ParseVector(Layout field, std::size_t count, double* values) const;
  [[noreturn]] void Fail(const Found& found, std::string_view expected) const {
    ThrowAtLine(source_, found.line, found.key, expected, Quoted(found.value));
  }

  std::string_view source_;
  SequenceHeader header_;
  std::array<Found, kLayoutCount> layout_{};
  std::unordered_set<std::string_view> headerNames_;
};

SequenceHeader MetaHeaderParser::Parse(std::string_view text) {
  header_.format = SequenceFormat::kMetaImage;
  header_.sizesField = "DimSize";
  LineCursor cursor(text);
  std::string_view line;
  while (cursor.Next(&line)) ParseLine(line, cursor.lineNumber());
  Require(kElementDataFile, "ElementDataFile");
  ParseFormat();
  ParseSizes();
  ParseElementType();
  CheckImageSize(header_, source_, layout_[kDimSize].line);
  ParsePlacement();
  ParseDataFile();
  return std::move(header_);
}

void MetaHeaderParser::ParseLine(std::string_view line, std::size_t number) {
  if (Trim(line).empty()) return;
  const std::size_t equals = line.find('=');
  if (equals == std::string_view::npos) {
    ThrowAtLine(source_, number, "", "a 'Name = Value' field", Quoted(line));
  }
  const std::string_view key = Trim(line.substr(0, equals));
  const std::string_view value = Trim(line.substr(equals + 1));
  if (!IsValidFieldName(key, SequenceFormat::kMetaImage)) {
    ThrowAtLine(source_, number, "", "a field name of printable characters", Quoted(key));
  }
  FrameFieldText frameField{0, key, {}, value, number};
  if (SplitFrameFieldKey(key, source_, number, &frameField.frame, &frameField.name)) {
    header_.frameFields.push_back(frameField);
    return;
  }
  const std::optional<Layout> field = FindLayout(key);
  if (!field) return AddHeaderField(key, value, number);
  Found& found = layout_[*field];
  if (found.line != 0) {
    ThrowAtLine(
        source_, number, key,
        "one field for " + std::string(key) + " (also on line " + std::to_string(found.line) + ")",
        "a second one");
  }
  found = {key, value, number};
}

void MetaHeaderParser::AddHeaderField(std::string_view key, std::string_view value,
                                      std::size_t number) {
  if (!headerNames_.insert(key).second) {
    ThrowAtLine(source_, number, key, "one field of this name", "a second one");
  }
  header_.headerFields.push_back({std::string(key), std::string(value)});
}

const Found& MetaHeaderParser::Require(Layout field, std::string_view name) const {
  const Found& found = layout_[field];
  if (found.line == 0) {
    throw InputError(source_, name, "a " + std::string(name) + " field in the header", "none");
  }
  return found;
}

bool MetaHeaderParser::ParseBool(Layout field, bool byDefault) const {
  const Found& found = layout_[field];
  if (found.line == 0) return byDefault;
  if (EqualsIgnoringCase(found.value, "True")) return true;
  if (EqualsIgnoringCase(found.value, "False")) return false;
  Fail(found, "True or False");
}

void MetaHeaderParser::ParseFormat() {
  if (Require(kObjectType, "ObjectType").value != "Image") {
    Fail(layout_[kObjectType], "Image");
  }
  if (Require(kNDims, "NDims").value != "3") {
    Fail(layout_[kNDims], "3 (frame width, height and frame count)");
  }
  // PLUS assumes binary data when the field is missing, although MetaIO's default is text.
  if (!ParseBool(kBinaryData, true)) {
    Fail(layout_[kBinaryData], "True (text pixel data is not supported)");
  }
  header_.encoding =
      ParseBool(kCompressedData, false) ? PixelEncoding::kDeflate : PixelEncoding::kRaw;
  const Found& size = layout_[kCompressedDataSize];
  std::uint64_t bytes = 0;
  if (size.line != 0) {
    if (!ParseCount(size.value, &bytes)) Fail(size, "a number of bytes");
    header_.compressedSize = bytes;
  }
  const Found& headerSize = layout_[kHeaderSize];
  if (headerSize.line != 0 && headerSize.value != "0") {
    Fail(headerSize, "0 or no HeaderSize field (skipping a data file's header is not supported)");
  }
}

void MetaHeaderParser::ParseSizes() {
  const Found& dimSize = Require(kDimSize, "DimSize");
  std::vector<std::string_view> words;
  SplitWords(dimSize.value, &words);
  std::uint64_t sizes[3] = {0, 0, 0};
  if (words.size() != 3 || !ParseCount(words[0], &sizes[0]) || !ParseCount(words[1], &sizes[1]) ||
      !ParseCount(words[2], &sizes[2])) {
    Fail(dimSize, "3 non-negative integers: width, height, frame count");
  }
  for (const std::uint64_t size : sizes) {
    if (size > std::numeric_limits<std::size_t>::max()) Fail(dimSize, "sizes that fit in memory");
  }
  header_.geometry.width = sizes[0];
  header_.geometry.height = sizes[1];
  header_.frameCount = sizes[2];
  const Found& channels = layout_[kChannels];
  std::uint64_t components = 1;
  if (channels.line != 0 && (!ParseCount(channels.value, &components) || components == 0 ||
                             components > std::numeric_limits<std::size_t>::max())) {
    Fail(channels, "a positive number of components per pixel");
  }
  header_.geometry.components = components;
  const Found& kinds = layout_[kKinds];
  if (kinds.line == 0) return;
  SplitWords(kinds.value, &words);
  const auto spatial = [](std::string_view kind) {
    return EqualsIgnoringCase(kind, "domain") || EqualsIgnoringCase(kind, "space");
  };
  if (words.size() != 3 || !spatial(words[0]) || !spatial(words[1]) ||
      !(EqualsIgnoringCase(words[2], "list") || EqualsIgnoringCase(words[2], "time"))) {
    Fail(kinds, "domain domain list");
  }
}

void MetaHeaderParser::ParseElementType() {
  const Found& found = Require(kElementType, "ElementType");
  const bool hasPixels = header_.geometry.width > 0 || header_.geometry.height > 0;
  bool known = false;
  for (const ElementTypeName& entry : kElementTypeNames) {
    if (entry.name == found.value) {
      header_.geometry.elementType = entry.type;
      known = true;
    }
  }
  // PLUS writes tracker-only files with MET_OTHER: no pixels, so no type.
  if (!known && !(found.value == "MET_OTHER" && !hasPixels)) {
    Fail(found,
         std::string(kElementTypeList) + (hasPixels ? "" : " (or MET_OTHER without pixels)"));
  }
  const bool bigEndian = ParseBool(kByteOrderMsb, false);
  if (bigEndian && hasPixels && ElementSize(header_.geometry.elementType) > 1) {
    Fail(layout_[kByteOrderMsb],
         "False for elements wider than a byte (big-endian data is not "
         "supported)");
  }
}

void MetaHeaderParser::ParseVector(Layout field, std::size_t count, double* values) const {
  const Found& found = layout_[field];
  if (found.line == 0) return;
  std::string problem;
  if (!ParseNumbers(found.value, count, values, &problem)) {
    ThrowAtLine(source_, found.line, found.key, std::to_string(count) + " numbers", problem);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) Fail(found, std::to_string(count) + " finite numbers");
  }
}

void MetaHeaderParser::ParsePlacement() {
  ImageGeometry& geometry = header_.geometry;
  ParseVector(kSpacing, 3, geometry.spacing.data());
  ParseVector(kOffset, 3, geometry.origin.data());
  // MetaIO lists axis directions one after the other: numbers 3c..3c+2 are column c.
  ParseVector(kTransformMatrix, 9, geometry.direction.data());
}

void MetaHeaderParser::ParseDataFile() {
  const Found& found = layout_[kElementDataFile];
  if (EqualsIgnoringCase(found.value, "LOCAL")) return;
  if (found.value.empty() || EqualsIgnoringCase(found.value, "LIST") ||
      found.value.find('%') != std::string_view::npos) {
    Fail(found, "LOCAL or the name of one data file (file lists and patterns are not supported)");
  }
  header_.dataFile = std::string(found.value);
}

std::string Line(std::string_view key, std::string_view value) {
  std::string line(key);
  line.append(" = ").append(value).push_back('\n');
  return line;
}

std::string NumbersText(const double* values, std::size_t count) {
  std::string text;
  AppendNumbers(&text, values, count);
  return text;
}

// A header field's value, or the one PLUS writes when there is none.
std::string_view ValueOr(const std::vector<SequenceField>& fields, std::string_view name,
                         std::string_view byDefault) {
  const std::string* value = FindField(fields, name);
  return value != nullptr ? std::string_view(*value) : byDefault;
}

}  // namespace

SequenceHeader ParseMetaHeader(std::string_view text, std::string_view source) {
  return MetaHeaderParser(source).Parse(text);
}

std::string FormatMetaHeaderStart(const ImageGeometry& geometry,
                                  const std::vector<SequenceField>& headerFields,
                                  std::size_t frameCount, const MetaDataLayout& layout) {
  CheckWritableHeaderFields(headerFields, SequenceFormat::kMetaImage);
  static constexpr std::array<std::string_view, 4> kPlaced{
      "AnatomicalOrientation", "CenterOfRotation", "UltrasoundImageOrientation",
      "UltrasoundImageType"};
  std::string text = "ObjectType = Image\nNDims = 3\n";
  text += Line("AnatomicalOrientation", ValueOr(headerFields, "AnatomicalOrientation", "RAI"));
  text += "BinaryData = True\nBinaryDataByteOrderMSB = False\n";
  text += Line("CenterOfRotation", ValueOr(headerFields, "CenterOfRotation", "0 0 0"));
  text += Line("CompressedData", layout.compressed ? "True" : "False");
  if (layout.compressed) text += Line("CompressedDataSize", std::to_string(layout.compressedSize));
  text += Line("DimSize", std::to_string(geometry.width) + " " + std::to_string(geometry.height) +
                              " " + std::to_string(frameCount));
  if (geometry.components != 1) {
    text += Line("ElementNumberOfChannels", std::to_string(geometry.components));
  }
  text += "Kinds = domain domain list\n";
  text += Line("ElementSpacing", NumbersText(geometry.spacing.data(), 3));
  text += Line("ElementType", MetaName(geometry.elementType));
  text += Line("Offset", NumbersText(geometry.origin.data(), 3));
  text += Line("TransformMatrix", NumbersText(geometry.direction.data(), 9));
  text += Line("UltrasoundImageOrientation",
               ValueOr(headerFields, "UltrasoundImageOrientation", "MFA"));
  if (const std::string* type = FindField(headerFields, "UltrasoundImageType")) {
    text += Line("UltrasoundImageType", *type);
  }
  for (const SequenceField& field : headerFields) {
    if (std::find(kPlaced.begin(), kPlaced.end(), field.name) == kPlaced.end()) {
      text += Line(field.name, field.value);
    }
  }
  return text;
}

std::string FormatMetaHeaderEnd(const MetaDataLayout& layout) {
  return Line("ElementDataFile", layout.dataFile);
}

}  // namespace emtrust::sequence_internal
