#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace emtrust::cli {

// A CSV file with a header row (RFC 4180 quoting where a field needs it). Rows are built cell by
// cell and must have as many cells as the header.
class CsvWriter {
 public:
  // Throws InputError naming `path` when it cannot be created.
  CsvWriter(const std::string& path, std::vector<std::string> header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& Number(double value);  // round-trip precision; empty when not finite
  CsvWriter& Text(std::string_view value);
  CsvWriter& Empty(int count = 1);
  CsvWriter& Matrix(const Eigen::Matrix4d& matrix);  // 16 cells, row-major
  void EndRow();  // throws InputError when the row has the wrong number of cells
  void Close();   // flushes; throws InputError naming the file when writing failed

  // "<name>_m00" … "<name>_m33", row then column.
  static std::vector<std::string> MatrixColumns(const std::string& name);

 private:
  void Cell(std::string_view text);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_;
  std::size_t cellsInRow_ = 0;
  std::string row_;
};

}  // namespace emtrust::cli
