#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace emtrust {

// OpenIGTLink device names are at most 20 characters on the wire (PLUS truncates there).
constexpr std::size_t kMaxWireNameLength = 20;

// A PLUS transform name, "AToB": maps points from frame `from` to frame `to`. Frame names are
// capitalised words (PLUS's rule), which is what makes "To" findable: in "ToolToTracker" only the
// second "To" both follows a non-empty name and precedes a capital letter.
struct TransformName {
  std::string from;
  std::string to;

  // Parses "AToB"; throws InputError (naming the text) when no unique split exists.
  static TransformName Parse(std::string_view text);
  // Parses "AToB" without throwing; false when the text is not a valid name.
  static bool TryParse(std::string_view text, TransformName* name);

  std::string ToString() const { return from + "To" + to; }
  TransformName Inverse() const { return {to, from}; }
  bool operator==(const TransformName& other) const { return from == other.from && to == other.to; }
  bool operator!=(const TransformName& other) const { return !(*this == other); }
};

// True when `name` fits an OpenIGTLink device name field.
inline bool FitsOnWire(std::string_view name) {
  return !name.empty() && name.size() <= kMaxWireNameLength;
}

// Throws InputError naming `source` when `name` is empty or longer than 20 characters.
void RequireWireName(std::string_view name, std::string_view source);

}  // namespace emtrust
