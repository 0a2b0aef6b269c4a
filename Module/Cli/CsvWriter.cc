#include "CsvWriter.h"

#include <cmath>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"

namespace emtrust::cli {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> header)
    : path_(path), file_(std::fopen(path.c_str(), "wb")), columns_(header.size()) {
  if (file_ == nullptr) throw InputError(path, "", "a writable CSV file", "cannot create it");
  for (const std::string& name : header) Text(name);
  EndRow();
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::Cell(std::string_view text) {
  if (cellsInRow_++ > 0) row_.push_back(',');
  row_.append(text);
}

CsvWriter& CsvWriter::Number(double value) {
  Cell(std::isfinite(value) ? FormatNumber(value) : std::string());
  return *this;
}

CsvWriter& CsvWriter::Text(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) {
    Cell(value);
    return *this;
  }
  std::string quoted = "\"";
  for (char c : value) {
    if (c == '"') quoted.push_back('"');
    quoted.push_back(c);
  }
  quoted.push_back('"');
  Cell(quoted);
  return *this;
}

CsvWriter& CsvWriter::Empty(int count) {
  for (int i = 0; i < count; ++i) Cell("");
  return *this;
}

CsvWriter& CsvWriter::Matrix(const Eigen::Matrix4d& matrix) {
  for (int i = 0; i < 16; ++i) Number(matrix(i / 4, i % 4));
  return *this;
}

void CsvWriter::EndRow() {
  if (cellsInRow_ != columns_) {
    throw InputError(path_, "row", std::to_string(columns_) + " cells",
                     std::to_string(cellsInRow_));
  }
  row_.push_back('\n');
  std::fwrite(row_.data(), 1, row_.size(), file_);
  row_.clear();
  cellsInRow_ = 0;
}

void CsvWriter::Close() {
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  std::fclose(file_);
  file_ = nullptr;
  if (failed) throw InputError(path_, "", "a writable CSV file", "write failed");
}

std::vector<std::string> CsvWriter::MatrixColumns(const std::string& name) {
  std::vector<std::string> columns;
  for (int i = 0; i < 16; ++i) {
    columns.push_back(name + "_m" + std::to_string(i / 4) + std::to_string(i % 4));
  }
  return columns;
}

}  // namespace emtrust::cli
