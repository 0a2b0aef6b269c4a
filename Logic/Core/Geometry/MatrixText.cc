#include "Core/Geometry/MatrixText.h"

#include <cctype>
#include <charconv>

namespace emtrust {
namespace {

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Reads one number at `text[*at]`, skipping white space before it. std::from_chars: exact,
// locale-independent (a Qt host may set a locale with a decimal comma), and it accepts the
// "nan"/"inf" spellings that PLUS and VTK write. A leading '+' is allowed as strtod allows it.
bool NextNumber(std::string_view text, std::size_t* at, double* value) {
  while (*at < text.size() && IsSpace(text[*at])) ++*at;
  std::size_t end = *at;
  while (end < text.size() && !IsSpace(text[end])) ++end;
  std::size_t begin = *at;
  if (begin < end && text[begin] == '+') ++begin;
  if (begin == end) return false;
  const auto result = std::from_chars(text.data() + begin, text.data() + end, *value);
  *at = end;
  return result.ec == std::errc() && result.ptr == text.data() + end;
}

}  // namespace

bool ParseMatrix16(std::string_view text, Eigen::Matrix4d* matrix) {
  std::size_t at = 0;
  for (int i = 0; i < 16; ++i) {
    if (!NextNumber(text, &at, &(*matrix)(i / 4, i % 4))) return false;
  }
  while (at < text.size() && IsSpace(text[at])) ++at;
  return at == text.size();
}

bool ParseNumber(std::string_view text, double* value) {
  std::size_t at = 0;
  if (!NextNumber(text, &at, value)) return false;
  while (at < text.size() && IsSpace(text[at])) ++at;
  return at == text.size();
}

std::string FormatNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string FormatMatrix16(const Eigen::Matrix4d& matrix) {
  std::string text;
  text.reserve(16 * 12);
  for (int i = 0; i < 16; ++i) {
    if (i > 0) text.push_back(' ');
    text += FormatNumber(matrix(i / 4, i % 4));
  }
  return text;
}

}  // namespace emtrust
