#include "Report/HtmlText.h"

#include <cmath>
#include <cstdio>

namespace emtrust::html {
namespace {

constexpr const char* kUndefined = "–";

std::string Printed(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return kUndefined;
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string Percent(double share) {
  return std::isfinite(share) ? Printed("%.1f %%", 100.0 * share) : kUndefined;
}

std::string Integer(double count) {
  return std::isfinite(count) ? Printed("%.0f", count) : kUndefined;
}

std::string Criterion(double criterion_mm) {
  return std::isfinite(criterion_mm) ? Printed("%g", criterion_mm) : kUndefined;
}

std::string HeaderRow(const std::vector<std::string>& cells) {
  std::string row = "<tr>";
  for (const std::string& cell : cells) row += "<th>" + cell + "</th>";
  return row + "</tr>\n";
}

std::string Row(const std::vector<std::string>& cells, const char* rowClass) {
  std::string row = rowClass ? std::string("<tr class=\"") + rowClass + "\">" : "<tr>";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    row += (i == 0 ? "<td class=\"label\">" : "<td>") + cells[i] + "</td>";
  }
  return row + "</tr>\n";
}

}  // namespace emtrust::html
