// SPDX-License-Identifier: MIT
// An interrupted run leaves the previous output intact and no temporary behind.
#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_cli.hpp"

extern char** environ;

namespace deroa::test {
namespace {

namespace fs = std::filesystem;

TEST(InterruptCli, SigtermWhileWritingKeepsThePreviousBundleAndLeavesNoTemporary) {
  TempDir dir;
  ASSERT_EQ(deroa(dir, {"map", "synth", "--out", (dir.path() / "s").string()}).exit_code, 0);
  const fs::path small = dir.path() / "s/region.yaml";
  const fs::path out = dir.path() / "s.map";
  ASSERT_EQ(deroa(dir, {"map", "build", small.string(), "--out", out.string()}).exit_code, 0);
  const std::string previous_manifest = readFile(out / "manifest.json");

  // The same region at 40 m cells: about 9·10⁶ cells, long enough to be caught writing.
  std::string yaml = readFile(small);
  yaml = std::regex_replace(yaml, std::regex("cell_size_m: 1000"), "cell_size_m: 40");
  const fs::path big = dir.path() / "s/big.yaml";
  writeFile(big, yaml);

  const std::string bin = DEROA_BINARY;
  std::vector<std::string> args{bin, "-q", "map", "build", big.string(), "--out", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), nullptr, nullptr, argv.data(), environ), 0);

  // Wait until the temporary bundle exists, then interrupt.
  bool caught_writing = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!tmpSiblings(out).empty()) {
      caught_writing = true;
      break;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      pid = 0;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_TRUE(caught_writing) << "the build finished before it could be interrupted";
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM)
      << "expected death by SIGTERM, status " << status;
  EXPECT_TRUE(tmpSiblings(out).empty()) << "a temporary was left beside " << out;
  EXPECT_FALSE(fs::exists(out.string() + ".lock")) << "the output's lock file was left";
  EXPECT_EQ(readFile(out / "manifest.json"), previous_manifest) << "the previous bundle changed";
}

}  // namespace
}  // namespace deroa::test
