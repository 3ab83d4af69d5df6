// SPDX-License-Identifier: MIT
// ISO 8601 by hand: strptime and timegm depend on the locale and the C library, and std::chrono's
// calendar is C++20. The day count is Howard Hinnant's days_from_civil (proleptic Gregorian).
#include <cmath>
#include <cstdio>

#include "deroa/feedback/flight_log.hpp"

#include "log_input.hpp"

namespace deroa::feedback {

namespace {

bool isLeap(long long y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int daysInMonth(long long y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && isLeap(y) ? 29 : kDays[m - 1];
}

long long daysFromCivil(long long y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yoe = y - era * 400;                                    // [0, 399]
  const long long doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;  // [0, 365]
  const long long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;            // [0, 146096]
  return era * 146097 + doe - 719468;
}

struct Civil {
  long long year;
  int month, day;
};

Civil civilFromDays(long long z) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  const int day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {yoe + era * 400 + (month <= 2 ? 1 : 0), month, day};
}

// A cursor over the text that only ever moves forward; every read checks the end first.
struct Cursor {
  const std::string& s;
  std::size_t i = 0;

  bool digits(int n, int& out) {
    out = 0;
    for (int k = 0; k < n; ++k) {
      if (i >= s.size() || s[i] < '0' || s[i] > '9') return false;
      out = out * 10 + (s[i++] - '0');
    }
    return true;
  }
  bool literal(char c) {
    if (i >= s.size() || s[i] != c) return false;
    ++i;
    return true;
  }
  bool oneOf(const char* chars) {
    if (i >= s.size()) return false;
    for (const char* c = chars; *c != '\0'; ++c) {
      if (s[i] == *c) {
        ++i;
        return true;
      }
    }
    return false;
  }
};

}  // namespace

namespace detail {

std::optional<double> unixFromCivil(int year, int month, int day, int hour, int minute,
                                    double second, int offset_min) {
  if (month < 1 || month > 12 || day < 1 || day > daysInMonth(year, month)) return std::nullopt;
  if (hour < 0 || hour > 23 || minute < 0 || minute > 59) return std::nullopt;
  if (!(second >= 0.0 && second < 60.0))
    return std::nullopt;  // no leap seconds: Unix time has none
  const long long whole =
      daysFromCivil(year, month, day) * 86400LL + hour * 3600LL + minute * 60LL - offset_min * 60LL;
  return static_cast<double>(whole) + second;
}

}  // namespace detail

std::optional<double> parseIsoTime(const std::string& text) {
  Cursor c{text};
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!c.digits(4, year) || !c.literal('-') || !c.digits(2, month) || !c.literal('-') ||
      !c.digits(2, day) || !c.oneOf("Tt ") || !c.digits(2, hour) || !c.literal(':') ||
      !c.digits(2, minute) || !c.literal(':') || !c.digits(2, second)) {
    return std::nullopt;
  }
  // The fraction as an integer over a power of ten: exact to the 15th digit, further digits
  // cannot change a double near Unix times anyway.
  double fraction = 0.0;
  if (c.literal('.')) {
    long long numerator = 0;
    double denominator = 1.0;
    int count = 0;
    int digit = 0;
    while (c.digits(1, digit)) {
      if (count < 15) {
        numerator = numerator * 10 + digit;
        denominator *= 10.0;
      }
      ++count;
    }
    if (count == 0) return std::nullopt;
    fraction = static_cast<double>(numerator) / denominator;
  }
  int offset_min = 0;
  if (!c.oneOf("Zz")) {
    const bool east = c.literal('+');
    if (!east && !c.literal('-')) return std::nullopt;
    int zone_h = 0, zone_m = 0;
    if (!c.digits(2, zone_h) || !c.literal(':') || !c.digits(2, zone_m)) return std::nullopt;
    if (zone_h > 23 || zone_m > 59) return std::nullopt;
    offset_min = (east ? 1 : -1) * (zone_h * 60 + zone_m);
  }
  if (c.i != text.size()) return std::nullopt;
  return detail::unixFromCivil(year, month, day, hour, minute, second + fraction, offset_min);
}

std::string formatIsoTime(double unix_s) {
  // ±1e14 s is beyond year 3 000 000; no log holds such times, and llround must not overflow.
  if (!std::isfinite(unix_s) || std::fabs(unix_s) > 1e14) return "(not a time)";
  const long long ms = std::llround(unix_s * 1000.0);
  long long days = ms / 86400000LL;
  long long in_day = ms % 86400000LL;
  if (in_day < 0) {
    in_day += 86400000LL;
    --days;
  }
  const Civil d = civilFromDays(days);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04lld-%02d-%02dT%02lld:%02lld:%02lld.%03lldZ", d.year,
                d.month, d.day, in_day / 3600000LL, in_day / 60000LL % 60, in_day / 1000LL % 60,
                in_day % 1000LL);
  return buffer;
}

}  // namespace deroa::feedback
