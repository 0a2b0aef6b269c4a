#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace emtrust {

// 4x4 matrices as PLUS writes them in text (configuration Matrix attributes, sequence-file
// transform fields): 16 numbers, row-major, separated by white space.

// False unless `text` holds exactly 16 numbers (NaN and Inf are accepted here: whether a
// non-finite matrix is an error depends on the caller, e.g. on the transform's status).
bool ParseMatrix16(std::string_view text, Eigen::Matrix4d* matrix);

// Row-major, one space between numbers, each with round-trip precision.
std::string FormatMatrix16(const Eigen::Matrix4d& matrix);

// Shortest text that reads back as the same double ("0.1", "1e-05", "3").
std::string FormatNumber(double value);

// Parses a whole string as one number (leading/trailing white space allowed).
bool ParseNumber(std::string_view text, double* value);

}  // namespace emtrust
