// SPDX-License-Identifier: MIT
// Progress of long work: `map build` (per stage) and `plan` (per minute of the mission) draw a
// bar on a terminal, rewritten in place and ended with a newline; nothing with --quiet or when
// stderr is not a terminal (a pipe, a log file).
#include <filesystem>

#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_cli.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSamples = DEROA_SAMPLES;

/// Runs deroa with stdout and stderr on a pseudo-terminal; everything it wrote, and its exit code.
RunResult onTerminal(const std::vector<std::string>& args) {
  std::vector<std::string> argv{DEROA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  RunResult result;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return result;
  if (pid == 0) {
    std::vector<char*> c_args;
    for (auto& a : argv) c_args.push_back(a.data());
    c_args.push_back(nullptr);
    ::execv(c_args[0], c_args.data());
    ::_exit(127);
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n <= 0) break;  // EIO once the child closed the terminal
    result.out.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

const char* kMission = R"(seed: 3
fleet: {count: 2, base_xy: [380500, 4707000], speed_kmh: 54, altitude_m: 120}
sensor: {half_angle_deg: 40}
mission: {duration_min: 8, separation_m: 150, comm_range_m: 5000}
)";

TEST(Progress, MapBuildAndPlanDrawABarOnATerminalOnly) {
  TempDir dir;
  const std::string region = (kSamples / "andorra/region.yaml").string();
  const std::string map = (dir.path() / "a.map").string();
  const RunResult build = onTerminal({"map", "build", region, "--out", map});
  ASSERT_EQ(build.exit_code, 0) << build.out;
  // Each stage on one rewritten line: "\r", the bar, "k/n stage"; the last ends the line.
  EXPECT_NE(build.out.find("\rderoa: map build [...."), std::string::npos) << build.out;
  EXPECT_NE(build.out.find("roads and their buffer"), std::string::npos);
  EXPECT_NE(build.out.find("] 1/"), std::string::npos);
  EXPECT_NE(build.out.find("[##############################] done"), std::string::npos);

  const fs::path mission = dir.path() / "mission.yaml";
  writeFile(mission, kMission);
  const RunResult plan = onTerminal(
      {"plan", "--map", map, "--mission", mission.string(), "--out", (dir.path() / "m1").string()});
  ASSERT_EQ(plan.exit_code, 0) << plan.out;
  EXPECT_NE(plan.out.find("\rderoa: plan ["), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("] minute 8 of 8"), std::string::npos) << plan.out;

  // --quiet, or stderr not a terminal: no bar.
  const RunResult quiet =
      onTerminal({"--quiet", "map", "build", region, "--out", (dir.path() / "b.map").string()});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("map build ["), std::string::npos) << quiet.out;
  const RunResult piped = deroa(dir, {"plan", "--map", map, "--mission", mission.string(), "--out",
                                      (dir.path() / "m2").string()});
  ASSERT_EQ(piped.exit_code, 0) << describe(piped);
  EXPECT_EQ(piped.err.find("plan ["), std::string::npos) << piped.err;
  EXPECT_EQ(piped.out.find("plan ["), std::string::npos);
}

}  // namespace
}  // namespace deroa::test
