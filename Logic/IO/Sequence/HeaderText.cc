#include "IO/Sequence/HeaderText.h"

#include <cctype>
#include <charconv>

#include "Core/Geometry/InputError.h"

namespace emtrust::sequence_internal {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Whether `line` (without "\n") ends the header.
bool EndsHeader(std::string_view line, SequenceFormat format) {
  if (format == SequenceFormat::kNrrd) return Trim(line).empty();
  const std::size_t equals = line.find('=');
  return equals != std::string_view::npos && Trim(line.substr(0, equals)) == "ElementDataFile";
}

}  // namespace

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsBlank(text.back())) text.remove_suffix(1);
  return text;
}

bool StartsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

bool EndsWith(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

void SplitWords(std::string_view text, std::vector<std::string_view>* words) {
  words->clear();
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsBlank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !IsBlank(text[i])) ++i;
    if (i > start) words->push_back(text.substr(start, i - start));
  }
}

bool ParseDouble(std::string_view text, double* value) {
  // std::from_chars takes a '-' but no '+'; MetaIO writers may put either.
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return false;
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

bool ParseCount(std::string_view text, std::uint64_t* value) {
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front()))) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

bool ParseInteger(std::string_view text, std::int64_t* value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

bool ParseNumbers(std::string_view text, std::size_t count, double* values, std::string* problem) {
  std::size_t found = 0;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && IsBlank(text[i])) ++i;
    if (i == text.size()) break;
    const std::size_t start = i;
    while (i < text.size() && !IsBlank(text[i])) ++i;
    const std::string_view word = text.substr(start, i - start);
    if (found < count && !ParseDouble(word, &values[found])) {
      *problem = Quoted(word) + " as number " + std::to_string(found + 1);
      return false;
    }
    ++found;
  }
  if (found == count) return true;
  *problem = std::to_string(found) + (found == 1 ? " number" : " numbers");
  return false;
}

void AppendDouble(std::string* out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->append(buffer, result.ptr);
}

void AppendNumbers(std::string* out, const double* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out->push_back(' ');
    AppendDouble(out, values[i]);
  }
}

std::string Printable(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  std::string shown;
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    shown.push_back(std::isprint(c) ? static_cast<char>(c) : '?');
  }
  if (text.size() > kMaxShown) shown.append("...");
  return shown;
}

std::string Quoted(std::string_view text) { return "'" + Printable(text) + "'"; }

void ThrowAtLine(std::string_view source, std::size_t line, std::string_view key,
                 std::string_view expected, std::string_view got) {
  std::string where = "line " + std::to_string(line);
  if (!key.empty()) where.append(": ").append(Printable(key));
  throw InputError(source, where, expected, got);
}

bool LineCursor::Next(std::string_view* line) {
  if (offset_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', offset_);
  if (end == std::string_view::npos) end = text_.size();
  *line = text_.substr(offset_, end - offset_);
  offset_ = end + 1;
  ++lineNumber_;
  return true;
}

std::optional<std::size_t> FindHeaderEnd(std::string_view bytes, SequenceFormat format,
                                         std::size_t* scanned, bool atEnd) {
  std::size_t start = *scanned;
  // The NRRD magic line is never the blank line that ends the header.
  if (format == SequenceFormat::kNrrd && start == 0) {
    const std::size_t end = bytes.find('\n');
    if (end == std::string_view::npos) return atEnd ? std::optional(bytes.size()) : std::nullopt;
    start = end + 1;
  }
  while (start < bytes.size()) {
    const std::size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) {
      *scanned = start;
      if (!atEnd) return std::nullopt;
      if (EndsHeader(bytes.substr(start), format)) return bytes.size();
      break;
    }
    if (EndsHeader(bytes.substr(start, end - start), format)) return end + 1;
    start = end + 1;
  }
  *scanned = bytes.size();
  if (atEnd && format == SequenceFormat::kNrrd) return bytes.size();
  return std::nullopt;
}

}  // namespace emtrust::sequence_internal
