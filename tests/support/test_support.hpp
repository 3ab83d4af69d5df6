// SPDX-License-Identifier: MIT
// Small helpers shared by the geometry, mapbuild and cli test suites: temporary folders under
// ::testing::TempDir(), a seeded uniform01, file I/O, and running a command with its exit code,
// stdout and stderr captured separately.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace deroa::test {

namespace fs = std::filesystem;

/// A fresh, empty folder under ::testing::TempDir(), named after the running test and removed
/// when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name()
                                       : std::string("deroa");
    for (char& ch : name) {
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_')) ch = '_';
    }
    path_ = fs::path(::testing::TempDir()) /
            ("deroa-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::error_code ec;
    fs::remove_all(path_, ec);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& leaf) const { return path_ / leaf; }

 private:
  fs::path path_;
};

/// Uniform double in [0,1) from the top 53 bits (the same on every standard library).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}
inline int uniformInt(std::mt19937_64& rng, int lo, int hi_inclusive) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi_inclusive - lo + 1));
}

inline void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) throw std::runtime_error("test: cannot write " + path.string());
}

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Entries of `dir` whose name starts with `prefix`.
inline std::vector<fs::path> entriesStartingWith(const fs::path& dir, const std::string& prefix) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  }
  return out;
}

/// Temporary siblings "<target>.tmp-*" left beside `target`.
inline std::vector<fs::path> tmpSiblings(const fs::path& target) {
  return entriesStartingWith(target.parent_path(), target.filename().string() + ".tmp-");
}

struct RunResult {
  int exit_code = -1;  ///< exit status, or 128 + signal number when killed by a signal
  std::string out;
  std::string err;
};

/// How runCommand starts the child.
struct RunOptions {
  std::optional<fs::path> cwd;  ///< working folder of the child (default: ours)
  /// RLIMIT_FSIZE [bytes]: a write beyond it raises SIGXFSZ, which the child must ignore itself
  /// (deroa does) to see EFBIG instead of being killed.
  std::optional<rlim_t> file_size_limit;
};

/// Runs `argv[0]` with arguments (no shell), capturing stdout and stderr separately in files
/// under `scratch_dir` (removed afterwards).
inline RunResult runCommand(const std::vector<std::string>& argv, const fs::path& scratch_dir,
                            const RunOptions& options = {}) {
  static std::atomic<int> counter{0};
  const int n = counter++;
  const fs::path out_path = scratch_dir / (".run-" + std::to_string(n) + ".stdout");
  const fs::path err_path = scratch_dir / (".run-" + std::to_string(n) + ".stderr");
  RunResult result;
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.err = "fork failed";
    return result;
  }
  if (pid == 0) {
    const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in_fd = ::open("/dev/null", O_RDONLY);
    if (out_fd < 0 || err_fd < 0 || in_fd < 0) ::_exit(126);
    if (options.cwd && ::chdir(options.cwd->c_str()) != 0) ::_exit(126);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    if (options.file_size_limit) {
      const rlimit limit{*options.file_size_limit, *options.file_size_limit};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(125);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.exit_code = 128 + WTERMSIG(status);
  }
  result.out = readFile(out_path);
  result.err = readFile(err_path);
  std::error_code ec;
  fs::remove(out_path, ec);
  fs::remove(err_path, ec);
  return result;
}

/// Splits text into lines (a final newline does not start another line).
inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// The fields of one line of plain CSV (no quoting), or of another separator.
inline std::vector<std::string> splitFields(const std::string& line, char separator = ',') {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, separator);) fields.push_back(f);
  return fields;
}

}  // namespace deroa::test
