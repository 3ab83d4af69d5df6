// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

namespace deroa::geometry {

/// An ISO 8601 date-time with a zone, "YYYY-MM-DDThh:mm:ss[.f…](Z|±hh:mm)" (a space for the T
/// is accepted), as Unix time [s]; nullopt when it does not parse or names no valid instant.
std::optional<double> parseIsoTime(const std::string& text);

/// Unix time as "YYYY-MM-DDThh:mm:ss.sssZ" (UTC, milliseconds).
std::string formatIsoTime(double unix_s);

}  // namespace deroa::geometry
