#pragma once

#include <string>
#include <vector>

namespace emtrust::html {

// Text as HTML shows it: & < > " ' escaped.
std::string Escape(const std::string& text);

// Numbers as the report prints them; "–" for NaN (not defined, or not in the summary).
std::string Fixed(double value, int decimals = 2);  // 11.34
std::string Percent(double share);                  // 0.7375 → "73.8 %"
std::string Integer(double count);                  // 1234
std::string Criterion(double criterion_mm);         // 2.5, 5, 7.5, 10

// Table rows of cells that are HTML already; the first cell of a data row is its label.
std::string HeaderRow(const std::vector<std::string>& cells);
std::string Row(const std::vector<std::string>& cells, const char* rowClass = nullptr);

}  // namespace emtrust::html
