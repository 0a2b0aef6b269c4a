#include "Core/Geometry/InputError.h"

namespace emtrust {
namespace {

std::string Compose(std::string_view source, std::string_view field, std::string_view expected,
                    std::string_view got) {
  std::string message(source);
  if (!field.empty()) message.append(": ").append(field);
  message.append(": expected ").append(expected);
  if (!got.empty()) message.append(", got ").append(got);
  return message;
}

}  // namespace

InputError::InputError(std::string_view source, std::string_view field, std::string_view expected,
                       std::string_view got)
    : std::runtime_error(Compose(source, field, expected, got)) {}

}  // namespace emtrust
