#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace emtrust::cli {

// A one-line JSON object for `--json` summaries: keys in the order they are added, numbers with
// round-trip precision, non-finite numbers as null (JSON has no NaN).
class JsonObject {
 public:
  JsonObject& Number(std::string_view key, double value);
  JsonObject& Integer(std::string_view key, long long value);
  JsonObject& String(std::string_view key, std::string_view value);
  JsonObject& Boolean(std::string_view key, bool value);
  // A 4x4 matrix as 16 numbers, row-major.
  JsonObject& Matrix(std::string_view key, const Eigen::Matrix4d& matrix);
  JsonObject& Object(std::string_view key, const JsonObject& value);
  std::string str() const { return "{" + body_ + "}"; }

 private:
  void Key(std::string_view key);
  std::string body_;
};

// `text` as a JSON string literal, quotes included.
std::string JsonQuoted(std::string_view text);

}  // namespace emtrust::cli
