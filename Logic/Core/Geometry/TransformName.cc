#include "Core/Geometry/TransformName.h"

#include <cctype>

#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

bool IsCapitalisedWord(std::string_view text) {
  if (text.empty() || !std::isupper(static_cast<unsigned char>(text.front()))) return false;
  for (char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

}  // namespace

bool TransformName::TryParse(std::string_view text, TransformName* name) {
  std::size_t split = std::string_view::npos;
  for (std::size_t at = text.find("To", 1); at != std::string_view::npos;
       at = text.find("To", at + 1)) {
    if (!IsCapitalisedWord(text.substr(0, at)) || !IsCapitalisedWord(text.substr(at + 2))) {
      continue;
    }
    if (split != std::string_view::npos) return false;  // ambiguous, e.g. "AToBToC"
    split = at;
  }
  if (split == std::string_view::npos) return false;
  name->from = std::string(text.substr(0, split));
  name->to = std::string(text.substr(split + 2));
  return true;
}

TransformName TransformName::Parse(std::string_view text) {
  TransformName name;
  if (!TryParse(text, &name)) {
    throw InputError("transform name '" + std::string(text) +
                     "': expected FromToTo with capitalised frame names and exactly one "
                     "'To' between them (e.g. ProbeToTracker)");
  }
  return name;
}

void RequireWireName(std::string_view name, std::string_view source) {
  if (FitsOnWire(name)) return;
  throw InputError(source, "device name '" + std::string(name) + "'",
                   "1 to " + std::to_string(kMaxWireNameLength) + " characters",
                   std::to_string(name.size()) + " characters");
}

}  // namespace emtrust
