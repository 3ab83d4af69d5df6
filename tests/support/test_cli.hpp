// SPDX-License-Identifier: MIT
// Running the built `deroa` binary from the CLI tests.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace deroa::test {

inline RunResult deroa(const TempDir& scratch, const std::vector<std::string>& args) {
  std::vector<std::string> argv{DEROA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return runCommand(argv, scratch.path());
}

inline std::string describe(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout ---\n" + r.out + "--- stderr ---\n" +
         r.err;
}

/// The error policy (STYLE.md §9): exit 1, exactly one stderr line "deroa: error: ..." that
/// contains every string of `must_contain`, and no output (nor temporary sibling) left behind.
inline void expectCleanFailure(const RunResult& r, const std::vector<std::string>& must_contain,
                               const std::filesystem::path& output) {
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  const auto lines = splitLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << describe(r);
  EXPECT_EQ(lines[0].rfind("deroa: error: ", 0), 0u) << lines[0];
  for (const auto& s : must_contain) {
    EXPECT_NE(lines[0].find(s), std::string::npos) << "'" << s << "' not in: " << lines[0];
  }
  EXPECT_FALSE(std::filesystem::exists(output)) << output << " was left behind";
  EXPECT_TRUE(tmpSiblings(output).empty()) << "a temporary sibling of " << output << " was left";
}

}  // namespace deroa::test
