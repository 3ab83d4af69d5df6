// SPDX-License-Identifier: MIT
#include "deroa/geometry/yaml_checks.hpp"

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {
namespace {

std::string parseError(const std::string& text) {
  try {
    parseYaml(text, "f.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseYaml, ATabInTheIndentationIsNamedWithItsPosition) {
  const std::string tab =
      ": a tab indents this line; YAML allows only spaces for indentation "
      "(replace the tabs with spaces)";
  EXPECT_EQ(parseError("a:\n\tb: 1\n"), "f.yaml:2:1" + tab);
  EXPECT_EQ(parseError("a:\n  b: 1\n \tc: 2\n"), "f.yaml:3:2" + tab);
  EXPECT_EQ(parseError("\ta: 1\n"), "f.yaml:1:1" + tab);
}

TEST(ParseYaml, TabsThatYamlAllowsStayAllowed) {
  EXPECT_EQ(parseYaml("a:\t1\n", "f.yaml")["a"].as<int>(), 1);
  EXPECT_EQ(parseYaml("a: \"x\ty\"  # \tcomment\n", "f.yaml")["a"].as<std::string>(), "x\ty");
}

TEST(ParseYaml, OtherSyntaxErrorsKeepYamlCppsWords) {
  EXPECT_EQ(parseError("a: [1, 2\n"),
            "f.yaml:2:1: YAML syntax error: end of sequence flow not found");
}

}  // namespace
}  // namespace deroa::geometry
