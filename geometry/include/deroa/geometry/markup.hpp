// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace deroa::geometry {

/// `s` with &, <, >, " and ' as character references, for the text and attribute values of XML
/// and HTML documents (KML, GPX, the mission report).
std::string xmlEscape(std::string_view s);

}  // namespace deroa::geometry
