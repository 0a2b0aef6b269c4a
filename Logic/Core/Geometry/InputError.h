#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace emtrust {

// Bad outside input (a file, a message, a matrix): the message names where it came from,
// which field was wrong and what was expected, so that a user can find and fix it.
class InputError : public std::runtime_error {
 public:
  // "source: field: expected <expected>, got <got>"
  InputError(std::string_view source, std::string_view field, std::string_view expected,
             std::string_view got);
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace emtrust
