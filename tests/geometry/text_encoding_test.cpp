// SPDX-License-Identifier: MIT
// base64Encode against RFC 4648's test vectors; xmlEscape on the five characters it replaces.
#include <string>

#include <gtest/gtest.h>

#include "deroa/geometry/base64.hpp"
#include "deroa/geometry/markup.hpp"

namespace deroa::geometry {
namespace {

TEST(Base64Encode, GivesTheVectorsOfRfc4648) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
}

TEST(Base64Encode, KeepsEveryByteValue) {
  std::string bytes;
  for (int b = 0; b < 256; ++b) bytes += static_cast<char>(b);
  const std::string text = base64Encode(bytes);
  EXPECT_EQ(text.size(), 4u * ((bytes.size() + 2) / 3));
  EXPECT_EQ(text.substr(0, 8), "AAECAwQF");
  EXPECT_EQ(text.substr(text.size() - 8), "/P3+/w==");
  EXPECT_EQ(text.find('\n'), std::string::npos);
}

TEST(XmlEscape, ReplacesTheFiveMarkupCharactersOnly) {
  EXPECT_EQ(xmlEscape("a<b & \"c\" > 'd' é"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos; é");
}

}  // namespace
}  // namespace deroa::geometry
