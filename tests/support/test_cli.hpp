// SPDX-License-Identifier: MIT
// Running the built `deroa` binary from the CLI tests.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "test_support.hpp"

namespace deroa::test {

/// Runs deroa with `args`, its stdout and stderr captured in files under `scratch`.
inline RunResult deroa(const std::filesystem::path& scratch, const std::vector<std::string>& args) {
  std::vector<std::string> argv{DEROA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return runCommand(argv, scratch);
}

inline RunResult deroa(const TempDir& scratch, const std::vector<std::string>& args) {
  return deroa(scratch.path(), args);
}

inline std::string describe(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout ---\n" + r.out + "--- stderr ---\n" +
         r.err;
}

/// A folder made once per deroa binary and shared by the test processes (gtest_discover_tests
/// runs each test in its own): `make(work)` fills an empty folder, which is then renamed to
/// ::testing::TempDir()/deroa-<name>-<the binary's mtime>; another process may win the race,
/// with the same result. Returns that folder (missing when `make` returned false).
inline std::filesystem::path sharedOutput(
    const std::string& name, const std::function<bool(const std::filesystem::path&)>& make) {
  namespace fs = std::filesystem;
  const auto stamp = fs::last_write_time(DEROA_BINARY).time_since_epoch().count();
  const fs::path cache =
      fs::path(::testing::TempDir()) / ("deroa-" + name + "-" + std::to_string(stamp));
  if (fs::exists(cache)) return cache;
  const fs::path work = cache.string() + ".work-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work);
  if (make(work)) fs::rename(work, cache, ec);
  fs::remove_all(work, ec);
  return cache;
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
