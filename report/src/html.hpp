// SPDX-License-Identifier: MIT
// Small HTML builders of the report: escaping, tables, numbers with their units.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace deroa::report::html {

/// `text` for element content and attribute values (geometry::xmlEscape).
std::string escape(std::string_view text);

/// One table cell: its HTML (already escaped) and whether it holds a number (right-aligned).
struct Cell {
  std::string html;
  bool numeric = false;
};
Cell text(std::string_view s);    ///< escaped text
Cell number(std::string_view s);  ///< escaped text, right-aligned

/// A table with a header row (none when `head` is empty); every row as many cells as `head`.
std::string table(const std::vector<std::string>& head, const std::vector<std::vector<Cell>>& rows,
                  const std::string& css_class = "");

/// `<h2 id=...>title</h2>`.
std::string heading(const std::string& id, const std::string& title);

/// Numbers as the report prints them (the CLI test formats metrics.json the same way).
std::string percent(double ratio);  ///< 0.0567 → "5.67 %"
std::string probability(double p);  ///< 4 decimals: "0.0858"
std::string kilometres(double m);   ///< from metres, 2 decimals: "26.93 km"
std::string minutes(double s);      ///< from seconds, 1 decimal: "28.6 min"
std::string metres(double m);       ///< 1 decimal: "101.0 m"
std::string count(double n);        ///< a whole number: "31839"

/// A JSON scalar as text (strings bare, numbers shortest, booleans yes/no, null "none");
/// arrays of scalars joined with ", ".
std::string jsonText(const nlohmann::json& v);

/// "n/a (why)", the text of a value that cannot be given.
std::string notAvailable(const std::string& why);

}  // namespace deroa::report::html
