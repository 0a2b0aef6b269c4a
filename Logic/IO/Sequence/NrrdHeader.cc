#include "IO/Sequence/NrrdHeader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_set>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/HeaderText.h"

namespace emtrust::sequence_internal {
namespace {

// NRRD fields this reader interprets.
enum Field {
  kDimension,
  kType,
  kEncoding,
  kEndian,
  kSizes,
  kKinds,
  kSpaceDimension,
  kSpace,
  kSpaceDirections,
  kSpaceOrigin,
  kDataFile,
  kByteSkip,
  kLineSkip,
  kFieldCount
};

struct FieldName {
  std::string_view name;
  std::optional<Field> field;  // nullopt: descriptive only, ignored
};

constexpr std::array<FieldName, 21> kFieldNames{{
    {"dimension", kDimension},
    {"type", kType},
    {"encoding", kEncoding},
    {"endian", kEndian},
    {"sizes", kSizes},
    {"kinds", kKinds},
    {"space dimension", kSpaceDimension},
    {"space", kSpace},
    {"space directions", kSpaceDirections},
    {"space origin", kSpaceOrigin},
    {"data file", kDataFile},
    {"datafile", kDataFile},
    {"byte skip", kByteSkip},
    {"line skip", kLineSkip},
    {"content", std::nullopt},
    {"labels", std::nullopt},
    {"units", std::nullopt},
    {"space units", std::nullopt},
    {"centers", std::nullopt},
    {"centerings", std::nullopt},
    {"measurement frame", std::nullopt},
}};

struct TypeName {
  std::string_view name;
  ElementType type;
};

// The writer uses the first name of each type.
constexpr std::array<TypeName, 28> kTypeNames{{
    {"uint8", ElementType::kUInt8},
    {"uchar", ElementType::kUInt8},
    {"unsigned char", ElementType::kUInt8},
    {"uint8_t", ElementType::kUInt8},
    {"int8", ElementType::kInt8},
    {"signed char", ElementType::kInt8},
    {"int8_t", ElementType::kInt8},
    {"uint16", ElementType::kUInt16},
    {"ushort", ElementType::kUInt16},
    {"unsigned short", ElementType::kUInt16},
    {"unsigned short int", ElementType::kUInt16},
    {"uint16_t", ElementType::kUInt16},
    {"int16", ElementType::kInt16},
    {"short", ElementType::kInt16},
    {"short int", ElementType::kInt16},
    {"signed short", ElementType::kInt16},
    {"signed short int", ElementType::kInt16},
    {"int16_t", ElementType::kInt16},
    {"uint32", ElementType::kUInt32},
    {"uint", ElementType::kUInt32},
    {"unsigned int", ElementType::kUInt32},
    {"uint32_t", ElementType::kUInt32},
    {"int32", ElementType::kInt32},
    {"int", ElementType::kInt32},
    {"signed int", ElementType::kInt32},
    {"int32_t", ElementType::kInt32},
    {"float", ElementType::kFloat32},
    {"double", ElementType::kFloat64},
}};

// PLUS spells these two header fields differently in NRRD; the sequence keeps MetaIO's names.
constexpr std::array<std::pair<std::string_view, std::string_view>, 2> kRenamed{{
    {"ultrasound image orientation", "UltrasoundImageOrientation"},
    {"ultrasound image type", "UltrasoundImageType"},
}};

constexpr std::array<std::string_view, 9> kSpaces3d{"right-anterior-superior",
                                                    "RAS",
                                                    "left-anterior-superior",
                                                    "LAS",
                                                    "left-posterior-superior",
                                                    "LPS",
                                                    "scanner-xyz",
                                                    "3D-right-handed",
                                                    "3D-left-handed"};

struct Found {
  std::string_view key;
  std::string_view value;
  std::size_t line = 0;
};

bool IsSpatialKind(std::string_view kind) { return kind == "domain" || kind == "space"; }
bool IsFrameKind(std::string_view kind) { return kind == "list" || kind == "time"; }
bool IsComponentKind(std::string_view kind) {
  static constexpr std::array<std::string_view, 8> kKinds{"vector",   "RGB-color", "RGBA-color",
                                                          "3-color",  "4-color",   "2-vector",
                                                          "3-vector", "4-vector"};
  return std::find(kKinds.begin(), kKinds.end(), kind) != kKinds.end();
}

class NrrdHeaderParser {
 public:
  explicit NrrdHeaderParser(std::string_view source) : source_(source) {}
  SequenceHeader Parse(std::string_view text);

 private:
  void ParseLine(std::string_view line, std::size_t number);
  void AddKeyValue(std::string_view key, std::string_view value, std::size_t number);
  void AddField(std::string_view key, std::string_view value, std::size_t number);
  void ParseSizes();
  void ParseType();
  void ParseEncoding();
  void ParseSpace();
  void ParseDataFile();
  std::size_t SpaceDimension() const;
  Eigen::Vector3d ParseSpaceVector(const Found& found, std::string_view text,
                                   std::size_t dimension) const;
  const Found& Require(Field field, std::string_view name) const;
  [[noreturn]] void Fail(const Found& found, std::string_view expected) const {
    ThrowAtLine(source_, found.line, found.key, expected, Quoted(found.value));
  }

  std::string_view source_;
  SequenceHeader header_;
  std::array<Found, kFieldCount> fields_{};
  std::unordered_set<std::string> headerNames_;
  std::size_t dimension_ = 0;
  bool hasComponentAxis_ = false;
  bool blankLineSeen_ = false;
};

SequenceHeader NrrdHeaderParser::Parse(std::string_view text) {
  header_.format = SequenceFormat::kNrrd;
  header_.sizesField = "sizes";
  LineCursor cursor(text);
  std::string_view line;
  if (!cursor.Next(&line) || line.size() != 8 || !StartsWith(line, "NRRD000") || line[7] < '1' ||
      line[7] > '5') {
    ThrowAtLine(source_, 1, "", "the NRRD magic line NRRD0001..NRRD0005", Quoted(line));
  }
  while (cursor.Next(&line)) {
    if (Trim(line).empty()) {
      blankLineSeen_ = true;
      break;
    }
    ParseLine(line, cursor.lineNumber());
  }
  ParseSizes();
  ParseType();
  CheckImageSize(header_, source_, fields_[kSizes].line);
  ParseEncoding();
  ParseSpace();
  ParseDataFile();
  return std::move(header_);
}

void NrrdHeaderParser::ParseLine(std::string_view line, std::size_t number) {
  if (line.front() == '#') return;
  // As in teem: a line holding ":=" is a key/value pair, otherwise "field: description".
  const std::size_t pair = line.find(":=");
  if (pair != std::string_view::npos) {
    return AddKeyValue(Trim(line.substr(0, pair)), Trim(line.substr(pair + 2)), number);
  }
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) {
    ThrowAtLine(source_, number, "", "'field: description' or 'key:=value'", Quoted(line));
  }
  AddField(Trim(line.substr(0, colon)), Trim(line.substr(colon + 1)), number);
}

void NrrdHeaderParser::AddKeyValue(std::string_view key, std::string_view value,
                                   std::size_t number) {
  if (!IsValidFieldName(key, SequenceFormat::kNrrd) ||
      (IsLayoutFieldName(key) && !StartsWith(key, "Seq_Frame"))) {
    ThrowAtLine(source_, number, "", "a key of printable characters, not a MetaIO layout name",
                Quoted(key));
  }
  FrameFieldText frameField{0, key, {}, value, number};
  if (SplitFrameFieldKey(key, source_, number, &frameField.frame, &frameField.name)) {
    header_.frameFields.push_back(frameField);
    return;
  }
  std::string name(key);
  for (const auto& [nrrdName, metaName] : kRenamed) {
    if (key == nrrdName) name = metaName;
  }
  if (!headerNames_.insert(name).second) {
    ThrowAtLine(source_, number, key, "one key of this name", "a second one");
  }
  header_.headerFields.push_back({std::move(name), std::string(value)});
}

void NrrdHeaderParser::AddField(std::string_view key, std::string_view value, std::size_t number) {
  const auto entry = std::find_if(kFieldNames.begin(), kFieldNames.end(),
                                  [&](const FieldName& known) { return known.name == key; });
  if (entry == kFieldNames.end()) {
    ThrowAtLine(source_, number, "", "a NRRD field this reader knows (dimension, type, sizes, ...)",
                Quoted(key));
  }
  if (!entry->field) return;
  Found& found = fields_[*entry->field];
  if (found.line != 0) {
    ThrowAtLine(source_, number, key,
                "one such field (also on line " + std::to_string(found.line) + ")", "a second one");
  }
  found = {key, value, number};
}

const Found& NrrdHeaderParser::Require(Field field, std::string_view name) const {
  const Found& found = fields_[field];
  if (found.line == 0) {
    throw InputError(source_, name, "a '" + std::string(name) + ":' field in the header", "none");
  }
  return found;
}

void NrrdHeaderParser::ParseSizes() {
  const Found& dimension = Require(kDimension, "dimension");
  if (dimension.value != "3" && dimension.value != "4") {
    Fail(dimension, "3 (width height frames) or 4 (components width height frames)");
  }
  dimension_ = dimension.value == "3" ? 3 : 4;
  hasComponentAxis_ = dimension_ == 4;
  std::vector<std::string_view> words;
  const Found& kinds = Require(kKinds, "kinds");
  SplitWords(kinds.value, &words);
  const std::size_t first = hasComponentAxis_ ? 1 : 0;
  if (words.size() != dimension_ || (hasComponentAxis_ && !IsComponentKind(words[0])) ||
      !IsSpatialKind(words[first]) || !IsSpatialKind(words[first + 1]) ||
      !IsFrameKind(words[first + 2])) {
    Fail(kinds, hasComponentAxis_ ? "vector domain domain list" : "domain domain list");
  }
  const Found& sizes = Require(kSizes, "sizes");
  SplitWords(sizes.value, &words);
  std::uint64_t values[4] = {1, 1, 1, 1};
  bool ok = words.size() == dimension_;
  for (std::size_t i = 0; ok && i < dimension_; ++i) {
    ok = ParseCount(words[i], &values[i]) && values[i] <= std::numeric_limits<std::size_t>::max();
  }
  if (!ok || (hasComponentAxis_ && values[0] == 0)) {
    Fail(sizes, std::to_string(dimension_) + " non-negative integers (positive components)");
  }
  header_.geometry.components = hasComponentAxis_ ? values[0] : 1;
  header_.geometry.width = values[first];
  header_.geometry.height = values[first + 1];
  header_.frameCount = values[first + 2];
}

void NrrdHeaderParser::ParseType() {
  const Found& type = Require(kType, "type");
  const auto entry = std::find_if(kTypeNames.begin(), kTypeNames.end(),
                                  [&](const TypeName& known) { return known.name == type.value; });
  if (entry == kTypeNames.end()) {
    Fail(type, "uint8, int8, uint16, int16, uint32, int32, float or double");
  }
  header_.geometry.elementType = entry->type;
}

void NrrdHeaderParser::ParseEncoding() {
  const Found& encoding = Require(kEncoding, "encoding");
  if (encoding.value == "gz" || encoding.value == "gzip") {
    header_.encoding = PixelEncoding::kDeflate;
  } else if (encoding.value != "raw") {
    Fail(encoding, "raw, gz or gzip (other encodings are not supported)");
  }
  const Found& endian = fields_[kEndian];
  const bool needsEndian =
      header_.geometry.HasPixels() && ElementSize(header_.geometry.elementType) > 1;
  if (endian.line == 0 && needsEndian) Require(kEndian, "endian");
  if (endian.line != 0 && endian.value != "little") {
    Fail(endian, endian.value == "big" ? "little (big-endian data is not supported)" : "little");
  }
  for (const Field skip : {kByteSkip, kLineSkip}) {
    if (fields_[skip].line != 0 && fields_[skip].value != "0") {
      Fail(fields_[skip], "0 (skipping into the data is not supported)");
    }
  }
}

std::size_t NrrdHeaderParser::SpaceDimension() const {
  const Found& spaceDimension = fields_[kSpaceDimension];
  const Found& space = fields_[kSpace];
  if (spaceDimension.line != 0 && space.line != 0) {
    Fail(space, "either 'space' or 'space dimension', not both");
  }
  if (space.line != 0) {
    if (std::find(kSpaces3d.begin(), kSpaces3d.end(), space.value) == kSpaces3d.end()) {
      Fail(space, "a 3D space (RAS, LPS, scanner-xyz, ...)");
    }
    return 3;
  }
  if (spaceDimension.line == 0) return 0;
  if (spaceDimension.value != "2" && spaceDimension.value != "3") Fail(spaceDimension, "2 or 3");
  return spaceDimension.value == "2" ? 2 : 3;
}

Eigen::Vector3d NrrdHeaderParser::ParseSpaceVector(const Found& found, std::string_view text,
                                                   std::size_t dimension) const {
  const std::string expected = "(" + std::string(dimension == 2 ? "x,y" : "x,y,z") + ")";
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') Fail(found, expected);
  std::string inner(text.substr(1, text.size() - 2));
  std::replace(inner.begin(), inner.end(), ',', ' ');
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  std::string problem;
  if (!ParseNumbers(inner, dimension, vector.data(), &problem) || !vector.allFinite()) {
    Fail(found, expected + " with finite numbers");
  }
  return vector;
}

void NrrdHeaderParser::ParseSpace() {
  const std::size_t dimension = SpaceDimension();
  const Found& directions = fields_[kSpaceDirections];
  const Found& origin = fields_[kSpaceOrigin];
  if (dimension == 0) {
    if (directions.line != 0) Fail(directions, "a 'space dimension' field before it");
    if (origin.line != 0) Fail(origin, "a 'space dimension' field before it");
    return;
  }
  ImageGeometry& geometry = header_.geometry;
  if (origin.line != 0) geometry.origin = ParseSpaceVector(origin, origin.value, dimension);
  if (directions.line == 0) return;
  std::vector<std::string_view> words;
  SplitWords(directions.value, &words);
  const std::size_t first = hasComponentAxis_ ? 1 : 0;
  if (words.size() != dimension_ || (hasComponentAxis_ && words[0] != "none") ||
      words[first + 2] != "none") {
    Fail(directions, "a vector for each image axis and none for the frame (and component) axis");
  }
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const Eigen::Vector3d vector = ParseSpaceVector(directions, words[first + axis], dimension);
    const double length = vector.norm();
    if (!(length > 0.0 && std::isfinite(length))) {
      Fail(directions, "non-zero axis vectors of finite length");
    }
    geometry.spacing[axis] = length;
    geometry.direction.col(axis) = vector / length;
  }
}

void NrrdHeaderParser::ParseDataFile() {
  const Found& found = fields_[kDataFile];
  if (found.line == 0) {
    if (!blankLineSeen_ && header_.geometry.HasPixels()) {
      throw InputError(source_, "header", "a blank line between header and data",
                       "the end of the file (truncated?)");
    }
    return;
  }
  if (found.value.empty() || StartsWith(found.value, "LIST") ||
      found.value.find(' ') != std::string_view::npos) {
    Fail(found, "the name of one data file (file lists and patterns are not supported)");
  }
  header_.dataFile = std::string(found.value);
}

std::string_view NrrdTypeName(ElementType type) {
  for (const TypeName& entry : kTypeNames) {
    if (entry.type == type) return entry.name;
  }
  return "uint8";
}

// "(a,b)" or "(a,b,c)"
std::string SpaceVector(const Eigen::Vector3d& vector, std::size_t dimension) {
  std::string text = "(";
  for (std::size_t i = 0; i < dimension; ++i) {
    if (i > 0) text.push_back(',');
    AppendDouble(&text, vector[i]);
  }
  text.push_back(')');
  return text;
}

std::string SpaceLines(const ImageGeometry& geometry) {
  // PLUS writes a 2D space for 2D frames; a third coordinate is written only when needed.
  const bool flat = geometry.direction(2, 0) == 0.0 && geometry.direction(2, 1) == 0.0 &&
                    geometry.origin.z() == 0.0;
  const std::size_t dimension = flat ? 2 : 3;
  std::string text = "space dimension: " + std::to_string(dimension) + "\nspace directions: ";
  if (geometry.components != 1) text += "none ";
  for (int axis = 0; axis < 2; ++axis) {
    text += SpaceVector(geometry.spacing[axis] * geometry.direction.col(axis), dimension) + " ";
  }
  text += "none\nspace origin: " + SpaceVector(geometry.origin, dimension) + "\n";
  return text;
}

void CheckNrrdHeaderFields(const std::vector<SequenceField>& headerFields) {
  CheckWritableHeaderFields(headerFields, SequenceFormat::kNrrd);
  for (const SequenceField& field : headerFields) {
    for (const auto& [nrrdName, metaName] : kRenamed) {
      if (field.name == nrrdName) {
        throw std::invalid_argument("header field '" + field.name + "': use its MetaIO name " +
                                    std::string(metaName));
      }
    }
  }
}

}  // namespace

SequenceHeader ParseNrrdHeader(std::string_view text, std::string_view source) {
  return NrrdHeaderParser(source).Parse(text);
}

std::string FormatNrrdHeaderStart(const ImageGeometry& geometry,
                                  const std::vector<SequenceField>& headerFields,
                                  std::size_t frameCount, bool gzip) {
  CheckNrrdHeaderFields(headerFields);
  const bool vector = geometry.components != 1;
  std::string text =
      "NRRD0004\n# Complete NRRD file format specification at:\n"
      "# http://teem.sourceforge.net/nrrd/format.html\n";
  text += vector ? "dimension: 4\n" : "dimension: 3\n";
  text += gzip ? "encoding: gz\n" : "encoding: raw\n";
  text += "endian: little\n";
  text +=
      vector ? "kinds: vector domain domain list\nsizes: " : "kinds: domain domain list\nsizes: ";
  if (vector) text += std::to_string(geometry.components) + " ";
  text += std::to_string(geometry.width) + " " + std::to_string(geometry.height) + " " +
          std::to_string(frameCount) + "\n";
  text += SpaceLines(geometry);
  text += "type: " + std::string(NrrdTypeName(geometry.elementType)) + "\n";
  const std::string* orientation = FindField(headerFields, "UltrasoundImageOrientation");
  text +=
      "ultrasound image orientation:=" + (orientation ? *orientation : std::string("MFA")) + "\n";
  if (const std::string* type = FindField(headerFields, "UltrasoundImageType")) {
    text += "ultrasound image type:=" + *type + "\n";
  }
  for (const SequenceField& field : headerFields) {
    if (field.name == "UltrasoundImageOrientation" || field.name == "UltrasoundImageType") continue;
    text += field.name + ":=" + field.value + "\n";
  }
  return text;
}

}  // namespace emtrust::sequence_internal
