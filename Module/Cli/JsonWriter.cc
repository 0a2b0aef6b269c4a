#include "JsonWriter.h"

#include <cmath>
#include <cstdio>

#include "Core/Geometry/MatrixText.h"

namespace emtrust::cli {
namespace {

std::string JsonNumber(double value) { return std::isfinite(value) ? FormatNumber(value) : "null"; }

}  // namespace

std::string JsonQuoted(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      quoted.push_back('\\');
      quoted.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      quoted += escaped;
    } else {
      quoted.push_back(c);
    }
  }
  return quoted + "\"";
}

void JsonObject::Key(std::string_view key) {
  if (!body_.empty()) body_ += ", ";
  body_ += JsonQuoted(key) + ": ";
}

JsonObject& JsonObject::Object(std::string_view key, const JsonObject& value) {
  Key(key);
  body_ += value.str();
  return *this;
}

JsonObject& JsonObject::Number(std::string_view key, double value) {
  Key(key);
  body_ += JsonNumber(value);
  return *this;
}

JsonObject& JsonObject::Integer(std::string_view key, long long value) {
  Key(key);
  body_ += std::to_string(value);
  return *this;
}

JsonObject& JsonObject::String(std::string_view key, std::string_view value) {
  Key(key);
  body_ += JsonQuoted(value);
  return *this;
}

JsonObject& JsonObject::Boolean(std::string_view key, bool value) {
  Key(key);
  body_ += value ? "true" : "false";
  return *this;
}

JsonObject& JsonObject::Matrix(std::string_view key, const Eigen::Matrix4d& matrix) {
  Key(key);
  body_ += "[";
  for (int i = 0; i < 16; ++i) {
    if (i > 0) body_ += ", ";
    body_ += JsonNumber(matrix(i / 4, i % 4));
  }
  body_ += "]";
  return *this;
}

}  // namespace emtrust::cli
