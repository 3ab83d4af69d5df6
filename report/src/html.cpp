// SPDX-License-Identifier: MIT
#include "html.hpp"

#include <cmath>

#include "deroa/geometry/format.hpp"
#include "deroa/geometry/markup.hpp"

namespace deroa::report::html {

std::string escape(std::string_view text) {
  return geometry::xmlEscape(text);
}

Cell text(std::string_view s) {
  return {escape(s), false};
}

Cell number(std::string_view s) {
  return {escape(s), true};
}

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<Cell>>& rows,
                  const std::string& css_class) {
  std::string s = css_class.empty() ? "<table>\n" : "<table class=\"" + css_class + "\">\n";
  if (!head.empty()) {
    s += "<thead><tr>";
    for (const auto& h : head) s += "<th>" + escape(h) + "</th>";
    s += "</tr></thead>\n";
  }
  s += "<tbody>\n";
  for (const auto& row : rows) {
    s += "<tr>";
    for (const Cell& c : row) s += (c.numeric ? "<td class=\"num\">" : "<td>") + c.html + "</td>";
    s += "</tr>\n";
  }
  return s + "</tbody>\n</table>\n";
}

std::string heading(const std::string& id, const std::string& title) {
  return "<h2 id=\"" + id + "\">" + escape(title) + "</h2>\n";
}

std::string percent(double ratio) {
  return geometry::formatFixed(100.0 * ratio, 2) + " %";
}

std::string probability(double p) {
  return geometry::formatFixed(p, 4);
}

std::string kilometres(double m) {
  return geometry::formatFixed(m / 1000.0, 2) + " km";
}

std::string minutes(double s) {
  return geometry::formatFixed(s / 60.0, 1) + " min";
}

std::string metres(double m) {
  return geometry::formatFixed(m, 1) + " m";
}

std::string count(double n) {
  return geometry::formatFixed(std::round(n), 0);
}

std::string jsonText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_null()) return "none";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return geometry::formatNumber(v.get<double>());
  if (v.is_array()) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ", ") + jsonText(e);
    return s.empty() ? "none" : s;
  }
  return v.dump();
}

std::string notAvailable(const std::string& why) {
  return "n/a (" + why + ")";
}

}  // namespace deroa::report::html
