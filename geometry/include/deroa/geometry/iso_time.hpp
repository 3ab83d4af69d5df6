// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

namespace deroa::geometry {

/// An ISO 8601 date-time with a zone, "YYYY-MM-DDThh:mm:ss[.f…](Z|±hh:mm)" (a space for the T
/// is accepted), as Unix time [s]; nullopt when it does not parse or names no valid instant.
std::optional<double> parseIsoTime(const std::string& text);

/// The Unix time [s] of a civil date and time at a zone `offset_min` minutes east of UTC;
/// nullopt when the date or time does not exist (month 1–12, the days of that month in the
/// proleptic Gregorian calendar, hour 0–23, minute 0–59, second in [0, 60): Unix time has no
/// leap seconds).
std::optional<double> unixFromCivil(int year, int month, int day, int hour, int minute,
                                    double second, int offset_min);

/// Unix time as "YYYY-MM-DDThh:mm:ss.sssZ" (UTC, milliseconds); "(not a time)" when it is not
/// finite or beyond ±1e14 s.
std::string formatIsoTime(double unix_s);

}  // namespace deroa::geometry
