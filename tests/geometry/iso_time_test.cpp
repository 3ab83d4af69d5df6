// SPDX-License-Identifier: MIT
#include "deroa/geometry/iso_time.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace deroa::geometry {
namespace {

bool leap(int y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

/// The naive reference: steps whole years, then months, from 1970-01-01 (no formula shared with
/// the code under test).
std::string referenceIso(long long ms) {
  long long days = ms / 86400000;
  long long in_day = ms % 86400000;
  int year = 1970;
  while (days >= (leap(year) ? 366 : 365)) days -= leap(year++) ? 366 : 365;
  const int lengths[12] = {31, leap(year) ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int month = 0;
  while (days >= lengths[month]) days -= lengths[month++];
  char s[64];
  std::snprintf(s, sizeof s, "%04d-%02d-%02lldT%02lld:%02lld:%02lld.%03lldZ", year, month + 1,
                days + 1, in_day / 3600000, in_day / 60000 % 60, in_day / 1000 % 60, in_day % 1000);
  return s;
}

TEST(IsoTime, FormatMatchesANaiveCalendarAndParsesBackOnRandomInstants) {
  std::mt19937_64 rng(20240501);
  for (int i = 0; i < 3000; ++i) {
    // 1970 to 2200, whole milliseconds.
    const long long ms = static_cast<long long>(test::uniform(rng, 0.0, 7258118400000.0));
    const double unix_s = static_cast<double>(ms) / 1000.0;
    const std::string text = formatIsoTime(unix_s);
    ASSERT_EQ(text, referenceIso(ms)) << ms;
    const auto back = parseIsoTime(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_NEAR(*back, unix_s, 1e-6) << text;
  }
}

TEST(IsoTime, KnownInstants) {
  EXPECT_EQ(parseIsoTime("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_EQ(parseIsoTime("2000-01-01T00:00:00Z"), 946684800.0);
  EXPECT_EQ(parseIsoTime("2038-01-19T03:14:08Z"), 2147483648.0);
  EXPECT_EQ(parseIsoTime("1969-12-31T23:59:59Z"), -1.0);
  EXPECT_EQ(formatIsoTime(0.0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(formatIsoTime(-0.001), "1969-12-31T23:59:59.999Z");
  EXPECT_EQ(formatIsoTime(1714557600.25), "2024-05-01T10:00:00.250Z");
  EXPECT_EQ(formatIsoTime(1714557600.0004), "2024-05-01T10:00:00.000Z");  // rounds to ms
  EXPECT_EQ(formatIsoTime(1714557599.9996), "2024-05-01T10:00:00.000Z");
}

TEST(IsoTime, LeapYearsFollowTheGregorianRules) {
  EXPECT_TRUE(parseIsoTime("2024-02-29T00:00:00Z"));
  EXPECT_TRUE(parseIsoTime("2000-02-29T00:00:00Z"));   // divisible by 400
  EXPECT_FALSE(parseIsoTime("1900-02-29T00:00:00Z"));  // by 100, not 400
  EXPECT_FALSE(parseIsoTime("2100-02-29T00:00:00Z"));
  EXPECT_FALSE(parseIsoTime("2023-02-29T00:00:00Z"));
  EXPECT_EQ(*parseIsoTime("2024-03-01T00:00:00Z") - *parseIsoTime("2024-02-28T00:00:00Z"),
            2 * 86400.0);
  EXPECT_EQ(*parseIsoTime("2023-03-01T00:00:00Z") - *parseIsoTime("2023-02-28T00:00:00Z"), 86400.0);
  EXPECT_EQ(*parseIsoTime("2001-01-01T00:00:00Z") - *parseIsoTime("2000-01-01T00:00:00Z"),
            366 * 86400.0);
}

TEST(IsoTime, InvalidDatesAndMalformedTextAreRefused) {
  for (const char* bad : {
           "",
           "2024-13-01T00:00:00Z",       // month 13
           "2024-00-10T00:00:00Z",       // month 0
           "2024-01-00T00:00:00Z",       // day 0
           "2024-01-32T00:00:00Z",       // day 32
           "2024-04-31T00:00:00Z",       // April has 30 days
           "2024-05-01T24:00:00Z",       // hour 24
           "2024-05-01T10:60:00Z",       // minute 60
           "2024-05-01T10:00:60Z",       // second 60 (no leap seconds)
           "2024-05-01T10:00:00",        // no zone
           "2024-05-01",                 // no time
           "2024-05-01T10:00Z",          // no seconds
           "2024-5-01T10:00:00Z",        // one-digit month
           "2024-05-01T10:00:00.Z",      // a point without digits
           "2024-05-01T10:00:00+0200",   // zone without a colon
           "2024-05-01T10:00:00+24:00",  // zone hour 24
           "2024-05-01T10:00:00+02:60",  // zone minute 60
           "2024-05-01T10:00:00Zjunk",   // trailing text
           " 2024-05-01T10:00:00Z",      // leading space
           "2024-05-01X10:00:00Z",       // neither T nor a space
           "20240501T100000Z",           // the basic format
           "abcd-ef-ghTij:kl:mnZ",
       }) {
    EXPECT_FALSE(parseIsoTime(bad).has_value()) << bad;
  }
}

TEST(IsoTime, ZonesShiftToUtc) {
  const double utc = *parseIsoTime("2024-05-01T10:00:00Z");
  EXPECT_EQ(parseIsoTime("2024-05-01T12:00:00+02:00"), utc);
  EXPECT_EQ(parseIsoTime("2024-05-01T04:30:00-05:30"), utc);
  EXPECT_EQ(parseIsoTime("2024-05-01T10:00:00-00:00"), utc);
  EXPECT_EQ(parseIsoTime("2024-05-01 10:00:00z"), utc);
  EXPECT_EQ(parseIsoTime("2024-05-02T00:15:00+14:15"), utc);  // across midnight
  EXPECT_NEAR(*parseIsoTime("2024-05-01T10:00:00.125Z") - utc, 0.125, 1e-9);
  EXPECT_NEAR(*parseIsoTime("2024-05-01T10:00:00.123456789012345678Z") - utc, 0.123456789, 1e-6);
}

}  // namespace
}  // namespace deroa::geometry
